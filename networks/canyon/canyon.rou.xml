<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" maxSpeed="3.00" vClass="passenger" accel="0.8" decel="2.0" sigma="0.5"/>
    <vehicle id="0" type="car" depart="0.00" departPos="28.11" departSpeed="max">
        <route edges="50 -49 13 -59"/>
    </vehicle>
    <vehicle id="1" type="car" depart="1.00" departPos="21.60" departSpeed="max">
        <route edges="-52 -3 11 59 -13"/>
    </vehicle>
    <vehicle id="2" type="car" depart="2.00" departPos="13.54" departSpeed="max">
        <route edges="-61 -11 49"/>
    </vehicle>
    <vehicle id="3" type="car" depart="3.00" departPos="85.05" departSpeed="max">
        <route edges="-58 50 -49"/>
    </vehicle>
    <vehicle id="4" type="car" depart="4.00" departPos="81.73" departSpeed="max">
        <route edges="-11 3 50"/>
    </vehicle>
    <vehicle id="5" type="car" depart="5.00" departPos="60.67" departSpeed="max">
        <route edges="-58 -3 13 -59"/>
    </vehicle>
    <vehicle id="6" type="car" depart="6.00" departPos="3.77" departSpeed="max">
        <route edges="-49 13 -59"/>
    </vehicle>
    <vehicle id="7" type="car" depart="7.00" departPos="63.27" departSpeed="max">
        <route edges="-50 -3 11 61"/>
    </vehicle>
    <vehicle id="8" type="car" depart="8.00" departPos="38.68" departSpeed="max">
        <route edges="-50 -3 11 61"/>
    </vehicle>
    <vehicle id="9" type="car" depart="9.00" departPos="39.81" departSpeed="max">
        <route edges="-50 52"/>
    </vehicle>
    <vehicle id="10" type="car" depart="10.00" departPos="70.42" departSpeed="max">
        <route edges="-61 -11 3"/>
    </vehicle>
    <vehicle id="11" type="car" depart="11.00" departPos="57.67" departSpeed="max">
        <route edges="-52 -3 11 61"/>
    </vehicle>
</routes>
