<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="12.00" vClass="passenger" accel="2.0" decel="4.5" sigma="0.5"/>
    <vehicle id="0" type="car" depart="0.00" departPos="304.82" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="1" type="car" depart="1.00" departPos="140.37" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2" type="car" depart="2.00" departPos="487.13" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="3" type="car" depart="3.00" departPos="88.90" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="4" type="car" depart="4.00" departPos="1.13" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
</routes>
