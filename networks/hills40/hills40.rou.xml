<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="3.00" vClass="passenger" accel="0.8" decel="2.0" sigma="0.5"/>
    <vehicle id="0" type="car" depart="0.00" departPos="105.44" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1" type="car" depart="1.00" departPos="46.55" departSpeed="max">
        <route edges="B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="2" type="car" depart="2.00" departPos="14.24" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="3" type="car" depart="3.00" departPos="15.88" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="4" type="car" depart="4.00" departPos="96.17" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="5" type="car" depart="5.00" departPos="82.91" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="6" type="car" depart="6.00" departPos="66.78" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="7" type="car" depart="7.00" departPos="67.04" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="8" type="car" depart="8.00" departPos="50.58" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="9" type="car" depart="9.00" departPos="103.49" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="10" type="car" depart="10.00" departPos="31.24" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="11" type="car" depart="11.00" departPos="42.19" departSpeed="max">
        <route edges="A0A1 A1A2"/>
    </vehicle>
    <vehicle id="12" type="car" depart="12.00" departPos="87.52" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="13" type="car" depart="13.00" departPos="17.31" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="14" type="car" depart="14.00" departPos="86.89" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="15" type="car" depart="15.00" departPos="28.07" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="16" type="car" depart="16.00" departPos="101.53" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="17" type="car" depart="17.00" departPos="20.40" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="18" type="car" depart="18.00" departPos="51.06" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="19" type="car" depart="19.00" departPos="25.34" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="20" type="car" depart="20.00" departPos="61.43" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="21" type="car" depart="21.00" departPos="5.76" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="22" type="car" depart="22.00" departPos="1.05" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="23" type="car" depart="23.00" departPos="37.31" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="24" type="car" depart="24.00" departPos="13.02" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="25" type="car" depart="25.00" departPos="65.37" departSpeed="max">
        <route edges="A0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="26" type="car" depart="26.00" departPos="57.42" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="27" type="car" depart="27.00" departPos="54.13" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="28" type="car" depart="28.00" departPos="83.04" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="29" type="car" depart="29.00" departPos="76.27" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="30" type="car" depart="30.00" departPos="18.77" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="31" type="car" depart="31.00" departPos="42.22" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="32" type="car" depart="32.00" departPos="9.28" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="33" type="car" depart="33.00" departPos="69.80" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="34" type="car" depart="34.00" departPos="79.71" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="35" type="car" depart="35.00" departPos="27.29" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="36" type="car" depart="36.00" departPos="73.68" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="37" type="car" depart="37.00" departPos="88.10" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="38" type="car" depart="38.00" departPos="43.30" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="39" type="car" depart="39.00" departPos="58.54" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
</routes>
