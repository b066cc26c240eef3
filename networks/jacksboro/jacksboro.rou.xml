<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="12.00" vClass="passenger" accel="2.0" decel="4.5" sigma="0.5"/>
    <vehicle id="a0" type="car" depart="0.00" departPos="400.00" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="a1" type="car" depart="0.00" departPos="380.00" departSpeed="max">
        <route edges="B2C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="a2" type="car" depart="0.00" departPos="360.00" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="b0" type="car" depart="0.00" departPos="300.00" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="b1" type="car" depart="0.00" departPos="280.00" departSpeed="max">
        <route edges="D0D1 D1E1 E1E2"/>
    </vehicle>
</routes>
