<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="3.00" vClass="passenger" accel="0.8" decel="2.0" sigma="0.5"/>
    <vehicle id="0" type="car" depart="0.00" departPos="40.58" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1" type="car" depart="1.00" departPos="51.58" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="2" type="car" depart="2.00" departPos="55.25" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="3" type="car" depart="3.00" departPos="7.02" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="4" type="car" depart="4.00" departPos="33.02" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
</routes>
