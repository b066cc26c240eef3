<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="3.00" vClass="passenger" accel="0.8" decel="2.0" sigma="0.5"/>
    <vehicle id="a0" type="car" depart="0.00" departPos="72.00" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="a1" type="car" depart="0.00" departPos="64.00" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="a2" type="car" depart="0.00" departPos="56.00" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="b0" type="car" depart="0.00" departPos="60.00" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="b1" type="car" depart="0.00" departPos="52.00" departSpeed="max">
        <route edges="B0B1 B1A1 A1A2"/>
    </vehicle>
</routes>
