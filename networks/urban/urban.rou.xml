<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="3.00" vClass="passenger" accel="0.8" decel="2.0" sigma="0.5"/>
    <vehicle id="0" type="car" depart="0.00" departPos="48.01" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="1" type="car" depart="1.00" departPos="59.92" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="2" type="car" depart="2.00" departPos="40.20" departSpeed="max">
        <route edges="D0C0 C0B0"/>
    </vehicle>
    <vehicle id="3" type="car" depart="3.00" departPos="5.24" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="4" type="car" depart="4.00" departPos="18.52" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="5" type="car" depart="5.00" departPos="58.80" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="6" type="car" depart="6.00" departPos="39.61" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="7" type="car" depart="7.00" departPos="27.85" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="8" type="car" depart="8.00" departPos="9.44" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="9" type="car" depart="9.00" departPos="41.73" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="10" type="car" depart="10.00" departPos="14.13" departSpeed="max">
        <route edges="B1C1 C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="11" type="car" depart="11.00" departPos="18.70" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
</routes>
