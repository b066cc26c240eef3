<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,270.00,270.00" origBoundary="0.00,0.00,270.00,270.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.08" length="7.74" shape="-1.60,3.20,0.87 -1.30,1.10,0.87 -0.40,-0.40,0.87 1.10,-1.30,0.87 3.20,-1.60,0.87"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="3.90" length="2.58" shape="3.20,1.60,0.87 2.50,1.70,0.87 2.00,2.00,0.87 1.70,2.50,0.87 1.60,3.20,0.87"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="8.00" length="14.40" shape="-1.60,97.20,1.53 -1.60,82.80,1.44"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,97.20,1.53 -1.05,93.35,1.53 -0.96,93.20,1.53"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,97.20,1.53 -0.80,96.00,1.53"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="8.00" length="10.13" shape="-0.96,93.20,1.53 0.60,90.60,1.53 3.35,88.95,1.53 7.20,88.40,1.53"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="3.65" length="3.23" shape="-0.80,96.00,1.53 0.00,95.60,1.53 0.80,96.00,1.53 1.60,97.20,1.53"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="7.20,91.60,1.53 4.75,91.95,1.53 3.00,93.00,1.53 1.95,94.75,1.53 1.60,97.20,1.53"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="8.00" length="14.19" shape="7.20,91.60,1.53 3.35,91.05,1.51 0.60,89.40,1.48 -1.05,86.65,1.46 -1.60,82.80,1.44"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="3.65" length="4.67" shape="7.20,91.60,1.53 6.00,90.80,1.53 5.60,90.00,1.53 6.00,89.20,1.53 7.20,88.40,1.53"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="1.60,82.80,1.44 1.95,85.25,1.46 3.00,87.00,1.48 4.75,88.05,1.51 7.20,88.40,1.53"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="8.00" length="14.40" shape="1.60,82.80,1.44 1.60,97.20,1.53"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="3.65" length="1.44" shape="1.60,82.80,1.44 0.80,84.00,1.44"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="3.65" length="3.23" shape="0.80,84.00,1.44 0.00,84.40,1.44 -0.80,84.00,1.44 -1.60,82.80,1.44"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="8.00" length="14.40" shape="-1.60,187.20,2.17 -1.60,172.80,2.07"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,187.20,2.17 -1.05,183.35,2.17 -0.96,183.20,2.17"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,187.20,2.17 -0.80,186.00,2.17"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="8.00" length="10.13" shape="-0.96,183.20,2.17 0.60,180.60,2.17 3.35,178.95,2.17 7.20,178.40,2.17"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="3.65" length="3.23" shape="-0.80,186.00,2.17 0.00,185.60,2.17 0.80,186.00,2.17 1.60,187.20,2.17"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="7.20,181.60,2.17 4.75,181.95,2.17 3.00,183.00,2.17 1.95,184.75,2.17 1.60,187.20,2.17"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="8.00" length="14.19" shape="7.20,181.60,2.17 3.35,181.05,2.14 0.60,179.40,2.12 -1.05,176.65,2.10 -1.60,172.80,2.07"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="3.65" length="4.67" shape="7.20,181.60,2.17 6.00,180.80,2.17 5.60,180.00,2.17 6.00,179.20,2.17 7.20,178.40,2.17"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" shape="1.60,172.80,2.07 1.95,175.25,2.10 3.00,177.00,2.12 4.75,178.05,2.14 7.20,178.40,2.17"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="8.00" length="14.40" shape="1.60,172.80,2.07 1.60,187.20,2.17"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="3.65" length="1.44" shape="1.60,172.80,2.07 0.80,174.00,2.07"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="3.65" length="3.23" shape="0.80,174.00,2.07 0.00,174.40,2.07 -0.80,174.00,2.07 -1.60,172.80,2.07"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.08" length="7.74" shape="3.20,271.60,2.78 1.10,271.30,2.77 -0.40,270.40,2.76 -1.30,268.90,2.75 -1.60,266.80,2.74"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="3.90" length="2.58" shape="1.60,266.80,2.74 1.70,267.50,2.75 2.00,268.00,2.76 2.50,268.30,2.77 3.20,268.40,2.78"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="88.40,7.20,1.53 88.05,4.75,1.51 87.00,3.00,1.48 85.25,1.95,1.46 82.80,1.60,1.44"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="8.00" length="14.19" shape="88.40,7.20,1.53 88.95,3.35,1.53 90.60,0.60,1.53 93.35,-1.05,1.53 97.20,-1.60,1.53"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="3.65" length="4.67" shape="88.40,7.20,1.53 89.20,6.00,1.53 90.00,5.60,1.53 90.80,6.00,1.53 91.60,7.20,1.53"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="97.20,1.60,1.53 94.75,1.95,1.53 93.00,3.00,1.53 91.95,4.75,1.53 91.60,7.20,1.53"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="8.00" length="14.40" shape="97.20,1.60,1.53 82.80,1.60,1.44"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="3.65" length="1.44" shape="97.20,1.60,1.53 96.00,0.80,1.53"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="3.65" length="3.23" shape="96.00,0.80,1.53 95.60,0.00,1.53 96.00,-0.80,1.53 97.20,-1.60,1.53"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="8.00" length="14.40" shape="82.80,-1.60,1.44 97.20,-1.60,1.53"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="8.00" length="4.07" shape="82.80,-1.60,1.44 86.65,-1.05,1.46 86.80,-0.96,1.46"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="3.65" length="1.44" shape="82.80,-1.60,1.44 84.00,-0.80,1.44"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="8.00" length="10.13" shape="86.80,-0.96,1.46 89.40,0.60,1.48 91.05,3.35,1.51 91.60,7.20,1.53"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="3.23" shape="84.00,-0.80,1.44 84.40,0.00,1.44 84.00,0.80,1.44 82.80,1.60,1.44"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="88.40,97.20,2.17 88.05,94.75,2.14 87.00,93.00,2.12 85.25,91.95,2.10 82.80,91.60,2.07"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="8.00" length="14.40" shape="88.40,97.20,2.17 88.40,82.80,2.07"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.00" length="4.07" shape="88.40,97.20,2.17 88.95,93.35,2.17 89.04,93.20,2.17"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="3.65" length="1.44" shape="88.40,97.20,2.17 89.20,96.00,2.17"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="8.00" length="10.13" shape="89.04,93.20,2.17 90.60,90.60,2.17 93.35,88.95,2.17 97.20,88.40,2.17"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="3.65" length="3.23" shape="89.20,96.00,2.17 90.00,95.60,2.17 90.80,96.00,2.17 91.60,97.20,2.17"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="97.20,91.60,2.17 94.75,91.95,2.17 93.00,93.00,2.17 91.95,94.75,2.17 91.60,97.20,2.17"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.00" length="14.40" shape="97.20,91.60,2.17 82.80,91.60,2.07"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.00" length="14.19" shape="97.20,91.60,2.17 93.35,91.05,2.14 90.60,89.40,2.12 88.95,86.65,2.10 88.40,82.80,2.07"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="3.65" length="4.67" shape="97.20,91.60,2.17 96.00,90.80,2.17 95.60,90.00,2.17 96.00,89.20,2.17 97.20,88.40,2.17"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="91.60,82.80,2.07 91.95,85.25,2.10 93.00,87.00,2.12 94.75,88.05,2.14 97.20,88.40,2.17"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="8.00" length="14.40" shape="91.60,82.80,2.07 91.60,97.20,2.17"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="8.00" length="4.07" shape="91.60,82.80,2.07 91.05,86.65,2.07 90.96,86.80,2.07"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="3.65" length="1.44" shape="91.60,82.80,2.07 90.80,84.00,2.07"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="8.00" length="10.13" shape="90.96,86.80,2.07 89.40,89.40,2.07 86.65,91.05,2.07 82.80,91.60,2.07"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="3.23" shape="90.80,84.00,2.07 90.00,84.40,2.07 89.20,84.00,2.07 88.40,82.80,2.07"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="82.80,88.40,2.07 85.25,88.05,2.07 87.00,87.00,2.07 88.05,85.25,2.07 88.40,82.80,2.07"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.00" length="14.40" shape="82.80,88.40,2.07 97.20,88.40,2.17"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="8.00" length="14.19" shape="82.80,88.40,2.07 86.65,88.95,2.10 89.40,90.60,2.12 91.05,93.35,2.14 91.60,97.20,2.17"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="3.65" length="4.67" shape="82.80,88.40,2.07 84.00,89.20,2.07 84.40,90.00,2.07 84.00,90.80,2.07 82.80,91.60,2.07"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="88.40,187.20,2.81 88.05,184.75,2.78 87.00,183.00,2.76 85.25,181.95,2.73 82.80,181.60,2.71"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="8.00" length="14.40" shape="88.40,187.20,2.81 88.40,172.80,2.71"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.00" length="4.07" shape="88.40,187.20,2.81 88.95,183.35,2.81 89.04,183.20,2.81"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="3.65" length="1.44" shape="88.40,187.20,2.81 89.20,186.00,2.81"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="8.00" length="10.13" shape="89.04,183.20,2.81 90.60,180.60,2.81 93.35,178.95,2.81 97.20,178.40,2.81"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="3.65" length="3.23" shape="89.20,186.00,2.81 90.00,185.60,2.81 90.80,186.00,2.81 91.60,187.20,2.81"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="97.20,181.60,2.81 94.75,181.95,2.81 93.00,183.00,2.81 91.95,184.75,2.81 91.60,187.20,2.81"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.00" length="14.40" shape="97.20,181.60,2.81 82.80,181.60,2.71"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.00" length="14.19" shape="97.20,181.60,2.81 93.35,181.05,2.78 90.60,179.40,2.76 88.95,176.65,2.73 88.40,172.80,2.71"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="3.65" length="4.67" shape="97.20,181.60,2.81 96.00,180.80,2.81 95.60,180.00,2.81 96.00,179.20,2.81 97.20,178.40,2.81"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="91.60,172.80,2.71 91.95,175.25,2.73 93.00,177.00,2.76 94.75,178.05,2.78 97.20,178.40,2.81"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="8.00" length="14.40" shape="91.60,172.80,2.71 91.60,187.20,2.81"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="8.00" length="4.07" shape="91.60,172.80,2.71 91.05,176.65,2.71 90.96,176.80,2.71"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="3.65" length="1.44" shape="91.60,172.80,2.71 90.80,174.00,2.71"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="8.00" length="10.13" shape="90.96,176.80,2.71 89.40,179.40,2.71 86.65,181.05,2.71 82.80,181.60,2.71"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="3.23" shape="90.80,174.00,2.71 90.00,174.40,2.71 89.20,174.00,2.71 88.40,172.80,2.71"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="82.80,178.40,2.71 85.25,178.05,2.71 87.00,177.00,2.71 88.05,175.25,2.71 88.40,172.80,2.71"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.00" length="14.40" shape="82.80,178.40,2.71 97.20,178.40,2.81"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="8.00" length="14.19" shape="82.80,178.40,2.71 86.65,178.95,2.73 89.40,180.60,2.76 91.05,183.35,2.78 91.60,187.20,2.81"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="3.65" length="4.67" shape="82.80,178.40,2.71 84.00,179.20,2.71 84.40,180.00,2.71 84.00,180.80,2.71 82.80,181.60,2.71"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="8.00" length="14.40" shape="97.20,271.60,3.44 82.80,271.60,3.34"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="8.00" length="4.07" shape="97.20,271.60,3.44 93.35,271.05,3.42 93.20,270.96,3.42"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="3.65" length="1.44" shape="97.20,271.60,3.44 96.00,270.80,3.44"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="8.00" length="10.13" shape="93.20,270.96,3.42 90.60,269.40,3.39 88.95,266.65,3.37 88.40,262.80,3.34"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="3.65" length="3.23" shape="96.00,270.80,3.44 95.60,270.00,3.44 96.00,269.20,3.44 97.20,268.40,3.44"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="9.03" shape="91.60,262.80,3.34 91.95,265.25,3.37 93.00,267.00,3.39 94.75,268.05,3.42 97.20,268.40,3.44"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.00" length="14.19" shape="91.60,262.80,3.34 91.05,266.65,3.34 89.40,269.40,3.34 86.65,271.05,3.34 82.80,271.60,3.34"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="3.65" length="4.67" shape="91.60,262.80,3.34 90.80,264.00,3.34 90.00,264.40,3.34 89.20,264.00,3.34 88.40,262.80,3.34"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.51" length="9.03" shape="82.80,268.40,3.34 85.25,268.05,3.34 87.00,267.00,3.34 88.05,265.25,3.34 88.40,262.80,3.34"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="8.00" length="14.40" shape="82.80,268.40,3.34 97.20,268.40,3.44"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="3.65" length="1.44" shape="82.80,268.40,3.34 84.00,269.20,3.34"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="3.65" length="3.23" shape="84.00,269.20,3.34 84.40,270.00,3.34 84.00,270.80,3.34 82.80,271.60,3.34"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="178.40,7.20,2.17 178.05,4.75,2.14 177.00,3.00,2.12 175.25,1.95,2.10 172.80,1.60,2.07"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="8.00" length="14.19" shape="178.40,7.20,2.17 178.95,3.35,2.17 180.60,0.60,2.17 183.35,-1.05,2.17 187.20,-1.60,2.17"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="3.65" length="4.67" shape="178.40,7.20,2.17 179.20,6.00,2.17 180.00,5.60,2.17 180.80,6.00,2.17 181.60,7.20,2.17"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="187.20,1.60,2.17 184.75,1.95,2.17 183.00,3.00,2.17 181.95,4.75,2.17 181.60,7.20,2.17"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="8.00" length="14.40" shape="187.20,1.60,2.17 172.80,1.60,2.07"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="3.65" length="1.44" shape="187.20,1.60,2.17 186.00,0.80,2.17"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="3.65" length="3.23" shape="186.00,0.80,2.17 185.60,0.00,2.17 186.00,-0.80,2.17 187.20,-1.60,2.17"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="8.00" length="14.40" shape="172.80,-1.60,2.07 187.20,-1.60,2.17"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="8.00" length="4.07" shape="172.80,-1.60,2.07 176.65,-1.05,2.10 176.80,-0.96,2.10"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="3.65" length="1.44" shape="172.80,-1.60,2.07 174.00,-0.80,2.07"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="8.00" length="10.13" shape="176.80,-0.96,2.10 179.40,0.60,2.12 181.05,3.35,2.14 181.60,7.20,2.17"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="3.65" length="3.23" shape="174.00,-0.80,2.07 174.40,0.00,2.07 174.00,0.80,2.07 172.80,1.60,2.07"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="178.40,97.20,2.81 178.05,94.75,2.78 177.00,93.00,2.76 175.25,91.95,2.73 172.80,91.60,2.71"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="8.00" length="14.40" shape="178.40,97.20,2.81 178.40,82.80,2.71"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.00" length="4.07" shape="178.40,97.20,2.81 178.95,93.35,2.81 179.04,93.20,2.81"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="3.65" length="1.44" shape="178.40,97.20,2.81 179.20,96.00,2.81"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="8.00" length="10.13" shape="179.04,93.20,2.81 180.60,90.60,2.81 183.35,88.95,2.81 187.20,88.40,2.81"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="3.65" length="3.23" shape="179.20,96.00,2.81 180.00,95.60,2.81 180.80,96.00,2.81 181.60,97.20,2.81"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="187.20,91.60,2.81 184.75,91.95,2.81 183.00,93.00,2.81 181.95,94.75,2.81 181.60,97.20,2.81"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.00" length="14.40" shape="187.20,91.60,2.81 172.80,91.60,2.71"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.00" length="14.19" shape="187.20,91.60,2.81 183.35,91.05,2.78 180.60,89.40,2.76 178.95,86.65,2.73 178.40,82.80,2.71"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="3.65" length="4.67" shape="187.20,91.60,2.81 186.00,90.80,2.81 185.60,90.00,2.81 186.00,89.20,2.81 187.20,88.40,2.81"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="181.60,82.80,2.71 181.95,85.25,2.73 183.00,87.00,2.76 184.75,88.05,2.78 187.20,88.40,2.81"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="8.00" length="14.40" shape="181.60,82.80,2.71 181.60,97.20,2.81"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="8.00" length="4.07" shape="181.60,82.80,2.71 181.05,86.65,2.71 180.96,86.80,2.71"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="3.65" length="1.44" shape="181.60,82.80,2.71 180.80,84.00,2.71"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="8.00" length="10.13" shape="180.96,86.80,2.71 179.40,89.40,2.71 176.65,91.05,2.71 172.80,91.60,2.71"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="3.23" shape="180.80,84.00,2.71 180.00,84.40,2.71 179.20,84.00,2.71 178.40,82.80,2.71"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="172.80,88.40,2.71 175.25,88.05,2.71 177.00,87.00,2.71 178.05,85.25,2.71 178.40,82.80,2.71"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.00" length="14.40" shape="172.80,88.40,2.71 187.20,88.40,2.81"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="8.00" length="14.19" shape="172.80,88.40,2.71 176.65,88.95,2.73 179.40,90.60,2.76 181.05,93.35,2.78 181.60,97.20,2.81"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="3.65" length="4.67" shape="172.80,88.40,2.71 174.00,89.20,2.71 174.40,90.00,2.71 174.00,90.80,2.71 172.80,91.60,2.71"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="178.40,187.20,3.44 178.05,184.75,3.42 177.00,183.00,3.39 175.25,181.95,3.37 172.80,181.60,3.34"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="8.00" length="14.40" shape="178.40,187.20,3.44 178.40,172.80,3.34"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.00" length="4.07" shape="178.40,187.20,3.44 178.95,183.35,3.44 179.04,183.20,3.44"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="3.65" length="1.44" shape="178.40,187.20,3.44 179.20,186.00,3.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="8.00" length="10.13" shape="179.04,183.20,3.44 180.60,180.60,3.44 183.35,178.95,3.44 187.20,178.40,3.44"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="3.65" length="3.23" shape="179.20,186.00,3.44 180.00,185.60,3.44 180.80,186.00,3.44 181.60,187.20,3.44"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="187.20,181.60,3.44 184.75,181.95,3.44 183.00,183.00,3.44 181.95,184.75,3.44 181.60,187.20,3.44"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.00" length="14.40" shape="187.20,181.60,3.44 172.80,181.60,3.34"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.00" length="14.19" shape="187.20,181.60,3.44 183.35,181.05,3.42 180.60,179.40,3.39 178.95,176.65,3.37 178.40,172.80,3.34"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="3.65" length="4.67" shape="187.20,181.60,3.44 186.00,180.80,3.44 185.60,180.00,3.44 186.00,179.20,3.44 187.20,178.40,3.44"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="181.60,172.80,3.34 181.95,175.25,3.37 183.00,177.00,3.39 184.75,178.05,3.42 187.20,178.40,3.44"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="8.00" length="14.40" shape="181.60,172.80,3.34 181.60,187.20,3.44"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="8.00" length="4.07" shape="181.60,172.80,3.34 181.05,176.65,3.34 180.96,176.80,3.34"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="3.65" length="1.44" shape="181.60,172.80,3.34 180.80,174.00,3.34"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="8.00" length="10.13" shape="180.96,176.80,3.34 179.40,179.40,3.34 176.65,181.05,3.34 172.80,181.60,3.34"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="3.23" shape="180.80,174.00,3.34 180.00,174.40,3.34 179.20,174.00,3.34 178.40,172.80,3.34"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="172.80,178.40,3.34 175.25,178.05,3.34 177.00,177.00,3.34 178.05,175.25,3.34 178.40,172.80,3.34"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.00" length="14.40" shape="172.80,178.40,3.34 187.20,178.40,3.44"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="8.00" length="14.19" shape="172.80,178.40,3.34 176.65,178.95,3.37 179.40,180.60,3.39 181.05,183.35,3.42 181.60,187.20,3.44"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="3.65" length="4.67" shape="172.80,178.40,3.34 174.00,179.20,3.34 174.40,180.00,3.34 174.00,180.80,3.34 172.80,181.60,3.34"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="8.00" length="14.40" shape="187.20,271.60,4.08 172.80,271.60,3.98"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="8.00" length="4.07" shape="187.20,271.60,4.08 183.35,271.05,4.05 183.20,270.96,4.05"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="3.65" length="1.44" shape="187.20,271.60,4.08 186.00,270.80,4.08"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="8.00" length="10.13" shape="183.20,270.96,4.05 180.60,269.40,4.03 178.95,266.65,4.01 178.40,262.80,3.98"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="3.65" length="3.23" shape="186.00,270.80,4.08 185.60,270.00,4.08 186.00,269.20,4.08 187.20,268.40,4.08"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="9.03" shape="181.60,262.80,3.98 181.95,265.25,4.01 183.00,267.00,4.03 184.75,268.05,4.05 187.20,268.40,4.08"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="8.00" length="14.19" shape="181.60,262.80,3.98 181.05,266.65,3.98 179.40,269.40,3.98 176.65,271.05,3.98 172.80,271.60,3.98"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="3.65" length="4.67" shape="181.60,262.80,3.98 180.80,264.00,3.98 180.00,264.40,3.98 179.20,264.00,3.98 178.40,262.80,3.98"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="172.80,268.40,3.98 175.25,268.05,3.98 177.00,267.00,3.98 178.05,265.25,3.98 178.40,262.80,3.98"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="8.00" length="14.40" shape="172.80,268.40,3.98 187.20,268.40,4.08"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="3.65" length="1.44" shape="172.80,268.40,3.98 174.00,269.20,3.98"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="3.65" length="3.23" shape="174.00,269.20,3.98 174.40,270.00,3.98 174.00,270.80,3.98 172.80,271.60,3.98"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="3.90" length="2.58" shape="268.40,3.20,2.78 268.30,2.50,2.77 268.00,2.00,2.76 267.50,1.70,2.75 266.80,1.60,2.74"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="6.08" length="7.74" shape="266.80,-1.60,2.74 268.90,-1.30,2.75 270.40,-0.40,2.76 271.30,1.10,2.77 271.60,3.20,2.78"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="268.40,97.20,3.44 268.05,94.75,3.42 267.00,93.00,3.39 265.25,91.95,3.37 262.80,91.60,3.34"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="8.00" length="14.40" shape="268.40,97.20,3.44 268.40,82.80,3.34"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="3.65" length="1.44" shape="268.40,97.20,3.44 269.20,96.00,3.44"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="3.65" length="3.23" shape="269.20,96.00,3.44 270.00,95.60,3.44 270.80,96.00,3.44 271.60,97.20,3.44"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="8.00" length="14.40" shape="271.60,82.80,3.34 271.60,97.20,3.44"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="8.00" length="4.07" shape="271.60,82.80,3.34 271.05,86.65,3.34 270.96,86.80,3.34"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="3.65" length="1.44" shape="271.60,82.80,3.34 270.80,84.00,3.34"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="8.00" length="10.13" shape="270.96,86.80,3.34 269.40,89.40,3.34 266.65,91.05,3.34 262.80,91.60,3.34"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="3.65" length="3.23" shape="270.80,84.00,3.34 270.00,84.40,3.34 269.20,84.00,3.34 268.40,82.80,3.34"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="262.80,88.40,3.34 265.25,88.05,3.34 267.00,87.00,3.34 268.05,85.25,3.34 268.40,82.80,3.34"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="8.00" length="14.19" shape="262.80,88.40,3.34 266.65,88.95,3.37 269.40,90.60,3.39 271.05,93.35,3.42 271.60,97.20,3.44"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="3.65" length="4.67" shape="262.80,88.40,3.34 264.00,89.20,3.34 264.40,90.00,3.34 264.00,90.80,3.34 262.80,91.60,3.34"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="268.40,187.20,4.08 268.05,184.75,4.05 267.00,183.00,4.03 265.25,181.95,4.01 262.80,181.60,3.98"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="8.00" length="14.40" shape="268.40,187.20,4.08 268.40,172.80,3.98"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="3.65" length="1.44" shape="268.40,187.20,4.08 269.20,186.00,4.08"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="3.65" length="3.23" shape="269.20,186.00,4.08 270.00,185.60,4.08 270.80,186.00,4.08 271.60,187.20,4.08"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="8.00" length="14.40" shape="271.60,172.80,3.98 271.60,187.20,4.08"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="8.00" length="4.07" shape="271.60,172.80,3.98 271.05,176.65,3.98 270.96,176.80,3.98"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="3.65" length="1.44" shape="271.60,172.80,3.98 270.80,174.00,3.98"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="8.00" length="10.13" shape="270.96,176.80,3.98 269.40,179.40,3.98 266.65,181.05,3.98 262.80,181.60,3.98"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="3.65" length="3.23" shape="270.80,174.00,3.98 270.00,174.40,3.98 269.20,174.00,3.98 268.40,172.80,3.98"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.51" length="9.03" shape="262.80,178.40,3.98 265.25,178.05,3.98 267.00,177.00,3.98 268.05,175.25,3.98 268.40,172.80,3.98"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="8.00" length="14.19" shape="262.80,178.40,3.98 266.65,178.95,4.01 269.40,180.60,4.03 271.05,183.35,4.05 271.60,187.20,4.08"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="3.65" length="4.67" shape="262.80,178.40,3.98 264.00,179.20,3.98 264.40,180.00,3.98 264.00,180.80,3.98 262.80,181.60,3.98"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.08" length="7.74" shape="271.60,266.80,4.65 271.30,268.90,4.65 270.40,270.40,4.65 268.90,271.30,4.65 266.80,271.60,4.65"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="3.90" length="2.58" shape="266.80,268.40,4.65 267.50,268.30,4.65 268.00,268.00,4.65 268.30,267.50,4.65 268.40,266.80,4.65"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1" shape="0.00,0.00,0.85 0.00,4.00,0.88 0.00,6.00,0.89 0.00,8.00,0.90 0.00,10.00,0.92 0.00,12.00,0.93 0.00,14.00,0.95 0.00,16.00,0.96 0.00,18.00,0.98 0.00,20.00,0.99 0.00,22.00,1.00 0.00,24.00,1.02 0.00,26.00,1.03 0.00,28.00,1.05 0.00,30.00,1.06 0.00,32.00,1.08 0.00,34.00,1.09 0.00,36.00,1.10 0.00,38.00,1.12 0.00,40.00,1.13 0.00,42.00,1.15 0.00,44.00,1.16 0.00,46.00,1.17 0.00,48.00,1.19 0.00,50.00,1.20 0.00,52.00,1.22 0.00,54.00,1.23 0.00,56.00,1.24 0.00,58.00,1.26 0.00,60.00,1.27 0.00,62.00,1.29 0.00,64.00,1.30 0.00,66.00,1.32 0.00,68.00,1.33 0.00,70.00,1.34 0.00,72.00,1.36 0.00,74.00,1.37 0.00,76.00,1.39 0.00,78.00,1.40 0.00,80.00,1.41 0.00,82.00,1.43 0.00,90.00,1.48">
        <lane id="A0A1_0" index="0" speed="8.00" length="79.60" shape="1.60,3.20,0.87 1.60,4.00,0.88 1.60,6.00,0.89 1.60,8.00,0.90 1.60,10.00,0.92 1.60,12.00,0.93 1.60,14.00,0.95 1.60,16.00,0.96 1.60,18.00,0.98 1.60,20.00,0.99 1.60,22.00,1.00 1.60,24.00,1.02 1.60,26.00,1.03 1.60,28.00,1.05 1.60,30.00,1.06 1.60,32.00,1.08 1.60,34.00,1.09 1.60,36.00,1.10 1.60,38.00,1.12 1.60,40.00,1.13 1.60,42.00,1.15 1.60,44.00,1.16 1.60,46.00,1.17 1.60,48.00,1.19 1.60,50.00,1.20 1.60,52.00,1.22 1.60,54.00,1.23 1.60,56.00,1.24 1.60,58.00,1.26 1.60,60.00,1.27 1.60,62.00,1.29 1.60,64.00,1.30 1.60,66.00,1.32 1.60,68.00,1.33 1.60,70.00,1.34 1.60,72.00,1.36 1.60,74.00,1.37 1.60,76.00,1.39 1.60,78.00,1.40 1.60,80.00,1.41 1.60,82.00,1.43 1.60,82.80,1.44"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1" shape="0.00,0.00,0.85 4.00,0.00,0.88 6.00,0.00,0.89 8.00,0.00,0.90 10.00,0.00,0.92 12.00,0.00,0.93 14.00,0.00,0.95 16.00,0.00,0.96 18.00,0.00,0.98 20.00,0.00,0.99 22.00,0.00,1.00 24.00,0.00,1.02 26.00,0.00,1.03 28.00,0.00,1.05 30.00,0.00,1.06 32.00,0.00,1.08 34.00,0.00,1.09 36.00,0.00,1.10 38.00,0.00,1.12 40.00,0.00,1.13 42.00,0.00,1.15 44.00,0.00,1.16 46.00,0.00,1.17 48.00,0.00,1.19 50.00,0.00,1.20 52.00,0.00,1.22 54.00,0.00,1.23 56.00,0.00,1.24 58.00,0.00,1.26 60.00,0.00,1.27 62.00,0.00,1.29 64.00,0.00,1.30 66.00,0.00,1.32 68.00,0.00,1.33 70.00,0.00,1.34 72.00,0.00,1.36 74.00,0.00,1.37 76.00,0.00,1.39 78.00,0.00,1.40 80.00,0.00,1.41 82.00,0.00,1.43 90.00,0.00,1.48">
        <lane id="A0B0_0" index="0" speed="8.00" length="79.60" shape="3.20,-1.60,0.87 4.00,-1.60,0.88 6.00,-1.60,0.89 8.00,-1.60,0.90 10.00,-1.60,0.92 12.00,-1.60,0.93 14.00,-1.60,0.95 16.00,-1.60,0.96 18.00,-1.60,0.98 20.00,-1.60,0.99 22.00,-1.60,1.00 24.00,-1.60,1.02 26.00,-1.60,1.03 28.00,-1.60,1.05 30.00,-1.60,1.06 32.00,-1.60,1.08 34.00,-1.60,1.09 36.00,-1.60,1.10 38.00,-1.60,1.12 40.00,-1.60,1.13 42.00,-1.60,1.15 44.00,-1.60,1.16 46.00,-1.60,1.17 48.00,-1.60,1.19 50.00,-1.60,1.20 52.00,-1.60,1.22 54.00,-1.60,1.23 56.00,-1.60,1.24 58.00,-1.60,1.26 60.00,-1.60,1.27 62.00,-1.60,1.29 64.00,-1.60,1.30 66.00,-1.60,1.32 68.00,-1.60,1.33 70.00,-1.60,1.34 72.00,-1.60,1.36 74.00,-1.60,1.37 76.00,-1.60,1.39 78.00,-1.60,1.40 80.00,-1.60,1.41 82.00,-1.60,1.43 82.80,-1.60,1.44"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1" shape="0.00,90.00,1.48 0.00,82.00,1.43 0.00,80.00,1.41 0.00,78.00,1.40 0.00,76.00,1.39 0.00,74.00,1.37 0.00,72.00,1.36 0.00,70.00,1.34 0.00,68.00,1.33 0.00,66.00,1.32 0.00,64.00,1.30 0.00,62.00,1.29 0.00,60.00,1.27 0.00,58.00,1.26 0.00,56.00,1.24 0.00,54.00,1.23 0.00,52.00,1.22 0.00,50.00,1.20 0.00,48.00,1.19 0.00,46.00,1.17 0.00,44.00,1.16 0.00,42.00,1.15 0.00,40.00,1.13 0.00,38.00,1.12 0.00,36.00,1.10 0.00,34.00,1.09 0.00,32.00,1.08 0.00,30.00,1.06 0.00,28.00,1.05 0.00,26.00,1.03 0.00,24.00,1.02 0.00,22.00,1.00 0.00,20.00,0.99 0.00,18.00,0.98 0.00,16.00,0.96 0.00,14.00,0.95 0.00,12.00,0.93 0.00,10.00,0.92 0.00,8.00,0.90 0.00,6.00,0.89 0.00,4.00,0.88 0.00,0.00,0.85">
        <lane id="A1A0_0" index="0" speed="8.00" length="79.60" shape="-1.60,82.80,1.44 -1.60,82.00,1.43 -1.60,80.00,1.41 -1.60,78.00,1.40 -1.60,76.00,1.39 -1.60,74.00,1.37 -1.60,72.00,1.36 -1.60,70.00,1.34 -1.60,68.00,1.33 -1.60,66.00,1.32 -1.60,64.00,1.30 -1.60,62.00,1.29 -1.60,60.00,1.27 -1.60,58.00,1.26 -1.60,56.00,1.24 -1.60,54.00,1.23 -1.60,52.00,1.22 -1.60,50.00,1.20 -1.60,48.00,1.19 -1.60,46.00,1.17 -1.60,44.00,1.16 -1.60,42.00,1.15 -1.60,40.00,1.13 -1.60,38.00,1.12 -1.60,36.00,1.10 -1.60,34.00,1.09 -1.60,32.00,1.08 -1.60,30.00,1.06 -1.60,28.00,1.05 -1.60,26.00,1.03 -1.60,24.00,1.02 -1.60,22.00,1.00 -1.60,20.00,0.99 -1.60,18.00,0.98 -1.60,16.00,0.96 -1.60,14.00,0.95 -1.60,12.00,0.93 -1.60,10.00,0.92 -1.60,8.00,0.90 -1.60,6.00,0.89 -1.60,4.00,0.88 -1.60,3.20,0.87"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1" shape="0.00,90.00,1.48 0.00,98.00,1.54 0.00,100.00,1.56 0.00,102.00,1.57 0.00,104.00,1.58 0.00,106.00,1.60 0.00,108.00,1.61 0.00,110.00,1.63 0.00,112.00,1.64 0.00,114.00,1.66 0.00,116.00,1.67 0.00,118.00,1.68 0.00,120.00,1.70 0.00,122.00,1.71 0.00,124.00,1.72 0.00,126.00,1.74 0.00,128.00,1.75 0.00,130.00,1.77 0.00,132.00,1.78 0.00,134.00,1.80 0.00,136.00,1.81 0.00,138.00,1.82 0.00,140.00,1.84 0.00,142.00,1.85 0.00,144.00,1.87 0.00,146.00,1.88 0.00,148.00,1.90 0.00,150.00,1.91 0.00,152.00,1.92 0.00,154.00,1.94 0.00,156.00,1.95 0.00,158.00,1.97 0.00,160.00,1.98 0.00,162.00,1.99 0.00,164.00,2.01 0.00,166.00,2.02 0.00,168.00,2.04 0.00,170.00,2.05 0.00,172.00,2.06 0.00,180.00,2.12">
        <lane id="A1A2_0" index="0" speed="8.00" length="75.60" shape="1.60,97.20,1.53 1.60,98.00,1.54 1.60,100.00,1.56 1.60,102.00,1.57 1.60,104.00,1.58 1.60,106.00,1.60 1.60,108.00,1.61 1.60,110.00,1.63 1.60,112.00,1.64 1.60,114.00,1.66 1.60,116.00,1.67 1.60,118.00,1.68 1.60,120.00,1.70 1.60,122.00,1.71 1.60,124.00,1.72 1.60,126.00,1.74 1.60,128.00,1.75 1.60,130.00,1.77 1.60,132.00,1.78 1.60,134.00,1.80 1.60,136.00,1.81 1.60,138.00,1.82 1.60,140.00,1.84 1.60,142.00,1.85 1.60,144.00,1.87 1.60,146.00,1.88 1.60,148.00,1.90 1.60,150.00,1.91 1.60,152.00,1.92 1.60,154.00,1.94 1.60,156.00,1.95 1.60,158.00,1.97 1.60,160.00,1.98 1.60,162.00,1.99 1.60,164.00,2.01 1.60,166.00,2.02 1.60,168.00,2.04 1.60,170.00,2.05 1.60,172.00,2.06 1.60,172.80,2.07"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1" shape="0.00,90.00,1.48 8.00,90.00,1.54 10.00,90.00,1.56 12.00,90.00,1.57 14.00,90.00,1.58 16.00,90.00,1.60 18.00,90.00,1.61 20.00,90.00,1.63 22.00,90.00,1.64 24.00,90.00,1.66 26.00,90.00,1.67 28.00,90.00,1.68 30.00,90.00,1.70 32.00,90.00,1.71 34.00,90.00,1.72 36.00,90.00,1.74 38.00,90.00,1.75 40.00,90.00,1.77 42.00,90.00,1.78 44.00,90.00,1.80 46.00,90.00,1.81 48.00,90.00,1.82 50.00,90.00,1.84 52.00,90.00,1.85 54.00,90.00,1.87 56.00,90.00,1.88 58.00,90.00,1.90 60.00,90.00,1.91 62.00,90.00,1.92 64.00,90.00,1.94 66.00,90.00,1.95 68.00,90.00,1.97 70.00,90.00,1.98 72.00,90.00,1.99 74.00,90.00,2.01 76.00,90.00,2.02 78.00,90.00,2.04 80.00,90.00,2.05 82.00,90.00,2.06 90.00,90.00,2.12">
        <lane id="A1B1_0" index="0" speed="8.00" length="75.60" shape="7.20,88.40,1.53 8.00,88.40,1.54 10.00,88.40,1.56 12.00,88.40,1.57 14.00,88.40,1.58 16.00,88.40,1.60 18.00,88.40,1.61 20.00,88.40,1.63 22.00,88.40,1.64 24.00,88.40,1.66 26.00,88.40,1.67 28.00,88.40,1.68 30.00,88.40,1.70 32.00,88.40,1.71 34.00,88.40,1.72 36.00,88.40,1.74 38.00,88.40,1.75 40.00,88.40,1.77 42.00,88.40,1.78 44.00,88.40,1.80 46.00,88.40,1.81 48.00,88.40,1.82 50.00,88.40,1.84 52.00,88.40,1.85 54.00,88.40,1.87 56.00,88.40,1.88 58.00,88.40,1.90 60.00,88.40,1.91 62.00,88.40,1.92 64.00,88.40,1.94 66.00,88.40,1.95 68.00,88.40,1.97 70.00,88.40,1.98 72.00,88.40,1.99 74.00,88.40,2.01 76.00,88.40,2.02 78.00,88.40,2.04 80.00,88.40,2.05 82.00,88.40,2.06 82.80,88.40,2.07"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1" shape="0.00,180.00,2.12 0.00,172.00,2.06 0.00,170.00,2.05 0.00,168.00,2.04 0.00,166.00,2.02 0.00,164.00,2.01 0.00,162.00,1.99 0.00,160.00,1.98 0.00,158.00,1.97 0.00,156.00,1.95 0.00,154.00,1.94 0.00,152.00,1.92 0.00,150.00,1.91 0.00,148.00,1.90 0.00,146.00,1.88 0.00,144.00,1.87 0.00,142.00,1.85 0.00,140.00,1.84 0.00,138.00,1.82 0.00,136.00,1.81 0.00,134.00,1.80 0.00,132.00,1.78 0.00,130.00,1.77 0.00,128.00,1.75 0.00,126.00,1.74 0.00,124.00,1.72 0.00,122.00,1.71 0.00,120.00,1.70 0.00,118.00,1.68 0.00,116.00,1.67 0.00,114.00,1.66 0.00,112.00,1.64 0.00,110.00,1.63 0.00,108.00,1.61 0.00,106.00,1.60 0.00,104.00,1.58 0.00,102.00,1.57 0.00,100.00,1.56 0.00,98.00,1.54 0.00,90.00,1.48">
        <lane id="A2A1_0" index="0" speed="8.00" length="75.60" shape="-1.60,172.80,2.07 -1.60,172.00,2.06 -1.60,170.00,2.05 -1.60,168.00,2.04 -1.60,166.00,2.02 -1.60,164.00,2.01 -1.60,162.00,1.99 -1.60,160.00,1.98 -1.60,158.00,1.97 -1.60,156.00,1.95 -1.60,154.00,1.94 -1.60,152.00,1.92 -1.60,150.00,1.91 -1.60,148.00,1.90 -1.60,146.00,1.88 -1.60,144.00,1.87 -1.60,142.00,1.85 -1.60,140.00,1.84 -1.60,138.00,1.82 -1.60,136.00,1.81 -1.60,134.00,1.80 -1.60,132.00,1.78 -1.60,130.00,1.77 -1.60,128.00,1.75 -1.60,126.00,1.74 -1.60,124.00,1.72 -1.60,122.00,1.71 -1.60,120.00,1.70 -1.60,118.00,1.68 -1.60,116.00,1.67 -1.60,114.00,1.66 -1.60,112.00,1.64 -1.60,110.00,1.63 -1.60,108.00,1.61 -1.60,106.00,1.60 -1.60,104.00,1.58 -1.60,102.00,1.57 -1.60,100.00,1.56 -1.60,98.00,1.54 -1.60,97.20,1.53"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1" shape="0.00,180.00,2.12 0.00,188.00,2.18 0.00,190.00,2.19 0.00,192.00,2.21 0.00,194.00,2.22 0.00,196.00,2.23 0.00,198.00,2.25 0.00,200.00,2.26 0.00,202.00,2.28 0.00,204.00,2.29 0.00,206.00,2.30 0.00,208.00,2.32 0.00,210.00,2.33 0.00,212.00,2.35 0.00,214.00,2.36 0.00,216.00,2.38 0.00,218.00,2.39 0.00,220.00,2.40 0.00,222.00,2.42 0.00,224.00,2.43 0.00,226.00,2.45 0.00,228.00,2.46 0.00,230.00,2.48 0.00,232.00,2.49 0.00,234.00,2.50 0.00,236.00,2.52 0.00,238.00,2.53 0.00,240.00,2.55 0.00,242.00,2.56 0.00,244.00,2.57 0.00,246.00,2.59 0.00,248.00,2.60 0.00,250.00,2.62 0.00,252.00,2.63 0.00,254.00,2.64 0.00,256.00,2.66 0.00,258.00,2.67 0.00,260.00,2.69 0.00,262.00,2.70 0.00,264.00,2.72 0.00,266.00,2.73 0.00,270.00,2.76">
        <lane id="A2A3_0" index="0" speed="8.00" length="79.60" shape="1.60,187.20,2.17 1.60,188.00,2.18 1.60,190.00,2.19 1.60,192.00,2.21 1.60,194.00,2.22 1.60,196.00,2.23 1.60,198.00,2.25 1.60,200.00,2.26 1.60,202.00,2.28 1.60,204.00,2.29 1.60,206.00,2.30 1.60,208.00,2.32 1.60,210.00,2.33 1.60,212.00,2.35 1.60,214.00,2.36 1.60,216.00,2.38 1.60,218.00,2.39 1.60,220.00,2.40 1.60,222.00,2.42 1.60,224.00,2.43 1.60,226.00,2.45 1.60,228.00,2.46 1.60,230.00,2.48 1.60,232.00,2.49 1.60,234.00,2.50 1.60,236.00,2.52 1.60,238.00,2.53 1.60,240.00,2.55 1.60,242.00,2.56 1.60,244.00,2.57 1.60,246.00,2.59 1.60,248.00,2.60 1.60,250.00,2.62 1.60,252.00,2.63 1.60,254.00,2.64 1.60,256.00,2.66 1.60,258.00,2.67 1.60,260.00,2.69 1.60,262.00,2.70 1.60,264.00,2.72 1.60,266.00,2.73 1.60,266.80,2.74"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1" shape="0.00,180.00,2.12 8.00,180.00,2.18 10.00,180.00,2.19 12.00,180.00,2.21 14.00,180.00,2.22 16.00,180.00,2.23 18.00,180.00,2.25 20.00,180.00,2.26 22.00,180.00,2.28 24.00,180.00,2.29 26.00,180.00,2.30 28.00,180.00,2.32 30.00,180.00,2.33 32.00,180.00,2.35 34.00,180.00,2.36 36.00,180.00,2.38 38.00,180.00,2.39 40.00,180.00,2.40 42.00,180.00,2.42 44.00,180.00,2.43 46.00,180.00,2.45 48.00,180.00,2.46 50.00,180.00,2.48 52.00,180.00,2.49 54.00,180.00,2.50 56.00,180.00,2.52 58.00,180.00,2.53 60.00,180.00,2.55 62.00,180.00,2.56 64.00,180.00,2.57 66.00,180.00,2.59 68.00,180.00,2.60 70.00,180.00,2.62 72.00,180.00,2.63 74.00,180.00,2.64 76.00,180.00,2.66 78.00,180.00,2.67 80.00,180.00,2.69 82.00,180.00,2.70 90.00,180.00,2.76">
        <lane id="A2B2_0" index="0" speed="8.00" length="75.60" shape="7.20,178.40,2.17 8.00,178.40,2.18 10.00,178.40,2.19 12.00,178.40,2.21 14.00,178.40,2.22 16.00,178.40,2.23 18.00,178.40,2.25 20.00,178.40,2.26 22.00,178.40,2.28 24.00,178.40,2.29 26.00,178.40,2.30 28.00,178.40,2.32 30.00,178.40,2.33 32.00,178.40,2.35 34.00,178.40,2.36 36.00,178.40,2.38 38.00,178.40,2.39 40.00,178.40,2.40 42.00,178.40,2.42 44.00,178.40,2.43 46.00,178.40,2.45 48.00,178.40,2.46 50.00,178.40,2.48 52.00,178.40,2.49 54.00,178.40,2.50 56.00,178.40,2.52 58.00,178.40,2.53 60.00,178.40,2.55 62.00,178.40,2.56 64.00,178.40,2.57 66.00,178.40,2.59 68.00,178.40,2.60 70.00,178.40,2.62 72.00,178.40,2.63 74.00,178.40,2.64 76.00,178.40,2.66 78.00,178.40,2.67 80.00,178.40,2.69 82.00,178.40,2.70 82.80,178.40,2.71"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1" shape="0.00,270.00,2.76 0.00,266.00,2.73 0.00,264.00,2.72 0.00,262.00,2.70 0.00,260.00,2.69 0.00,258.00,2.67 0.00,256.00,2.66 0.00,254.00,2.64 0.00,252.00,2.63 0.00,250.00,2.62 0.00,248.00,2.60 0.00,246.00,2.59 0.00,244.00,2.57 0.00,242.00,2.56 0.00,240.00,2.55 0.00,238.00,2.53 0.00,236.00,2.52 0.00,234.00,2.50 0.00,232.00,2.49 0.00,230.00,2.48 0.00,228.00,2.46 0.00,226.00,2.45 0.00,224.00,2.43 0.00,222.00,2.42 0.00,220.00,2.40 0.00,218.00,2.39 0.00,216.00,2.38 0.00,214.00,2.36 0.00,212.00,2.35 0.00,210.00,2.33 0.00,208.00,2.32 0.00,206.00,2.30 0.00,204.00,2.29 0.00,202.00,2.28 0.00,200.00,2.26 0.00,198.00,2.25 0.00,196.00,2.23 0.00,194.00,2.22 0.00,192.00,2.21 0.00,190.00,2.19 0.00,188.00,2.18 0.00,180.00,2.12">
        <lane id="A3A2_0" index="0" speed="8.00" length="79.60" shape="-1.60,266.80,2.74 -1.60,266.00,2.73 -1.60,264.00,2.72 -1.60,262.00,2.70 -1.60,260.00,2.69 -1.60,258.00,2.67 -1.60,256.00,2.66 -1.60,254.00,2.64 -1.60,252.00,2.63 -1.60,250.00,2.62 -1.60,248.00,2.60 -1.60,246.00,2.59 -1.60,244.00,2.57 -1.60,242.00,2.56 -1.60,240.00,2.55 -1.60,238.00,2.53 -1.60,236.00,2.52 -1.60,234.00,2.50 -1.60,232.00,2.49 -1.60,230.00,2.48 -1.60,228.00,2.46 -1.60,226.00,2.45 -1.60,224.00,2.43 -1.60,222.00,2.42 -1.60,220.00,2.40 -1.60,218.00,2.39 -1.60,216.00,2.38 -1.60,214.00,2.36 -1.60,212.00,2.35 -1.60,210.00,2.33 -1.60,208.00,2.32 -1.60,206.00,2.30 -1.60,204.00,2.29 -1.60,202.00,2.28 -1.60,200.00,2.26 -1.60,198.00,2.25 -1.60,196.00,2.23 -1.60,194.00,2.22 -1.60,192.00,2.21 -1.60,190.00,2.19 -1.60,188.00,2.18 -1.60,187.20,2.17"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1" shape="0.00,270.00,2.76 4.00,270.00,2.79 6.00,270.00,2.80 8.00,270.00,2.81 10.00,270.00,2.83 12.00,270.00,2.84 14.00,270.00,2.86 16.00,270.00,2.87 18.00,270.00,2.88 20.00,270.00,2.90 22.00,270.00,2.91 24.00,270.00,2.93 26.00,270.00,2.94 28.00,270.00,2.96 30.00,270.00,2.97 32.00,270.00,2.98 34.00,270.00,3.00 36.00,270.00,3.01 38.00,270.00,3.03 40.00,270.00,3.04 42.00,270.00,3.06 44.00,270.00,3.07 46.00,270.00,3.08 48.00,270.00,3.10 50.00,270.00,3.11 52.00,270.00,3.12 54.00,270.00,3.14 56.00,270.00,3.15 58.00,270.00,3.17 60.00,270.00,3.18 62.00,270.00,3.20 64.00,270.00,3.21 66.00,270.00,3.22 68.00,270.00,3.24 70.00,270.00,3.25 72.00,270.00,3.27 74.00,270.00,3.28 76.00,270.00,3.30 78.00,270.00,3.31 80.00,270.00,3.32 82.00,270.00,3.34 90.00,270.00,3.39">
        <lane id="A3B3_0" index="0" speed="8.00" length="79.60" shape="3.20,268.40,2.78 4.00,268.40,2.79 6.00,268.40,2.80 8.00,268.40,2.81 10.00,268.40,2.83 12.00,268.40,2.84 14.00,268.40,2.86 16.00,268.40,2.87 18.00,268.40,2.88 20.00,268.40,2.90 22.00,268.40,2.91 24.00,268.40,2.93 26.00,268.40,2.94 28.00,268.40,2.96 30.00,268.40,2.97 32.00,268.40,2.98 34.00,268.40,3.00 36.00,268.40,3.01 38.00,268.40,3.03 40.00,268.40,3.04 42.00,268.40,3.06 44.00,268.40,3.07 46.00,268.40,3.08 48.00,268.40,3.10 50.00,268.40,3.11 52.00,268.40,3.12 54.00,268.40,3.14 56.00,268.40,3.15 58.00,268.40,3.17 60.00,268.40,3.18 62.00,268.40,3.20 64.00,268.40,3.21 66.00,268.40,3.22 68.00,268.40,3.24 70.00,268.40,3.25 72.00,268.40,3.27 74.00,268.40,3.28 76.00,268.40,3.30 78.00,268.40,3.31 80.00,268.40,3.32 82.00,268.40,3.34 82.80,268.40,3.34"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1" shape="90.00,0.00,1.48 82.00,0.00,1.43 80.00,0.00,1.41 78.00,0.00,1.40 76.00,0.00,1.39 74.00,0.00,1.37 72.00,0.00,1.36 70.00,0.00,1.34 68.00,0.00,1.33 66.00,0.00,1.32 64.00,0.00,1.30 62.00,0.00,1.29 60.00,0.00,1.27 58.00,0.00,1.26 56.00,0.00,1.24 54.00,0.00,1.23 52.00,0.00,1.22 50.00,0.00,1.20 48.00,0.00,1.19 46.00,0.00,1.17 44.00,0.00,1.16 42.00,0.00,1.15 40.00,0.00,1.13 38.00,0.00,1.12 36.00,0.00,1.10 34.00,0.00,1.09 32.00,0.00,1.08 30.00,0.00,1.06 28.00,0.00,1.05 26.00,0.00,1.03 24.00,0.00,1.02 22.00,0.00,1.00 20.00,0.00,0.99 18.00,0.00,0.98 16.00,0.00,0.96 14.00,0.00,0.95 12.00,0.00,0.93 10.00,0.00,0.92 8.00,0.00,0.90 6.00,0.00,0.89 4.00,0.00,0.88 0.00,0.00,0.85">
        <lane id="B0A0_0" index="0" speed="8.00" length="79.60" shape="82.80,1.60,1.44 82.00,1.60,1.43 80.00,1.60,1.41 78.00,1.60,1.40 76.00,1.60,1.39 74.00,1.60,1.37 72.00,1.60,1.36 70.00,1.60,1.34 68.00,1.60,1.33 66.00,1.60,1.32 64.00,1.60,1.30 62.00,1.60,1.29 60.00,1.60,1.27 58.00,1.60,1.26 56.00,1.60,1.24 54.00,1.60,1.23 52.00,1.60,1.22 50.00,1.60,1.20 48.00,1.60,1.19 46.00,1.60,1.17 44.00,1.60,1.16 42.00,1.60,1.15 40.00,1.60,1.13 38.00,1.60,1.12 36.00,1.60,1.10 34.00,1.60,1.09 32.00,1.60,1.08 30.00,1.60,1.06 28.00,1.60,1.05 26.00,1.60,1.03 24.00,1.60,1.02 22.00,1.60,1.00 20.00,1.60,0.99 18.00,1.60,0.98 16.00,1.60,0.96 14.00,1.60,0.95 12.00,1.60,0.93 10.00,1.60,0.92 8.00,1.60,0.90 6.00,1.60,0.89 4.00,1.60,0.88 3.20,1.60,0.87"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1" shape="90.00,0.00,1.48 90.00,8.00,1.54 90.00,10.00,1.56 90.00,12.00,1.57 90.00,14.00,1.58 90.00,16.00,1.60 90.00,18.00,1.61 90.00,20.00,1.63 90.00,22.00,1.64 90.00,24.00,1.66 90.00,26.00,1.67 90.00,28.00,1.68 90.00,30.00,1.70 90.00,32.00,1.71 90.00,34.00,1.72 90.00,36.00,1.74 90.00,38.00,1.75 90.00,40.00,1.77 90.00,42.00,1.78 90.00,44.00,1.80 90.00,46.00,1.81 90.00,48.00,1.82 90.00,50.00,1.84 90.00,52.00,1.85 90.00,54.00,1.87 90.00,56.00,1.88 90.00,58.00,1.90 90.00,60.00,1.91 90.00,62.00,1.92 90.00,64.00,1.94 90.00,66.00,1.95 90.00,68.00,1.97 90.00,70.00,1.98 90.00,72.00,1.99 90.00,74.00,2.01 90.00,76.00,2.02 90.00,78.00,2.04 90.00,80.00,2.05 90.00,82.00,2.06 90.00,90.00,2.12">
        <lane id="B0B1_0" index="0" speed="8.00" length="75.60" shape="91.60,7.20,1.53 91.60,8.00,1.54 91.60,10.00,1.56 91.60,12.00,1.57 91.60,14.00,1.58 91.60,16.00,1.60 91.60,18.00,1.61 91.60,20.00,1.63 91.60,22.00,1.64 91.60,24.00,1.66 91.60,26.00,1.67 91.60,28.00,1.68 91.60,30.00,1.70 91.60,32.00,1.71 91.60,34.00,1.72 91.60,36.00,1.74 91.60,38.00,1.75 91.60,40.00,1.77 91.60,42.00,1.78 91.60,44.00,1.80 91.60,46.00,1.81 91.60,48.00,1.82 91.60,50.00,1.84 91.60,52.00,1.85 91.60,54.00,1.87 91.60,56.00,1.88 91.60,58.00,1.90 91.60,60.00,1.91 91.60,62.00,1.92 91.60,64.00,1.94 91.60,66.00,1.95 91.60,68.00,1.97 91.60,70.00,1.98 91.60,72.00,1.99 91.60,74.00,2.01 91.60,76.00,2.02 91.60,78.00,2.04 91.60,80.00,2.05 91.60,82.00,2.06 91.60,82.80,2.07"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1" shape="90.00,0.00,1.48 98.00,0.00,1.54 100.00,0.00,1.56 102.00,0.00,1.57 104.00,0.00,1.58 106.00,0.00,1.60 108.00,0.00,1.61 110.00,0.00,1.63 112.00,0.00,1.64 114.00,0.00,1.66 116.00,0.00,1.67 118.00,0.00,1.68 120.00,0.00,1.70 122.00,0.00,1.71 124.00,0.00,1.72 126.00,0.00,1.74 128.00,0.00,1.75 130.00,0.00,1.77 132.00,0.00,1.78 134.00,0.00,1.80 136.00,0.00,1.81 138.00,0.00,1.82 140.00,0.00,1.84 142.00,0.00,1.85 144.00,0.00,1.87 146.00,0.00,1.88 148.00,0.00,1.90 150.00,0.00,1.91 152.00,0.00,1.92 154.00,0.00,1.94 156.00,0.00,1.95 158.00,0.00,1.97 160.00,0.00,1.98 162.00,0.00,1.99 164.00,0.00,2.01 166.00,0.00,2.02 168.00,0.00,2.04 170.00,0.00,2.05 172.00,0.00,2.06 180.00,0.00,2.12">
        <lane id="B0C0_0" index="0" speed="8.00" length="75.60" shape="97.20,-1.60,1.53 98.00,-1.60,1.54 100.00,-1.60,1.56 102.00,-1.60,1.57 104.00,-1.60,1.58 106.00,-1.60,1.60 108.00,-1.60,1.61 110.00,-1.60,1.63 112.00,-1.60,1.64 114.00,-1.60,1.66 116.00,-1.60,1.67 118.00,-1.60,1.68 120.00,-1.60,1.70 122.00,-1.60,1.71 124.00,-1.60,1.72 126.00,-1.60,1.74 128.00,-1.60,1.75 130.00,-1.60,1.77 132.00,-1.60,1.78 134.00,-1.60,1.80 136.00,-1.60,1.81 138.00,-1.60,1.82 140.00,-1.60,1.84 142.00,-1.60,1.85 144.00,-1.60,1.87 146.00,-1.60,1.88 148.00,-1.60,1.90 150.00,-1.60,1.91 152.00,-1.60,1.92 154.00,-1.60,1.94 156.00,-1.60,1.95 158.00,-1.60,1.97 160.00,-1.60,1.98 162.00,-1.60,1.99 164.00,-1.60,2.01 166.00,-1.60,2.02 168.00,-1.60,2.04 170.00,-1.60,2.05 172.00,-1.60,2.06 172.80,-1.60,2.07"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1" shape="90.00,90.00,2.12 82.00,90.00,2.06 80.00,90.00,2.05 78.00,90.00,2.04 76.00,90.00,2.02 74.00,90.00,2.01 72.00,90.00,1.99 70.00,90.00,1.98 68.00,90.00,1.97 66.00,90.00,1.95 64.00,90.00,1.94 62.00,90.00,1.92 60.00,90.00,1.91 58.00,90.00,1.90 56.00,90.00,1.88 54.00,90.00,1.87 52.00,90.00,1.85 50.00,90.00,1.84 48.00,90.00,1.82 46.00,90.00,1.81 44.00,90.00,1.80 42.00,90.00,1.78 40.00,90.00,1.77 38.00,90.00,1.75 36.00,90.00,1.74 34.00,90.00,1.72 32.00,90.00,1.71 30.00,90.00,1.70 28.00,90.00,1.68 26.00,90.00,1.67 24.00,90.00,1.66 22.00,90.00,1.64 20.00,90.00,1.63 18.00,90.00,1.61 16.00,90.00,1.60 14.00,90.00,1.58 12.00,90.00,1.57 10.00,90.00,1.56 8.00,90.00,1.54 0.00,90.00,1.48">
        <lane id="B1A1_0" index="0" speed="8.00" length="75.60" shape="82.80,91.60,2.07 82.00,91.60,2.06 80.00,91.60,2.05 78.00,91.60,2.04 76.00,91.60,2.02 74.00,91.60,2.01 72.00,91.60,1.99 70.00,91.60,1.98 68.00,91.60,1.97 66.00,91.60,1.95 64.00,91.60,1.94 62.00,91.60,1.92 60.00,91.60,1.91 58.00,91.60,1.90 56.00,91.60,1.88 54.00,91.60,1.87 52.00,91.60,1.85 50.00,91.60,1.84 48.00,91.60,1.82 46.00,91.60,1.81 44.00,91.60,1.80 42.00,91.60,1.78 40.00,91.60,1.77 38.00,91.60,1.75 36.00,91.60,1.74 34.00,91.60,1.72 32.00,91.60,1.71 30.00,91.60,1.70 28.00,91.60,1.68 26.00,91.60,1.67 24.00,91.60,1.66 22.00,91.60,1.64 20.00,91.60,1.63 18.00,91.60,1.61 16.00,91.60,1.60 14.00,91.60,1.58 12.00,91.60,1.57 10.00,91.60,1.56 8.00,91.60,1.54 7.20,91.60,1.53"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1" shape="90.00,90.00,2.12 90.00,82.00,2.06 90.00,80.00,2.05 90.00,78.00,2.04 90.00,76.00,2.02 90.00,74.00,2.01 90.00,72.00,1.99 90.00,70.00,1.98 90.00,68.00,1.97 90.00,66.00,1.95 90.00,64.00,1.94 90.00,62.00,1.92 90.00,60.00,1.91 90.00,58.00,1.90 90.00,56.00,1.88 90.00,54.00,1.87 90.00,52.00,1.85 90.00,50.00,1.84 90.00,48.00,1.82 90.00,46.00,1.81 90.00,44.00,1.80 90.00,42.00,1.78 90.00,40.00,1.77 90.00,38.00,1.75 90.00,36.00,1.74 90.00,34.00,1.72 90.00,32.00,1.71 90.00,30.00,1.70 90.00,28.00,1.68 90.00,26.00,1.67 90.00,24.00,1.66 90.00,22.00,1.64 90.00,20.00,1.63 90.00,18.00,1.61 90.00,16.00,1.60 90.00,14.00,1.58 90.00,12.00,1.57 90.00,10.00,1.56 90.00,8.00,1.54 90.00,0.00,1.48">
        <lane id="B1B0_0" index="0" speed="8.00" length="75.60" shape="88.40,82.80,2.07 88.40,82.00,2.06 88.40,80.00,2.05 88.40,78.00,2.04 88.40,76.00,2.02 88.40,74.00,2.01 88.40,72.00,1.99 88.40,70.00,1.98 88.40,68.00,1.97 88.40,66.00,1.95 88.40,64.00,1.94 88.40,62.00,1.92 88.40,60.00,1.91 88.40,58.00,1.90 88.40,56.00,1.88 88.40,54.00,1.87 88.40,52.00,1.85 88.40,50.00,1.84 88.40,48.00,1.82 88.40,46.00,1.81 88.40,44.00,1.80 88.40,42.00,1.78 88.40,40.00,1.77 88.40,38.00,1.75 88.40,36.00,1.74 88.40,34.00,1.72 88.40,32.00,1.71 88.40,30.00,1.70 88.40,28.00,1.68 88.40,26.00,1.67 88.40,24.00,1.66 88.40,22.00,1.64 88.40,20.00,1.63 88.40,18.00,1.61 88.40,16.00,1.60 88.40,14.00,1.58 88.40,12.00,1.57 88.40,10.00,1.56 88.40,8.00,1.54 88.40,7.20,1.53"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1" shape="90.00,90.00,2.12 90.00,98.00,2.18 90.00,100.00,2.19 90.00,102.00,2.21 90.00,104.00,2.22 90.00,106.00,2.23 90.00,108.00,2.25 90.00,110.00,2.26 90.00,112.00,2.28 90.00,114.00,2.29 90.00,116.00,2.30 90.00,118.00,2.32 90.00,120.00,2.33 90.00,122.00,2.35 90.00,124.00,2.36 90.00,126.00,2.38 90.00,128.00,2.39 90.00,130.00,2.40 90.00,132.00,2.42 90.00,134.00,2.43 90.00,136.00,2.45 90.00,138.00,2.46 90.00,140.00,2.48 90.00,142.00,2.49 90.00,144.00,2.50 90.00,146.00,2.52 90.00,148.00,2.53 90.00,150.00,2.55 90.00,152.00,2.56 90.00,154.00,2.57 90.00,156.00,2.59 90.00,158.00,2.60 90.00,160.00,2.62 90.00,162.00,2.63 90.00,164.00,2.64 90.00,166.00,2.66 90.00,168.00,2.67 90.00,170.00,2.69 90.00,172.00,2.70 90.00,180.00,2.76">
        <lane id="B1B2_0" index="0" speed="8.00" length="75.60" shape="91.60,97.20,2.17 91.60,98.00,2.18 91.60,100.00,2.19 91.60,102.00,2.21 91.60,104.00,2.22 91.60,106.00,2.23 91.60,108.00,2.25 91.60,110.00,2.26 91.60,112.00,2.28 91.60,114.00,2.29 91.60,116.00,2.30 91.60,118.00,2.32 91.60,120.00,2.33 91.60,122.00,2.35 91.60,124.00,2.36 91.60,126.00,2.38 91.60,128.00,2.39 91.60,130.00,2.40 91.60,132.00,2.42 91.60,134.00,2.43 91.60,136.00,2.45 91.60,138.00,2.46 91.60,140.00,2.48 91.60,142.00,2.49 91.60,144.00,2.50 91.60,146.00,2.52 91.60,148.00,2.53 91.60,150.00,2.55 91.60,152.00,2.56 91.60,154.00,2.57 91.60,156.00,2.59 91.60,158.00,2.60 91.60,160.00,2.62 91.60,162.00,2.63 91.60,164.00,2.64 91.60,166.00,2.66 91.60,168.00,2.67 91.60,170.00,2.69 91.60,172.00,2.70 91.60,172.80,2.71"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1" shape="90.00,90.00,2.12 98.00,90.00,2.18 100.00,90.00,2.19 102.00,90.00,2.21 104.00,90.00,2.22 106.00,90.00,2.23 108.00,90.00,2.25 110.00,90.00,2.26 112.00,90.00,2.28 114.00,90.00,2.29 116.00,90.00,2.30 118.00,90.00,2.32 120.00,90.00,2.33 122.00,90.00,2.35 124.00,90.00,2.36 126.00,90.00,2.38 128.00,90.00,2.39 130.00,90.00,2.40 132.00,90.00,2.42 134.00,90.00,2.43 136.00,90.00,2.45 138.00,90.00,2.46 140.00,90.00,2.48 142.00,90.00,2.49 144.00,90.00,2.50 146.00,90.00,2.52 148.00,90.00,2.53 150.00,90.00,2.55 152.00,90.00,2.56 154.00,90.00,2.57 156.00,90.00,2.59 158.00,90.00,2.60 160.00,90.00,2.62 162.00,90.00,2.63 164.00,90.00,2.64 166.00,90.00,2.66 168.00,90.00,2.67 170.00,90.00,2.69 172.00,90.00,2.70 180.00,90.00,2.76">
        <lane id="B1C1_0" index="0" speed="8.00" length="75.60" shape="97.20,88.40,2.17 98.00,88.40,2.18 100.00,88.40,2.19 102.00,88.40,2.21 104.00,88.40,2.22 106.00,88.40,2.23 108.00,88.40,2.25 110.00,88.40,2.26 112.00,88.40,2.28 114.00,88.40,2.29 116.00,88.40,2.30 118.00,88.40,2.32 120.00,88.40,2.33 122.00,88.40,2.35 124.00,88.40,2.36 126.00,88.40,2.38 128.00,88.40,2.39 130.00,88.40,2.40 132.00,88.40,2.42 134.00,88.40,2.43 136.00,88.40,2.45 138.00,88.40,2.46 140.00,88.40,2.48 142.00,88.40,2.49 144.00,88.40,2.50 146.00,88.40,2.52 148.00,88.40,2.53 150.00,88.40,2.55 152.00,88.40,2.56 154.00,88.40,2.57 156.00,88.40,2.59 158.00,88.40,2.60 160.00,88.40,2.62 162.00,88.40,2.63 164.00,88.40,2.64 166.00,88.40,2.66 168.00,88.40,2.67 170.00,88.40,2.69 172.00,88.40,2.70 172.80,88.40,2.71"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1" shape="90.00,180.00,2.76 82.00,180.00,2.70 80.00,180.00,2.69 78.00,180.00,2.67 76.00,180.00,2.66 74.00,180.00,2.64 72.00,180.00,2.63 70.00,180.00,2.62 68.00,180.00,2.60 66.00,180.00,2.59 64.00,180.00,2.57 62.00,180.00,2.56 60.00,180.00,2.55 58.00,180.00,2.53 56.00,180.00,2.52 54.00,180.00,2.50 52.00,180.00,2.49 50.00,180.00,2.48 48.00,180.00,2.46 46.00,180.00,2.45 44.00,180.00,2.43 42.00,180.00,2.42 40.00,180.00,2.40 38.00,180.00,2.39 36.00,180.00,2.38 34.00,180.00,2.36 32.00,180.00,2.35 30.00,180.00,2.33 28.00,180.00,2.32 26.00,180.00,2.30 24.00,180.00,2.29 22.00,180.00,2.28 20.00,180.00,2.26 18.00,180.00,2.25 16.00,180.00,2.23 14.00,180.00,2.22 12.00,180.00,2.21 10.00,180.00,2.19 8.00,180.00,2.18 0.00,180.00,2.12">
        <lane id="B2A2_0" index="0" speed="8.00" length="75.60" shape="82.80,181.60,2.71 82.00,181.60,2.70 80.00,181.60,2.69 78.00,181.60,2.67 76.00,181.60,2.66 74.00,181.60,2.64 72.00,181.60,2.63 70.00,181.60,2.62 68.00,181.60,2.60 66.00,181.60,2.59 64.00,181.60,2.57 62.00,181.60,2.56 60.00,181.60,2.55 58.00,181.60,2.53 56.00,181.60,2.52 54.00,181.60,2.50 52.00,181.60,2.49 50.00,181.60,2.48 48.00,181.60,2.46 46.00,181.60,2.45 44.00,181.60,2.43 42.00,181.60,2.42 40.00,181.60,2.40 38.00,181.60,2.39 36.00,181.60,2.38 34.00,181.60,2.36 32.00,181.60,2.35 30.00,181.60,2.33 28.00,181.60,2.32 26.00,181.60,2.30 24.00,181.60,2.29 22.00,181.60,2.28 20.00,181.60,2.26 18.00,181.60,2.25 16.00,181.60,2.23 14.00,181.60,2.22 12.00,181.60,2.21 10.00,181.60,2.19 8.00,181.60,2.18 7.20,181.60,2.17"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1" shape="90.00,180.00,2.76 90.00,172.00,2.70 90.00,170.00,2.69 90.00,168.00,2.67 90.00,166.00,2.66 90.00,164.00,2.64 90.00,162.00,2.63 90.00,160.00,2.62 90.00,158.00,2.60 90.00,156.00,2.59 90.00,154.00,2.57 90.00,152.00,2.56 90.00,150.00,2.55 90.00,148.00,2.53 90.00,146.00,2.52 90.00,144.00,2.50 90.00,142.00,2.49 90.00,140.00,2.48 90.00,138.00,2.46 90.00,136.00,2.45 90.00,134.00,2.43 90.00,132.00,2.42 90.00,130.00,2.40 90.00,128.00,2.39 90.00,126.00,2.38 90.00,124.00,2.36 90.00,122.00,2.35 90.00,120.00,2.33 90.00,118.00,2.32 90.00,116.00,2.30 90.00,114.00,2.29 90.00,112.00,2.28 90.00,110.00,2.26 90.00,108.00,2.25 90.00,106.00,2.23 90.00,104.00,2.22 90.00,102.00,2.21 90.00,100.00,2.19 90.00,98.00,2.18 90.00,90.00,2.12">
        <lane id="B2B1_0" index="0" speed="8.00" length="75.60" shape="88.40,172.80,2.71 88.40,172.00,2.70 88.40,170.00,2.69 88.40,168.00,2.67 88.40,166.00,2.66 88.40,164.00,2.64 88.40,162.00,2.63 88.40,160.00,2.62 88.40,158.00,2.60 88.40,156.00,2.59 88.40,154.00,2.57 88.40,152.00,2.56 88.40,150.00,2.55 88.40,148.00,2.53 88.40,146.00,2.52 88.40,144.00,2.50 88.40,142.00,2.49 88.40,140.00,2.48 88.40,138.00,2.46 88.40,136.00,2.45 88.40,134.00,2.43 88.40,132.00,2.42 88.40,130.00,2.40 88.40,128.00,2.39 88.40,126.00,2.38 88.40,124.00,2.36 88.40,122.00,2.35 88.40,120.00,2.33 88.40,118.00,2.32 88.40,116.00,2.30 88.40,114.00,2.29 88.40,112.00,2.28 88.40,110.00,2.26 88.40,108.00,2.25 88.40,106.00,2.23 88.40,104.00,2.22 88.40,102.00,2.21 88.40,100.00,2.19 88.40,98.00,2.18 88.40,97.20,2.17"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1" shape="90.00,180.00,2.76 90.00,188.00,2.81 90.00,190.00,2.83 90.00,192.00,2.84 90.00,194.00,2.86 90.00,196.00,2.87 90.00,198.00,2.88 90.00,200.00,2.90 90.00,202.00,2.91 90.00,204.00,2.93 90.00,206.00,2.94 90.00,208.00,2.96 90.00,210.00,2.97 90.00,212.00,2.98 90.00,214.00,3.00 90.00,216.00,3.01 90.00,218.00,3.03 90.00,220.00,3.04 90.00,222.00,3.06 90.00,224.00,3.07 90.00,226.00,3.08 90.00,228.00,3.10 90.00,230.00,3.11 90.00,232.00,3.12 90.00,234.00,3.14 90.00,236.00,3.15 90.00,238.00,3.17 90.00,240.00,3.18 90.00,242.00,3.20 90.00,244.00,3.21 90.00,246.00,3.22 90.00,248.00,3.24 90.00,250.00,3.25 90.00,252.00,3.27 90.00,254.00,3.28 90.00,256.00,3.30 90.00,258.00,3.31 90.00,260.00,3.32 90.00,262.00,3.34 90.00,270.00,3.39">
        <lane id="B2B3_0" index="0" speed="8.00" length="75.60" shape="91.60,187.20,2.81 91.60,188.00,2.81 91.60,190.00,2.83 91.60,192.00,2.84 91.60,194.00,2.86 91.60,196.00,2.87 91.60,198.00,2.88 91.60,200.00,2.90 91.60,202.00,2.91 91.60,204.00,2.93 91.60,206.00,2.94 91.60,208.00,2.96 91.60,210.00,2.97 91.60,212.00,2.98 91.60,214.00,3.00 91.60,216.00,3.01 91.60,218.00,3.03 91.60,220.00,3.04 91.60,222.00,3.06 91.60,224.00,3.07 91.60,226.00,3.08 91.60,228.00,3.10 91.60,230.00,3.11 91.60,232.00,3.12 91.60,234.00,3.14 91.60,236.00,3.15 91.60,238.00,3.17 91.60,240.00,3.18 91.60,242.00,3.20 91.60,244.00,3.21 91.60,246.00,3.22 91.60,248.00,3.24 91.60,250.00,3.25 91.60,252.00,3.27 91.60,254.00,3.28 91.60,256.00,3.30 91.60,258.00,3.31 91.60,260.00,3.32 91.60,262.00,3.34 91.60,262.80,3.34"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1" shape="90.00,180.00,2.76 98.00,180.00,2.81 100.00,180.00,2.83 102.00,180.00,2.84 104.00,180.00,2.86 106.00,180.00,2.87 108.00,180.00,2.88 110.00,180.00,2.90 112.00,180.00,2.91 114.00,180.00,2.93 116.00,180.00,2.94 118.00,180.00,2.96 120.00,180.00,2.97 122.00,180.00,2.98 124.00,180.00,3.00 126.00,180.00,3.01 128.00,180.00,3.03 130.00,180.00,3.04 132.00,180.00,3.06 134.00,180.00,3.07 136.00,180.00,3.08 138.00,180.00,3.10 140.00,180.00,3.11 142.00,180.00,3.12 144.00,180.00,3.14 146.00,180.00,3.15 148.00,180.00,3.17 150.00,180.00,3.18 152.00,180.00,3.20 154.00,180.00,3.21 156.00,180.00,3.22 158.00,180.00,3.24 160.00,180.00,3.25 162.00,180.00,3.27 164.00,180.00,3.28 166.00,180.00,3.30 168.00,180.00,3.31 170.00,180.00,3.32 172.00,180.00,3.34 180.00,180.00,3.39">
        <lane id="B2C2_0" index="0" speed="8.00" length="75.60" shape="97.20,178.40,2.81 98.00,178.40,2.81 100.00,178.40,2.83 102.00,178.40,2.84 104.00,178.40,2.86 106.00,178.40,2.87 108.00,178.40,2.88 110.00,178.40,2.90 112.00,178.40,2.91 114.00,178.40,2.93 116.00,178.40,2.94 118.00,178.40,2.96 120.00,178.40,2.97 122.00,178.40,2.98 124.00,178.40,3.00 126.00,178.40,3.01 128.00,178.40,3.03 130.00,178.40,3.04 132.00,178.40,3.06 134.00,178.40,3.07 136.00,178.40,3.08 138.00,178.40,3.10 140.00,178.40,3.11 142.00,178.40,3.12 144.00,178.40,3.14 146.00,178.40,3.15 148.00,178.40,3.17 150.00,178.40,3.18 152.00,178.40,3.20 154.00,178.40,3.21 156.00,178.40,3.22 158.00,178.40,3.24 160.00,178.40,3.25 162.00,178.40,3.27 164.00,178.40,3.28 166.00,178.40,3.30 168.00,178.40,3.31 170.00,178.40,3.32 172.00,178.40,3.34 172.80,178.40,3.34"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1" shape="90.00,270.00,3.39 82.00,270.00,3.34 80.00,270.00,3.32 78.00,270.00,3.31 76.00,270.00,3.30 74.00,270.00,3.28 72.00,270.00,3.27 70.00,270.00,3.25 68.00,270.00,3.24 66.00,270.00,3.22 64.00,270.00,3.21 62.00,270.00,3.20 60.00,270.00,3.18 58.00,270.00,3.17 56.00,270.00,3.15 54.00,270.00,3.14 52.00,270.00,3.12 50.00,270.00,3.11 48.00,270.00,3.10 46.00,270.00,3.08 44.00,270.00,3.07 42.00,270.00,3.06 40.00,270.00,3.04 38.00,270.00,3.03 36.00,270.00,3.01 34.00,270.00,3.00 32.00,270.00,2.98 30.00,270.00,2.97 28.00,270.00,2.96 26.00,270.00,2.94 24.00,270.00,2.93 22.00,270.00,2.91 20.00,270.00,2.90 18.00,270.00,2.88 16.00,270.00,2.87 14.00,270.00,2.86 12.00,270.00,2.84 10.00,270.00,2.83 8.00,270.00,2.81 6.00,270.00,2.80 4.00,270.00,2.79 0.00,270.00,2.76">
        <lane id="B3A3_0" index="0" speed="8.00" length="79.60" shape="82.80,271.60,3.34 82.00,271.60,3.34 80.00,271.60,3.32 78.00,271.60,3.31 76.00,271.60,3.30 74.00,271.60,3.28 72.00,271.60,3.27 70.00,271.60,3.25 68.00,271.60,3.24 66.00,271.60,3.22 64.00,271.60,3.21 62.00,271.60,3.20 60.00,271.60,3.18 58.00,271.60,3.17 56.00,271.60,3.15 54.00,271.60,3.14 52.00,271.60,3.12 50.00,271.60,3.11 48.00,271.60,3.10 46.00,271.60,3.08 44.00,271.60,3.07 42.00,271.60,3.06 40.00,271.60,3.04 38.00,271.60,3.03 36.00,271.60,3.01 34.00,271.60,3.00 32.00,271.60,2.98 30.00,271.60,2.97 28.00,271.60,2.96 26.00,271.60,2.94 24.00,271.60,2.93 22.00,271.60,2.91 20.00,271.60,2.90 18.00,271.60,2.88 16.00,271.60,2.87 14.00,271.60,2.86 12.00,271.60,2.84 10.00,271.60,2.83 8.00,271.60,2.81 6.00,271.60,2.80 4.00,271.60,2.79 3.20,271.60,2.78"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1" shape="90.00,270.00,3.39 90.00,262.00,3.34 90.00,260.00,3.32 90.00,258.00,3.31 90.00,256.00,3.30 90.00,254.00,3.28 90.00,252.00,3.27 90.00,250.00,3.25 90.00,248.00,3.24 90.00,246.00,3.22 90.00,244.00,3.21 90.00,242.00,3.20 90.00,240.00,3.18 90.00,238.00,3.17 90.00,236.00,3.15 90.00,234.00,3.14 90.00,232.00,3.12 90.00,230.00,3.11 90.00,228.00,3.10 90.00,226.00,3.08 90.00,224.00,3.07 90.00,222.00,3.06 90.00,220.00,3.04 90.00,218.00,3.03 90.00,216.00,3.01 90.00,214.00,3.00 90.00,212.00,2.98 90.00,210.00,2.97 90.00,208.00,2.96 90.00,206.00,2.94 90.00,204.00,2.93 90.00,202.00,2.91 90.00,200.00,2.90 90.00,198.00,2.88 90.00,196.00,2.87 90.00,194.00,2.86 90.00,192.00,2.84 90.00,190.00,2.83 90.00,188.00,2.81 90.00,180.00,2.76">
        <lane id="B3B2_0" index="0" speed="8.00" length="75.60" shape="88.40,262.80,3.34 88.40,262.00,3.34 88.40,260.00,3.32 88.40,258.00,3.31 88.40,256.00,3.30 88.40,254.00,3.28 88.40,252.00,3.27 88.40,250.00,3.25 88.40,248.00,3.24 88.40,246.00,3.22 88.40,244.00,3.21 88.40,242.00,3.20 88.40,240.00,3.18 88.40,238.00,3.17 88.40,236.00,3.15 88.40,234.00,3.14 88.40,232.00,3.12 88.40,230.00,3.11 88.40,228.00,3.10 88.40,226.00,3.08 88.40,224.00,3.07 88.40,222.00,3.06 88.40,220.00,3.04 88.40,218.00,3.03 88.40,216.00,3.01 88.40,214.00,3.00 88.40,212.00,2.98 88.40,210.00,2.97 88.40,208.00,2.96 88.40,206.00,2.94 88.40,204.00,2.93 88.40,202.00,2.91 88.40,200.00,2.90 88.40,198.00,2.88 88.40,196.00,2.87 88.40,194.00,2.86 88.40,192.00,2.84 88.40,190.00,2.83 88.40,188.00,2.81 88.40,187.20,2.81"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1" shape="90.00,270.00,3.39 98.00,270.00,3.45 100.00,270.00,3.46 102.00,270.00,3.48 104.00,270.00,3.49 106.00,270.00,3.51 108.00,270.00,3.52 110.00,270.00,3.54 112.00,270.00,3.55 114.00,270.00,3.56 116.00,270.00,3.58 118.00,270.00,3.59 120.00,270.00,3.61 122.00,270.00,3.62 124.00,270.00,3.64 126.00,270.00,3.65 128.00,270.00,3.66 130.00,270.00,3.68 132.00,270.00,3.69 134.00,270.00,3.70 136.00,270.00,3.72 138.00,270.00,3.73 140.00,270.00,3.75 142.00,270.00,3.76 144.00,270.00,3.78 146.00,270.00,3.79 148.00,270.00,3.80 150.00,270.00,3.82 152.00,270.00,3.83 154.00,270.00,3.85 156.00,270.00,3.86 158.00,270.00,3.88 160.00,270.00,3.89 162.00,270.00,3.90 164.00,270.00,3.92 166.00,270.00,3.93 168.00,270.00,3.95 170.00,270.00,3.96 172.00,270.00,3.97 180.00,270.00,4.03">
        <lane id="B3C3_0" index="0" speed="8.00" length="75.60" shape="97.20,268.40,3.44 98.00,268.40,3.45 100.00,268.40,3.46 102.00,268.40,3.48 104.00,268.40,3.49 106.00,268.40,3.51 108.00,268.40,3.52 110.00,268.40,3.54 112.00,268.40,3.55 114.00,268.40,3.56 116.00,268.40,3.58 118.00,268.40,3.59 120.00,268.40,3.61 122.00,268.40,3.62 124.00,268.40,3.64 126.00,268.40,3.65 128.00,268.40,3.66 130.00,268.40,3.68 132.00,268.40,3.69 134.00,268.40,3.70 136.00,268.40,3.72 138.00,268.40,3.73 140.00,268.40,3.75 142.00,268.40,3.76 144.00,268.40,3.78 146.00,268.40,3.79 148.00,268.40,3.80 150.00,268.40,3.82 152.00,268.40,3.83 154.00,268.40,3.85 156.00,268.40,3.86 158.00,268.40,3.88 160.00,268.40,3.89 162.00,268.40,3.90 164.00,268.40,3.92 166.00,268.40,3.93 168.00,268.40,3.95 170.00,268.40,3.96 172.00,268.40,3.97 172.80,268.40,3.98"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1" shape="180.00,0.00,2.12 172.00,0.00,2.06 170.00,0.00,2.05 168.00,0.00,2.04 166.00,0.00,2.02 164.00,0.00,2.01 162.00,0.00,1.99 160.00,0.00,1.98 158.00,0.00,1.97 156.00,0.00,1.95 154.00,0.00,1.94 152.00,0.00,1.92 150.00,0.00,1.91 148.00,0.00,1.90 146.00,0.00,1.88 144.00,0.00,1.87 142.00,0.00,1.85 140.00,0.00,1.84 138.00,0.00,1.82 136.00,0.00,1.81 134.00,0.00,1.80 132.00,0.00,1.78 130.00,0.00,1.77 128.00,0.00,1.75 126.00,0.00,1.74 124.00,0.00,1.72 122.00,0.00,1.71 120.00,0.00,1.70 118.00,0.00,1.68 116.00,0.00,1.67 114.00,0.00,1.66 112.00,0.00,1.64 110.00,0.00,1.63 108.00,0.00,1.61 106.00,0.00,1.60 104.00,0.00,1.58 102.00,0.00,1.57 100.00,0.00,1.56 98.00,0.00,1.54 90.00,0.00,1.48">
        <lane id="C0B0_0" index="0" speed="8.00" length="75.60" shape="172.80,1.60,2.07 172.00,1.60,2.06 170.00,1.60,2.05 168.00,1.60,2.04 166.00,1.60,2.02 164.00,1.60,2.01 162.00,1.60,1.99 160.00,1.60,1.98 158.00,1.60,1.97 156.00,1.60,1.95 154.00,1.60,1.94 152.00,1.60,1.92 150.00,1.60,1.91 148.00,1.60,1.90 146.00,1.60,1.88 144.00,1.60,1.87 142.00,1.60,1.85 140.00,1.60,1.84 138.00,1.60,1.82 136.00,1.60,1.81 134.00,1.60,1.80 132.00,1.60,1.78 130.00,1.60,1.77 128.00,1.60,1.75 126.00,1.60,1.74 124.00,1.60,1.72 122.00,1.60,1.71 120.00,1.60,1.70 118.00,1.60,1.68 116.00,1.60,1.67 114.00,1.60,1.66 112.00,1.60,1.64 110.00,1.60,1.63 108.00,1.60,1.61 106.00,1.60,1.60 104.00,1.60,1.58 102.00,1.60,1.57 100.00,1.60,1.56 98.00,1.60,1.54 97.20,1.60,1.53"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1" shape="180.00,0.00,2.12 180.00,8.00,2.18 180.00,10.00,2.19 180.00,12.00,2.21 180.00,14.00,2.22 180.00,16.00,2.23 180.00,18.00,2.25 180.00,20.00,2.26 180.00,22.00,2.28 180.00,24.00,2.29 180.00,26.00,2.30 180.00,28.00,2.32 180.00,30.00,2.33 180.00,32.00,2.35 180.00,34.00,2.36 180.00,36.00,2.38 180.00,38.00,2.39 180.00,40.00,2.40 180.00,42.00,2.42 180.00,44.00,2.43 180.00,46.00,2.45 180.00,48.00,2.46 180.00,50.00,2.48 180.00,52.00,2.49 180.00,54.00,2.50 180.00,56.00,2.52 180.00,58.00,2.53 180.00,60.00,2.55 180.00,62.00,2.56 180.00,64.00,2.57 180.00,66.00,2.59 180.00,68.00,2.60 180.00,70.00,2.62 180.00,72.00,2.63 180.00,74.00,2.64 180.00,76.00,2.66 180.00,78.00,2.67 180.00,80.00,2.69 180.00,82.00,2.70 180.00,90.00,2.76">
        <lane id="C0C1_0" index="0" speed="8.00" length="75.60" shape="181.60,7.20,2.17 181.60,8.00,2.18 181.60,10.00,2.19 181.60,12.00,2.21 181.60,14.00,2.22 181.60,16.00,2.23 181.60,18.00,2.25 181.60,20.00,2.26 181.60,22.00,2.28 181.60,24.00,2.29 181.60,26.00,2.30 181.60,28.00,2.32 181.60,30.00,2.33 181.60,32.00,2.35 181.60,34.00,2.36 181.60,36.00,2.38 181.60,38.00,2.39 181.60,40.00,2.40 181.60,42.00,2.42 181.60,44.00,2.43 181.60,46.00,2.45 181.60,48.00,2.46 181.60,50.00,2.48 181.60,52.00,2.49 181.60,54.00,2.50 181.60,56.00,2.52 181.60,58.00,2.53 181.60,60.00,2.55 181.60,62.00,2.56 181.60,64.00,2.57 181.60,66.00,2.59 181.60,68.00,2.60 181.60,70.00,2.62 181.60,72.00,2.63 181.60,74.00,2.64 181.60,76.00,2.66 181.60,78.00,2.67 181.60,80.00,2.69 181.60,82.00,2.70 181.60,82.80,2.71"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1" shape="180.00,0.00,2.12 188.00,0.00,2.18 190.00,0.00,2.19 192.00,0.00,2.21 194.00,0.00,2.22 196.00,0.00,2.23 198.00,0.00,2.25 200.00,0.00,2.26 202.00,0.00,2.28 204.00,0.00,2.29 206.00,0.00,2.30 208.00,0.00,2.32 210.00,0.00,2.33 212.00,0.00,2.35 214.00,0.00,2.36 216.00,0.00,2.38 218.00,0.00,2.39 220.00,0.00,2.40 222.00,0.00,2.42 224.00,0.00,2.43 226.00,0.00,2.45 228.00,0.00,2.46 230.00,0.00,2.48 232.00,0.00,2.49 234.00,0.00,2.50 236.00,0.00,2.52 238.00,0.00,2.53 240.00,0.00,2.55 242.00,0.00,2.56 244.00,0.00,2.57 246.00,0.00,2.59 248.00,0.00,2.60 250.00,0.00,2.62 252.00,0.00,2.63 254.00,0.00,2.64 256.00,0.00,2.66 258.00,0.00,2.67 260.00,0.00,2.69 262.00,0.00,2.70 264.00,0.00,2.72 266.00,0.00,2.73 270.00,0.00,2.76">
        <lane id="C0D0_0" index="0" speed="8.00" length="79.60" shape="187.20,-1.60,2.17 188.00,-1.60,2.18 190.00,-1.60,2.19 192.00,-1.60,2.21 194.00,-1.60,2.22 196.00,-1.60,2.23 198.00,-1.60,2.25 200.00,-1.60,2.26 202.00,-1.60,2.28 204.00,-1.60,2.29 206.00,-1.60,2.30 208.00,-1.60,2.32 210.00,-1.60,2.33 212.00,-1.60,2.35 214.00,-1.60,2.36 216.00,-1.60,2.38 218.00,-1.60,2.39 220.00,-1.60,2.40 222.00,-1.60,2.42 224.00,-1.60,2.43 226.00,-1.60,2.45 228.00,-1.60,2.46 230.00,-1.60,2.48 232.00,-1.60,2.49 234.00,-1.60,2.50 236.00,-1.60,2.52 238.00,-1.60,2.53 240.00,-1.60,2.55 242.00,-1.60,2.56 244.00,-1.60,2.57 246.00,-1.60,2.59 248.00,-1.60,2.60 250.00,-1.60,2.62 252.00,-1.60,2.63 254.00,-1.60,2.64 256.00,-1.60,2.66 258.00,-1.60,2.67 260.00,-1.60,2.69 262.00,-1.60,2.70 264.00,-1.60,2.72 266.00,-1.60,2.73 266.80,-1.60,2.74"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1" shape="180.00,90.00,2.76 172.00,90.00,2.70 170.00,90.00,2.69 168.00,90.00,2.67 166.00,90.00,2.66 164.00,90.00,2.64 162.00,90.00,2.63 160.00,90.00,2.62 158.00,90.00,2.60 156.00,90.00,2.59 154.00,90.00,2.57 152.00,90.00,2.56 150.00,90.00,2.55 148.00,90.00,2.53 146.00,90.00,2.52 144.00,90.00,2.50 142.00,90.00,2.49 140.00,90.00,2.48 138.00,90.00,2.46 136.00,90.00,2.45 134.00,90.00,2.43 132.00,90.00,2.42 130.00,90.00,2.40 128.00,90.00,2.39 126.00,90.00,2.38 124.00,90.00,2.36 122.00,90.00,2.35 120.00,90.00,2.33 118.00,90.00,2.32 116.00,90.00,2.30 114.00,90.00,2.29 112.00,90.00,2.28 110.00,90.00,2.26 108.00,90.00,2.25 106.00,90.00,2.23 104.00,90.00,2.22 102.00,90.00,2.21 100.00,90.00,2.19 98.00,90.00,2.18 90.00,90.00,2.12">
        <lane id="C1B1_0" index="0" speed="8.00" length="75.60" shape="172.80,91.60,2.71 172.00,91.60,2.70 170.00,91.60,2.69 168.00,91.60,2.67 166.00,91.60,2.66 164.00,91.60,2.64 162.00,91.60,2.63 160.00,91.60,2.62 158.00,91.60,2.60 156.00,91.60,2.59 154.00,91.60,2.57 152.00,91.60,2.56 150.00,91.60,2.55 148.00,91.60,2.53 146.00,91.60,2.52 144.00,91.60,2.50 142.00,91.60,2.49 140.00,91.60,2.48 138.00,91.60,2.46 136.00,91.60,2.45 134.00,91.60,2.43 132.00,91.60,2.42 130.00,91.60,2.40 128.00,91.60,2.39 126.00,91.60,2.38 124.00,91.60,2.36 122.00,91.60,2.35 120.00,91.60,2.33 118.00,91.60,2.32 116.00,91.60,2.30 114.00,91.60,2.29 112.00,91.60,2.28 110.00,91.60,2.26 108.00,91.60,2.25 106.00,91.60,2.23 104.00,91.60,2.22 102.00,91.60,2.21 100.00,91.60,2.19 98.00,91.60,2.18 97.20,91.60,2.17"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1" shape="180.00,90.00,2.76 180.00,82.00,2.70 180.00,80.00,2.69 180.00,78.00,2.67 180.00,76.00,2.66 180.00,74.00,2.64 180.00,72.00,2.63 180.00,70.00,2.62 180.00,68.00,2.60 180.00,66.00,2.59 180.00,64.00,2.57 180.00,62.00,2.56 180.00,60.00,2.55 180.00,58.00,2.53 180.00,56.00,2.52 180.00,54.00,2.50 180.00,52.00,2.49 180.00,50.00,2.48 180.00,48.00,2.46 180.00,46.00,2.45 180.00,44.00,2.43 180.00,42.00,2.42 180.00,40.00,2.40 180.00,38.00,2.39 180.00,36.00,2.38 180.00,34.00,2.36 180.00,32.00,2.35 180.00,30.00,2.33 180.00,28.00,2.32 180.00,26.00,2.30 180.00,24.00,2.29 180.00,22.00,2.28 180.00,20.00,2.26 180.00,18.00,2.25 180.00,16.00,2.23 180.00,14.00,2.22 180.00,12.00,2.21 180.00,10.00,2.19 180.00,8.00,2.18 180.00,0.00,2.12">
        <lane id="C1C0_0" index="0" speed="8.00" length="75.60" shape="178.40,82.80,2.71 178.40,82.00,2.70 178.40,80.00,2.69 178.40,78.00,2.67 178.40,76.00,2.66 178.40,74.00,2.64 178.40,72.00,2.63 178.40,70.00,2.62 178.40,68.00,2.60 178.40,66.00,2.59 178.40,64.00,2.57 178.40,62.00,2.56 178.40,60.00,2.55 178.40,58.00,2.53 178.40,56.00,2.52 178.40,54.00,2.50 178.40,52.00,2.49 178.40,50.00,2.48 178.40,48.00,2.46 178.40,46.00,2.45 178.40,44.00,2.43 178.40,42.00,2.42 178.40,40.00,2.40 178.40,38.00,2.39 178.40,36.00,2.38 178.40,34.00,2.36 178.40,32.00,2.35 178.40,30.00,2.33 178.40,28.00,2.32 178.40,26.00,2.30 178.40,24.00,2.29 178.40,22.00,2.28 178.40,20.00,2.26 178.40,18.00,2.25 178.40,16.00,2.23 178.40,14.00,2.22 178.40,12.00,2.21 178.40,10.00,2.19 178.40,8.00,2.18 178.40,7.20,2.17"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1" shape="180.00,90.00,2.76 180.00,98.00,2.81 180.00,100.00,2.83 180.00,102.00,2.84 180.00,104.00,2.86 180.00,106.00,2.87 180.00,108.00,2.88 180.00,110.00,2.90 180.00,112.00,2.91 180.00,114.00,2.93 180.00,116.00,2.94 180.00,118.00,2.96 180.00,120.00,2.97 180.00,122.00,2.98 180.00,124.00,3.00 180.00,126.00,3.01 180.00,128.00,3.03 180.00,130.00,3.04 180.00,132.00,3.06 180.00,134.00,3.07 180.00,136.00,3.08 180.00,138.00,3.10 180.00,140.00,3.11 180.00,142.00,3.12 180.00,144.00,3.14 180.00,146.00,3.15 180.00,148.00,3.17 180.00,150.00,3.18 180.00,152.00,3.20 180.00,154.00,3.21 180.00,156.00,3.22 180.00,158.00,3.24 180.00,160.00,3.25 180.00,162.00,3.27 180.00,164.00,3.28 180.00,166.00,3.30 180.00,168.00,3.31 180.00,170.00,3.32 180.00,172.00,3.34 180.00,180.00,3.39">
        <lane id="C1C2_0" index="0" speed="8.00" length="75.60" shape="181.60,97.20,2.81 181.60,98.00,2.81 181.60,100.00,2.83 181.60,102.00,2.84 181.60,104.00,2.86 181.60,106.00,2.87 181.60,108.00,2.88 181.60,110.00,2.90 181.60,112.00,2.91 181.60,114.00,2.93 181.60,116.00,2.94 181.60,118.00,2.96 181.60,120.00,2.97 181.60,122.00,2.98 181.60,124.00,3.00 181.60,126.00,3.01 181.60,128.00,3.03 181.60,130.00,3.04 181.60,132.00,3.06 181.60,134.00,3.07 181.60,136.00,3.08 181.60,138.00,3.10 181.60,140.00,3.11 181.60,142.00,3.12 181.60,144.00,3.14 181.60,146.00,3.15 181.60,148.00,3.17 181.60,150.00,3.18 181.60,152.00,3.20 181.60,154.00,3.21 181.60,156.00,3.22 181.60,158.00,3.24 181.60,160.00,3.25 181.60,162.00,3.27 181.60,164.00,3.28 181.60,166.00,3.30 181.60,168.00,3.31 181.60,170.00,3.32 181.60,172.00,3.34 181.60,172.80,3.34"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1" shape="180.00,90.00,2.76 188.00,90.00,2.81 190.00,90.00,2.83 192.00,90.00,2.84 194.00,90.00,2.86 196.00,90.00,2.87 198.00,90.00,2.88 200.00,90.00,2.90 202.00,90.00,2.91 204.00,90.00,2.93 206.00,90.00,2.94 208.00,90.00,2.96 210.00,90.00,2.97 212.00,90.00,2.98 214.00,90.00,3.00 216.00,90.00,3.01 218.00,90.00,3.03 220.00,90.00,3.04 222.00,90.00,3.06 224.00,90.00,3.07 226.00,90.00,3.08 228.00,90.00,3.10 230.00,90.00,3.11 232.00,90.00,3.12 234.00,90.00,3.14 236.00,90.00,3.15 238.00,90.00,3.17 240.00,90.00,3.18 242.00,90.00,3.20 244.00,90.00,3.21 246.00,90.00,3.22 248.00,90.00,3.24 250.00,90.00,3.25 252.00,90.00,3.27 254.00,90.00,3.28 256.00,90.00,3.30 258.00,90.00,3.31 260.00,90.00,3.32 262.00,90.00,3.34 270.00,90.00,3.39">
        <lane id="C1D1_0" index="0" speed="8.00" length="75.60" shape="187.20,88.40,2.81 188.00,88.40,2.81 190.00,88.40,2.83 192.00,88.40,2.84 194.00,88.40,2.86 196.00,88.40,2.87 198.00,88.40,2.88 200.00,88.40,2.90 202.00,88.40,2.91 204.00,88.40,2.93 206.00,88.40,2.94 208.00,88.40,2.96 210.00,88.40,2.97 212.00,88.40,2.98 214.00,88.40,3.00 216.00,88.40,3.01 218.00,88.40,3.03 220.00,88.40,3.04 222.00,88.40,3.06 224.00,88.40,3.07 226.00,88.40,3.08 228.00,88.40,3.10 230.00,88.40,3.11 232.00,88.40,3.12 234.00,88.40,3.14 236.00,88.40,3.15 238.00,88.40,3.17 240.00,88.40,3.18 242.00,88.40,3.20 244.00,88.40,3.21 246.00,88.40,3.22 248.00,88.40,3.24 250.00,88.40,3.25 252.00,88.40,3.27 254.00,88.40,3.28 256.00,88.40,3.30 258.00,88.40,3.31 260.00,88.40,3.32 262.00,88.40,3.34 262.80,88.40,3.34"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1" shape="180.00,180.00,3.39 172.00,180.00,3.34 170.00,180.00,3.32 168.00,180.00,3.31 166.00,180.00,3.30 164.00,180.00,3.28 162.00,180.00,3.27 160.00,180.00,3.25 158.00,180.00,3.24 156.00,180.00,3.22 154.00,180.00,3.21 152.00,180.00,3.20 150.00,180.00,3.18 148.00,180.00,3.17 146.00,180.00,3.15 144.00,180.00,3.14 142.00,180.00,3.12 140.00,180.00,3.11 138.00,180.00,3.10 136.00,180.00,3.08 134.00,180.00,3.07 132.00,180.00,3.06 130.00,180.00,3.04 128.00,180.00,3.03 126.00,180.00,3.01 124.00,180.00,3.00 122.00,180.00,2.98 120.00,180.00,2.97 118.00,180.00,2.96 116.00,180.00,2.94 114.00,180.00,2.93 112.00,180.00,2.91 110.00,180.00,2.90 108.00,180.00,2.88 106.00,180.00,2.87 104.00,180.00,2.86 102.00,180.00,2.84 100.00,180.00,2.83 98.00,180.00,2.81 90.00,180.00,2.76">
        <lane id="C2B2_0" index="0" speed="8.00" length="75.60" shape="172.80,181.60,3.34 172.00,181.60,3.34 170.00,181.60,3.32 168.00,181.60,3.31 166.00,181.60,3.30 164.00,181.60,3.28 162.00,181.60,3.27 160.00,181.60,3.25 158.00,181.60,3.24 156.00,181.60,3.22 154.00,181.60,3.21 152.00,181.60,3.20 150.00,181.60,3.18 148.00,181.60,3.17 146.00,181.60,3.15 144.00,181.60,3.14 142.00,181.60,3.12 140.00,181.60,3.11 138.00,181.60,3.10 136.00,181.60,3.08 134.00,181.60,3.07 132.00,181.60,3.06 130.00,181.60,3.04 128.00,181.60,3.03 126.00,181.60,3.01 124.00,181.60,3.00 122.00,181.60,2.98 120.00,181.60,2.97 118.00,181.60,2.96 116.00,181.60,2.94 114.00,181.60,2.93 112.00,181.60,2.91 110.00,181.60,2.90 108.00,181.60,2.88 106.00,181.60,2.87 104.00,181.60,2.86 102.00,181.60,2.84 100.00,181.60,2.83 98.00,181.60,2.81 97.20,181.60,2.81"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1" shape="180.00,180.00,3.39 180.00,172.00,3.34 180.00,170.00,3.32 180.00,168.00,3.31 180.00,166.00,3.30 180.00,164.00,3.28 180.00,162.00,3.27 180.00,160.00,3.25 180.00,158.00,3.24 180.00,156.00,3.22 180.00,154.00,3.21 180.00,152.00,3.20 180.00,150.00,3.18 180.00,148.00,3.17 180.00,146.00,3.15 180.00,144.00,3.14 180.00,142.00,3.12 180.00,140.00,3.11 180.00,138.00,3.10 180.00,136.00,3.08 180.00,134.00,3.07 180.00,132.00,3.06 180.00,130.00,3.04 180.00,128.00,3.03 180.00,126.00,3.01 180.00,124.00,3.00 180.00,122.00,2.98 180.00,120.00,2.97 180.00,118.00,2.96 180.00,116.00,2.94 180.00,114.00,2.93 180.00,112.00,2.91 180.00,110.00,2.90 180.00,108.00,2.88 180.00,106.00,2.87 180.00,104.00,2.86 180.00,102.00,2.84 180.00,100.00,2.83 180.00,98.00,2.81 180.00,90.00,2.76">
        <lane id="C2C1_0" index="0" speed="8.00" length="75.60" shape="178.40,172.80,3.34 178.40,172.00,3.34 178.40,170.00,3.32 178.40,168.00,3.31 178.40,166.00,3.30 178.40,164.00,3.28 178.40,162.00,3.27 178.40,160.00,3.25 178.40,158.00,3.24 178.40,156.00,3.22 178.40,154.00,3.21 178.40,152.00,3.20 178.40,150.00,3.18 178.40,148.00,3.17 178.40,146.00,3.15 178.40,144.00,3.14 178.40,142.00,3.12 178.40,140.00,3.11 178.40,138.00,3.10 178.40,136.00,3.08 178.40,134.00,3.07 178.40,132.00,3.06 178.40,130.00,3.04 178.40,128.00,3.03 178.40,126.00,3.01 178.40,124.00,3.00 178.40,122.00,2.98 178.40,120.00,2.97 178.40,118.00,2.96 178.40,116.00,2.94 178.40,114.00,2.93 178.40,112.00,2.91 178.40,110.00,2.90 178.40,108.00,2.88 178.40,106.00,2.87 178.40,104.00,2.86 178.40,102.00,2.84 178.40,100.00,2.83 178.40,98.00,2.81 178.40,97.20,2.81"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1" shape="180.00,180.00,3.39 180.00,188.00,3.45 180.00,190.00,3.46 180.00,192.00,3.48 180.00,194.00,3.49 180.00,196.00,3.51 180.00,198.00,3.52 180.00,200.00,3.54 180.00,202.00,3.55 180.00,204.00,3.56 180.00,206.00,3.58 180.00,208.00,3.59 180.00,210.00,3.61 180.00,212.00,3.62 180.00,214.00,3.64 180.00,216.00,3.65 180.00,218.00,3.66 180.00,220.00,3.68 180.00,222.00,3.69 180.00,224.00,3.70 180.00,226.00,3.72 180.00,228.00,3.73 180.00,230.00,3.75 180.00,232.00,3.76 180.00,234.00,3.78 180.00,236.00,3.79 180.00,238.00,3.80 180.00,240.00,3.82 180.00,242.00,3.83 180.00,244.00,3.85 180.00,246.00,3.86 180.00,248.00,3.88 180.00,250.00,3.89 180.00,252.00,3.90 180.00,254.00,3.92 180.00,256.00,3.93 180.00,258.00,3.95 180.00,260.00,3.96 180.00,262.00,3.97 180.00,270.00,4.03">
        <lane id="C2C3_0" index="0" speed="8.00" length="75.60" shape="181.60,187.20,3.44 181.60,188.00,3.45 181.60,190.00,3.46 181.60,192.00,3.48 181.60,194.00,3.49 181.60,196.00,3.51 181.60,198.00,3.52 181.60,200.00,3.54 181.60,202.00,3.55 181.60,204.00,3.56 181.60,206.00,3.58 181.60,208.00,3.59 181.60,210.00,3.61 181.60,212.00,3.62 181.60,214.00,3.64 181.60,216.00,3.65 181.60,218.00,3.66 181.60,220.00,3.68 181.60,222.00,3.69 181.60,224.00,3.70 181.60,226.00,3.72 181.60,228.00,3.73 181.60,230.00,3.75 181.60,232.00,3.76 181.60,234.00,3.78 181.60,236.00,3.79 181.60,238.00,3.80 181.60,240.00,3.82 181.60,242.00,3.83 181.60,244.00,3.85 181.60,246.00,3.86 181.60,248.00,3.88 181.60,250.00,3.89 181.60,252.00,3.90 181.60,254.00,3.92 181.60,256.00,3.93 181.60,258.00,3.95 181.60,260.00,3.96 181.60,262.00,3.97 181.60,262.80,3.98"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1" shape="180.00,180.00,3.39 188.00,180.00,3.45 190.00,180.00,3.46 192.00,180.00,3.48 194.00,180.00,3.49 196.00,180.00,3.51 198.00,180.00,3.52 200.00,180.00,3.54 202.00,180.00,3.55 204.00,180.00,3.56 206.00,180.00,3.58 208.00,180.00,3.59 210.00,180.00,3.61 212.00,180.00,3.62 214.00,180.00,3.64 216.00,180.00,3.65 218.00,180.00,3.66 220.00,180.00,3.68 222.00,180.00,3.69 224.00,180.00,3.70 226.00,180.00,3.72 228.00,180.00,3.73 230.00,180.00,3.75 232.00,180.00,3.76 234.00,180.00,3.78 236.00,180.00,3.79 238.00,180.00,3.80 240.00,180.00,3.82 242.00,180.00,3.83 244.00,180.00,3.85 246.00,180.00,3.86 248.00,180.00,3.88 250.00,180.00,3.89 252.00,180.00,3.90 254.00,180.00,3.92 256.00,180.00,3.93 258.00,180.00,3.95 260.00,180.00,3.96 262.00,180.00,3.97 270.00,180.00,4.03">
        <lane id="C2D2_0" index="0" speed="8.00" length="75.60" shape="187.20,178.40,3.44 188.00,178.40,3.45 190.00,178.40,3.46 192.00,178.40,3.48 194.00,178.40,3.49 196.00,178.40,3.51 198.00,178.40,3.52 200.00,178.40,3.54 202.00,178.40,3.55 204.00,178.40,3.56 206.00,178.40,3.58 208.00,178.40,3.59 210.00,178.40,3.61 212.00,178.40,3.62 214.00,178.40,3.64 216.00,178.40,3.65 218.00,178.40,3.66 220.00,178.40,3.68 222.00,178.40,3.69 224.00,178.40,3.70 226.00,178.40,3.72 228.00,178.40,3.73 230.00,178.40,3.75 232.00,178.40,3.76 234.00,178.40,3.78 236.00,178.40,3.79 238.00,178.40,3.80 240.00,178.40,3.82 242.00,178.40,3.83 244.00,178.40,3.85 246.00,178.40,3.86 248.00,178.40,3.88 250.00,178.40,3.89 252.00,178.40,3.90 254.00,178.40,3.92 256.00,178.40,3.93 258.00,178.40,3.95 260.00,178.40,3.96 262.00,178.40,3.97 262.80,178.40,3.98"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1" shape="180.00,270.00,4.03 172.00,270.00,3.97 170.00,270.00,3.96 168.00,270.00,3.95 166.00,270.00,3.93 164.00,270.00,3.92 162.00,270.00,3.90 160.00,270.00,3.89 158.00,270.00,3.88 156.00,270.00,3.86 154.00,270.00,3.85 152.00,270.00,3.83 150.00,270.00,3.82 148.00,270.00,3.80 146.00,270.00,3.79 144.00,270.00,3.78 142.00,270.00,3.76 140.00,270.00,3.75 138.00,270.00,3.73 136.00,270.00,3.72 134.00,270.00,3.70 132.00,270.00,3.69 130.00,270.00,3.68 128.00,270.00,3.66 126.00,270.00,3.65 124.00,270.00,3.64 122.00,270.00,3.62 120.00,270.00,3.61 118.00,270.00,3.59 116.00,270.00,3.58 114.00,270.00,3.56 112.00,270.00,3.55 110.00,270.00,3.54 108.00,270.00,3.52 106.00,270.00,3.51 104.00,270.00,3.49 102.00,270.00,3.48 100.00,270.00,3.46 98.00,270.00,3.45 90.00,270.00,3.39">
        <lane id="C3B3_0" index="0" speed="8.00" length="75.60" shape="172.80,271.60,3.98 172.00,271.60,3.97 170.00,271.60,3.96 168.00,271.60,3.95 166.00,271.60,3.93 164.00,271.60,3.92 162.00,271.60,3.90 160.00,271.60,3.89 158.00,271.60,3.88 156.00,271.60,3.86 154.00,271.60,3.85 152.00,271.60,3.83 150.00,271.60,3.82 148.00,271.60,3.80 146.00,271.60,3.79 144.00,271.60,3.78 142.00,271.60,3.76 140.00,271.60,3.75 138.00,271.60,3.73 136.00,271.60,3.72 134.00,271.60,3.70 132.00,271.60,3.69 130.00,271.60,3.68 128.00,271.60,3.66 126.00,271.60,3.65 124.00,271.60,3.64 122.00,271.60,3.62 120.00,271.60,3.61 118.00,271.60,3.59 116.00,271.60,3.58 114.00,271.60,3.56 112.00,271.60,3.55 110.00,271.60,3.54 108.00,271.60,3.52 106.00,271.60,3.51 104.00,271.60,3.49 102.00,271.60,3.48 100.00,271.60,3.46 98.00,271.60,3.45 97.20,271.60,3.44"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1" shape="180.00,270.00,4.03 180.00,262.00,3.97 180.00,260.00,3.96 180.00,258.00,3.95 180.00,256.00,3.93 180.00,254.00,3.92 180.00,252.00,3.90 180.00,250.00,3.89 180.00,248.00,3.88 180.00,246.00,3.86 180.00,244.00,3.85 180.00,242.00,3.83 180.00,240.00,3.82 180.00,238.00,3.80 180.00,236.00,3.79 180.00,234.00,3.78 180.00,232.00,3.76 180.00,230.00,3.75 180.00,228.00,3.73 180.00,226.00,3.72 180.00,224.00,3.70 180.00,222.00,3.69 180.00,220.00,3.68 180.00,218.00,3.66 180.00,216.00,3.65 180.00,214.00,3.64 180.00,212.00,3.62 180.00,210.00,3.61 180.00,208.00,3.59 180.00,206.00,3.58 180.00,204.00,3.56 180.00,202.00,3.55 180.00,200.00,3.54 180.00,198.00,3.52 180.00,196.00,3.51 180.00,194.00,3.49 180.00,192.00,3.48 180.00,190.00,3.46 180.00,188.00,3.45 180.00,180.00,3.39">
        <lane id="C3C2_0" index="0" speed="8.00" length="75.60" shape="178.40,262.80,3.98 178.40,262.00,3.97 178.40,260.00,3.96 178.40,258.00,3.95 178.40,256.00,3.93 178.40,254.00,3.92 178.40,252.00,3.90 178.40,250.00,3.89 178.40,248.00,3.88 178.40,246.00,3.86 178.40,244.00,3.85 178.40,242.00,3.83 178.40,240.00,3.82 178.40,238.00,3.80 178.40,236.00,3.79 178.40,234.00,3.78 178.40,232.00,3.76 178.40,230.00,3.75 178.40,228.00,3.73 178.40,226.00,3.72 178.40,224.00,3.70 178.40,222.00,3.69 178.40,220.00,3.68 178.40,218.00,3.66 178.40,216.00,3.65 178.40,214.00,3.64 178.40,212.00,3.62 178.40,210.00,3.61 178.40,208.00,3.59 178.40,206.00,3.58 178.40,204.00,3.56 178.40,202.00,3.55 178.40,200.00,3.54 178.40,198.00,3.52 178.40,196.00,3.51 178.40,194.00,3.49 178.40,192.00,3.48 178.40,190.00,3.46 178.40,188.00,3.45 178.40,187.20,3.44"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1" shape="180.00,270.00,4.03 188.00,270.00,4.09 190.00,270.00,4.10 192.00,270.00,4.12 194.00,270.00,4.13 196.00,270.00,4.14 198.00,270.00,4.16 200.00,270.00,4.17 202.00,270.00,4.19 204.00,270.00,4.20 206.00,270.00,4.21 208.00,270.00,4.23 210.00,270.00,4.24 212.00,270.00,4.26 214.00,270.00,4.27 216.00,270.00,4.28 218.00,270.00,4.30 220.00,270.00,4.31 222.00,270.00,4.33 224.00,270.00,4.34 226.00,270.00,4.36 228.00,270.00,4.37 230.00,270.00,4.38 232.00,270.00,4.40 234.00,270.00,4.41 236.00,270.00,4.43 238.00,270.00,4.44 240.00,270.00,4.46 242.00,270.00,4.47 244.00,270.00,4.48 246.00,270.00,4.50 248.00,270.00,4.51 250.00,270.00,4.52 252.00,270.00,4.54 254.00,270.00,4.55 256.00,270.00,4.57 258.00,270.00,4.58 260.00,270.00,4.60 262.00,270.00,4.61 264.00,270.00,4.62 266.00,270.00,4.64 270.00,270.00,4.67">
        <lane id="C3D3_0" index="0" speed="8.00" length="79.60" shape="187.20,268.40,4.08 188.00,268.40,4.09 190.00,268.40,4.10 192.00,268.40,4.12 194.00,268.40,4.13 196.00,268.40,4.14 198.00,268.40,4.16 200.00,268.40,4.17 202.00,268.40,4.19 204.00,268.40,4.20 206.00,268.40,4.21 208.00,268.40,4.23 210.00,268.40,4.24 212.00,268.40,4.26 214.00,268.40,4.27 216.00,268.40,4.28 218.00,268.40,4.30 220.00,268.40,4.31 222.00,268.40,4.33 224.00,268.40,4.34 226.00,268.40,4.36 228.00,268.40,4.37 230.00,268.40,4.38 232.00,268.40,4.40 234.00,268.40,4.41 236.00,268.40,4.43 238.00,268.40,4.44 240.00,268.40,4.46 242.00,268.40,4.47 244.00,268.40,4.48 246.00,268.40,4.50 248.00,268.40,4.51 250.00,268.40,4.52 252.00,268.40,4.54 254.00,268.40,4.55 256.00,268.40,4.57 258.00,268.40,4.58 260.00,268.40,4.60 262.00,268.40,4.61 264.00,268.40,4.62 266.00,268.40,4.64 266.80,268.40,4.65"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1" shape="270.00,0.00,2.76 266.00,0.00,2.73 264.00,0.00,2.72 262.00,0.00,2.70 260.00,0.00,2.69 258.00,0.00,2.67 256.00,0.00,2.66 254.00,0.00,2.64 252.00,0.00,2.63 250.00,0.00,2.62 248.00,0.00,2.60 246.00,0.00,2.59 244.00,0.00,2.57 242.00,0.00,2.56 240.00,0.00,2.55 238.00,0.00,2.53 236.00,0.00,2.52 234.00,0.00,2.50 232.00,0.00,2.49 230.00,0.00,2.48 228.00,0.00,2.46 226.00,0.00,2.45 224.00,0.00,2.43 222.00,0.00,2.42 220.00,0.00,2.40 218.00,0.00,2.39 216.00,0.00,2.38 214.00,0.00,2.36 212.00,0.00,2.35 210.00,0.00,2.33 208.00,0.00,2.32 206.00,0.00,2.30 204.00,0.00,2.29 202.00,0.00,2.28 200.00,0.00,2.26 198.00,0.00,2.25 196.00,0.00,2.23 194.00,0.00,2.22 192.00,0.00,2.21 190.00,0.00,2.19 188.00,0.00,2.18 180.00,0.00,2.12">
        <lane id="D0C0_0" index="0" speed="8.00" length="79.60" shape="266.80,1.60,2.74 266.00,1.60,2.73 264.00,1.60,2.72 262.00,1.60,2.70 260.00,1.60,2.69 258.00,1.60,2.67 256.00,1.60,2.66 254.00,1.60,2.64 252.00,1.60,2.63 250.00,1.60,2.62 248.00,1.60,2.60 246.00,1.60,2.59 244.00,1.60,2.57 242.00,1.60,2.56 240.00,1.60,2.55 238.00,1.60,2.53 236.00,1.60,2.52 234.00,1.60,2.50 232.00,1.60,2.49 230.00,1.60,2.48 228.00,1.60,2.46 226.00,1.60,2.45 224.00,1.60,2.43 222.00,1.60,2.42 220.00,1.60,2.40 218.00,1.60,2.39 216.00,1.60,2.38 214.00,1.60,2.36 212.00,1.60,2.35 210.00,1.60,2.33 208.00,1.60,2.32 206.00,1.60,2.30 204.00,1.60,2.29 202.00,1.60,2.28 200.00,1.60,2.26 198.00,1.60,2.25 196.00,1.60,2.23 194.00,1.60,2.22 192.00,1.60,2.21 190.00,1.60,2.19 188.00,1.60,2.18 187.20,1.60,2.17"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1" shape="270.00,0.00,2.76 270.00,4.00,2.79 270.00,6.00,2.80 270.00,8.00,2.81 270.00,10.00,2.83 270.00,12.00,2.84 270.00,14.00,2.86 270.00,16.00,2.87 270.00,18.00,2.88 270.00,20.00,2.90 270.00,22.00,2.91 270.00,24.00,2.93 270.00,26.00,2.94 270.00,28.00,2.96 270.00,30.00,2.97 270.00,32.00,2.98 270.00,34.00,3.00 270.00,36.00,3.01 270.00,38.00,3.03 270.00,40.00,3.04 270.00,42.00,3.06 270.00,44.00,3.07 270.00,46.00,3.08 270.00,48.00,3.10 270.00,50.00,3.11 270.00,52.00,3.12 270.00,54.00,3.14 270.00,56.00,3.15 270.00,58.00,3.17 270.00,60.00,3.18 270.00,62.00,3.20 270.00,64.00,3.21 270.00,66.00,3.22 270.00,68.00,3.24 270.00,70.00,3.25 270.00,72.00,3.27 270.00,74.00,3.28 270.00,76.00,3.30 270.00,78.00,3.31 270.00,80.00,3.32 270.00,82.00,3.34 270.00,90.00,3.39">
        <lane id="D0D1_0" index="0" speed="8.00" length="79.60" shape="271.60,3.20,2.78 271.60,4.00,2.79 271.60,6.00,2.80 271.60,8.00,2.81 271.60,10.00,2.83 271.60,12.00,2.84 271.60,14.00,2.86 271.60,16.00,2.87 271.60,18.00,2.88 271.60,20.00,2.90 271.60,22.00,2.91 271.60,24.00,2.93 271.60,26.00,2.94 271.60,28.00,2.96 271.60,30.00,2.97 271.60,32.00,2.98 271.60,34.00,3.00 271.60,36.00,3.01 271.60,38.00,3.03 271.60,40.00,3.04 271.60,42.00,3.06 271.60,44.00,3.07 271.60,46.00,3.08 271.60,48.00,3.10 271.60,50.00,3.11 271.60,52.00,3.12 271.60,54.00,3.14 271.60,56.00,3.15 271.60,58.00,3.17 271.60,60.00,3.18 271.60,62.00,3.20 271.60,64.00,3.21 271.60,66.00,3.22 271.60,68.00,3.24 271.60,70.00,3.25 271.60,72.00,3.27 271.60,74.00,3.28 271.60,76.00,3.30 271.60,78.00,3.31 271.60,80.00,3.32 271.60,82.00,3.34 271.60,82.80,3.34"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1" shape="270.00,90.00,3.39 262.00,90.00,3.34 260.00,90.00,3.32 258.00,90.00,3.31 256.00,90.00,3.30 254.00,90.00,3.28 252.00,90.00,3.27 250.00,90.00,3.25 248.00,90.00,3.24 246.00,90.00,3.22 244.00,90.00,3.21 242.00,90.00,3.20 240.00,90.00,3.18 238.00,90.00,3.17 236.00,90.00,3.15 234.00,90.00,3.14 232.00,90.00,3.12 230.00,90.00,3.11 228.00,90.00,3.10 226.00,90.00,3.08 224.00,90.00,3.07 222.00,90.00,3.06 220.00,90.00,3.04 218.00,90.00,3.03 216.00,90.00,3.01 214.00,90.00,3.00 212.00,90.00,2.98 210.00,90.00,2.97 208.00,90.00,2.96 206.00,90.00,2.94 204.00,90.00,2.93 202.00,90.00,2.91 200.00,90.00,2.90 198.00,90.00,2.88 196.00,90.00,2.87 194.00,90.00,2.86 192.00,90.00,2.84 190.00,90.00,2.83 188.00,90.00,2.81 180.00,90.00,2.76">
        <lane id="D1C1_0" index="0" speed="8.00" length="75.60" shape="262.80,91.60,3.34 262.00,91.60,3.34 260.00,91.60,3.32 258.00,91.60,3.31 256.00,91.60,3.30 254.00,91.60,3.28 252.00,91.60,3.27 250.00,91.60,3.25 248.00,91.60,3.24 246.00,91.60,3.22 244.00,91.60,3.21 242.00,91.60,3.20 240.00,91.60,3.18 238.00,91.60,3.17 236.00,91.60,3.15 234.00,91.60,3.14 232.00,91.60,3.12 230.00,91.60,3.11 228.00,91.60,3.10 226.00,91.60,3.08 224.00,91.60,3.07 222.00,91.60,3.06 220.00,91.60,3.04 218.00,91.60,3.03 216.00,91.60,3.01 214.00,91.60,3.00 212.00,91.60,2.98 210.00,91.60,2.97 208.00,91.60,2.96 206.00,91.60,2.94 204.00,91.60,2.93 202.00,91.60,2.91 200.00,91.60,2.90 198.00,91.60,2.88 196.00,91.60,2.87 194.00,91.60,2.86 192.00,91.60,2.84 190.00,91.60,2.83 188.00,91.60,2.81 187.20,91.60,2.81"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1" shape="270.00,90.00,3.39 270.00,82.00,3.34 270.00,80.00,3.32 270.00,78.00,3.31 270.00,76.00,3.30 270.00,74.00,3.28 270.00,72.00,3.27 270.00,70.00,3.25 270.00,68.00,3.24 270.00,66.00,3.22 270.00,64.00,3.21 270.00,62.00,3.20 270.00,60.00,3.18 270.00,58.00,3.17 270.00,56.00,3.15 270.00,54.00,3.14 270.00,52.00,3.12 270.00,50.00,3.11 270.00,48.00,3.10 270.00,46.00,3.08 270.00,44.00,3.07 270.00,42.00,3.06 270.00,40.00,3.04 270.00,38.00,3.03 270.00,36.00,3.01 270.00,34.00,3.00 270.00,32.00,2.98 270.00,30.00,2.97 270.00,28.00,2.96 270.00,26.00,2.94 270.00,24.00,2.93 270.00,22.00,2.91 270.00,20.00,2.90 270.00,18.00,2.88 270.00,16.00,2.87 270.00,14.00,2.86 270.00,12.00,2.84 270.00,10.00,2.83 270.00,8.00,2.81 270.00,6.00,2.80 270.00,4.00,2.79 270.00,0.00,2.76">
        <lane id="D1D0_0" index="0" speed="8.00" length="79.60" shape="268.40,82.80,3.34 268.40,82.00,3.34 268.40,80.00,3.32 268.40,78.00,3.31 268.40,76.00,3.30 268.40,74.00,3.28 268.40,72.00,3.27 268.40,70.00,3.25 268.40,68.00,3.24 268.40,66.00,3.22 268.40,64.00,3.21 268.40,62.00,3.20 268.40,60.00,3.18 268.40,58.00,3.17 268.40,56.00,3.15 268.40,54.00,3.14 268.40,52.00,3.12 268.40,50.00,3.11 268.40,48.00,3.10 268.40,46.00,3.08 268.40,44.00,3.07 268.40,42.00,3.06 268.40,40.00,3.04 268.40,38.00,3.03 268.40,36.00,3.01 268.40,34.00,3.00 268.40,32.00,2.98 268.40,30.00,2.97 268.40,28.00,2.96 268.40,26.00,2.94 268.40,24.00,2.93 268.40,22.00,2.91 268.40,20.00,2.90 268.40,18.00,2.88 268.40,16.00,2.87 268.40,14.00,2.86 268.40,12.00,2.84 268.40,10.00,2.83 268.40,8.00,2.81 268.40,6.00,2.80 268.40,4.00,2.79 268.40,3.20,2.78"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1" shape="270.00,90.00,3.39 270.00,98.00,3.45 270.00,100.00,3.46 270.00,102.00,3.48 270.00,104.00,3.49 270.00,106.00,3.51 270.00,108.00,3.52 270.00,110.00,3.54 270.00,112.00,3.55 270.00,114.00,3.56 270.00,116.00,3.58 270.00,118.00,3.59 270.00,120.00,3.61 270.00,122.00,3.62 270.00,124.00,3.64 270.00,126.00,3.65 270.00,128.00,3.66 270.00,130.00,3.68 270.00,132.00,3.69 270.00,134.00,3.70 270.00,136.00,3.72 270.00,138.00,3.73 270.00,140.00,3.75 270.00,142.00,3.76 270.00,144.00,3.78 270.00,146.00,3.79 270.00,148.00,3.80 270.00,150.00,3.82 270.00,152.00,3.83 270.00,154.00,3.85 270.00,156.00,3.86 270.00,158.00,3.88 270.00,160.00,3.89 270.00,162.00,3.90 270.00,164.00,3.92 270.00,166.00,3.93 270.00,168.00,3.95 270.00,170.00,3.96 270.00,172.00,3.97 270.00,180.00,4.03">
        <lane id="D1D2_0" index="0" speed="8.00" length="75.60" shape="271.60,97.20,3.44 271.60,98.00,3.45 271.60,100.00,3.46 271.60,102.00,3.48 271.60,104.00,3.49 271.60,106.00,3.51 271.60,108.00,3.52 271.60,110.00,3.54 271.60,112.00,3.55 271.60,114.00,3.56 271.60,116.00,3.58 271.60,118.00,3.59 271.60,120.00,3.61 271.60,122.00,3.62 271.60,124.00,3.64 271.60,126.00,3.65 271.60,128.00,3.66 271.60,130.00,3.68 271.60,132.00,3.69 271.60,134.00,3.70 271.60,136.00,3.72 271.60,138.00,3.73 271.60,140.00,3.75 271.60,142.00,3.76 271.60,144.00,3.78 271.60,146.00,3.79 271.60,148.00,3.80 271.60,150.00,3.82 271.60,152.00,3.83 271.60,154.00,3.85 271.60,156.00,3.86 271.60,158.00,3.88 271.60,160.00,3.89 271.60,162.00,3.90 271.60,164.00,3.92 271.60,166.00,3.93 271.60,168.00,3.95 271.60,170.00,3.96 271.60,172.00,3.97 271.60,172.80,3.98"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1" shape="270.00,180.00,4.03 262.00,180.00,3.97 260.00,180.00,3.96 258.00,180.00,3.95 256.00,180.00,3.93 254.00,180.00,3.92 252.00,180.00,3.90 250.00,180.00,3.89 248.00,180.00,3.88 246.00,180.00,3.86 244.00,180.00,3.85 242.00,180.00,3.83 240.00,180.00,3.82 238.00,180.00,3.80 236.00,180.00,3.79 234.00,180.00,3.78 232.00,180.00,3.76 230.00,180.00,3.75 228.00,180.00,3.73 226.00,180.00,3.72 224.00,180.00,3.70 222.00,180.00,3.69 220.00,180.00,3.68 218.00,180.00,3.66 216.00,180.00,3.65 214.00,180.00,3.64 212.00,180.00,3.62 210.00,180.00,3.61 208.00,180.00,3.59 206.00,180.00,3.58 204.00,180.00,3.56 202.00,180.00,3.55 200.00,180.00,3.54 198.00,180.00,3.52 196.00,180.00,3.51 194.00,180.00,3.49 192.00,180.00,3.48 190.00,180.00,3.46 188.00,180.00,3.45 180.00,180.00,3.39">
        <lane id="D2C2_0" index="0" speed="8.00" length="75.60" shape="262.80,181.60,3.98 262.00,181.60,3.97 260.00,181.60,3.96 258.00,181.60,3.95 256.00,181.60,3.93 254.00,181.60,3.92 252.00,181.60,3.90 250.00,181.60,3.89 248.00,181.60,3.88 246.00,181.60,3.86 244.00,181.60,3.85 242.00,181.60,3.83 240.00,181.60,3.82 238.00,181.60,3.80 236.00,181.60,3.79 234.00,181.60,3.78 232.00,181.60,3.76 230.00,181.60,3.75 228.00,181.60,3.73 226.00,181.60,3.72 224.00,181.60,3.70 222.00,181.60,3.69 220.00,181.60,3.68 218.00,181.60,3.66 216.00,181.60,3.65 214.00,181.60,3.64 212.00,181.60,3.62 210.00,181.60,3.61 208.00,181.60,3.59 206.00,181.60,3.58 204.00,181.60,3.56 202.00,181.60,3.55 200.00,181.60,3.54 198.00,181.60,3.52 196.00,181.60,3.51 194.00,181.60,3.49 192.00,181.60,3.48 190.00,181.60,3.46 188.00,181.60,3.45 187.20,181.60,3.44"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1" shape="270.00,180.00,4.03 270.00,172.00,3.97 270.00,170.00,3.96 270.00,168.00,3.95 270.00,166.00,3.93 270.00,164.00,3.92 270.00,162.00,3.90 270.00,160.00,3.89 270.00,158.00,3.88 270.00,156.00,3.86 270.00,154.00,3.85 270.00,152.00,3.83 270.00,150.00,3.82 270.00,148.00,3.80 270.00,146.00,3.79 270.00,144.00,3.78 270.00,142.00,3.76 270.00,140.00,3.75 270.00,138.00,3.73 270.00,136.00,3.72 270.00,134.00,3.70 270.00,132.00,3.69 270.00,130.00,3.68 270.00,128.00,3.66 270.00,126.00,3.65 270.00,124.00,3.64 270.00,122.00,3.62 270.00,120.00,3.61 270.00,118.00,3.59 270.00,116.00,3.58 270.00,114.00,3.56 270.00,112.00,3.55 270.00,110.00,3.54 270.00,108.00,3.52 270.00,106.00,3.51 270.00,104.00,3.49 270.00,102.00,3.48 270.00,100.00,3.46 270.00,98.00,3.45 270.00,90.00,3.39">
        <lane id="D2D1_0" index="0" speed="8.00" length="75.60" shape="268.40,172.80,3.98 268.40,172.00,3.97 268.40,170.00,3.96 268.40,168.00,3.95 268.40,166.00,3.93 268.40,164.00,3.92 268.40,162.00,3.90 268.40,160.00,3.89 268.40,158.00,3.88 268.40,156.00,3.86 268.40,154.00,3.85 268.40,152.00,3.83 268.40,150.00,3.82 268.40,148.00,3.80 268.40,146.00,3.79 268.40,144.00,3.78 268.40,142.00,3.76 268.40,140.00,3.75 268.40,138.00,3.73 268.40,136.00,3.72 268.40,134.00,3.70 268.40,132.00,3.69 268.40,130.00,3.68 268.40,128.00,3.66 268.40,126.00,3.65 268.40,124.00,3.64 268.40,122.00,3.62 268.40,120.00,3.61 268.40,118.00,3.59 268.40,116.00,3.58 268.40,114.00,3.56 268.40,112.00,3.55 268.40,110.00,3.54 268.40,108.00,3.52 268.40,106.00,3.51 268.40,104.00,3.49 268.40,102.00,3.48 268.40,100.00,3.46 268.40,98.00,3.45 268.40,97.20,3.44"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1" shape="270.00,180.00,4.03 270.00,188.00,4.09 270.00,190.00,4.10 270.00,192.00,4.12 270.00,194.00,4.13 270.00,196.00,4.14 270.00,198.00,4.16 270.00,200.00,4.17 270.00,202.00,4.19 270.00,204.00,4.20 270.00,206.00,4.21 270.00,208.00,4.23 270.00,210.00,4.24 270.00,212.00,4.26 270.00,214.00,4.27 270.00,216.00,4.28 270.00,218.00,4.30 270.00,220.00,4.31 270.00,222.00,4.33 270.00,224.00,4.34 270.00,226.00,4.36 270.00,228.00,4.37 270.00,230.00,4.38 270.00,232.00,4.40 270.00,234.00,4.41 270.00,236.00,4.43 270.00,238.00,4.44 270.00,240.00,4.46 270.00,242.00,4.47 270.00,244.00,4.48 270.00,246.00,4.50 270.00,248.00,4.51 270.00,250.00,4.52 270.00,252.00,4.54 270.00,254.00,4.55 270.00,256.00,4.57 270.00,258.00,4.58 270.00,260.00,4.60 270.00,262.00,4.61 270.00,264.00,4.62 270.00,266.00,4.64 270.00,270.00,4.67">
        <lane id="D2D3_0" index="0" speed="8.00" length="79.60" shape="271.60,187.20,4.08 271.60,188.00,4.09 271.60,190.00,4.10 271.60,192.00,4.12 271.60,194.00,4.13 271.60,196.00,4.14 271.60,198.00,4.16 271.60,200.00,4.17 271.60,202.00,4.19 271.60,204.00,4.20 271.60,206.00,4.21 271.60,208.00,4.23 271.60,210.00,4.24 271.60,212.00,4.26 271.60,214.00,4.27 271.60,216.00,4.28 271.60,218.00,4.30 271.60,220.00,4.31 271.60,222.00,4.33 271.60,224.00,4.34 271.60,226.00,4.36 271.60,228.00,4.37 271.60,230.00,4.38 271.60,232.00,4.40 271.60,234.00,4.41 271.60,236.00,4.43 271.60,238.00,4.44 271.60,240.00,4.46 271.60,242.00,4.47 271.60,244.00,4.48 271.60,246.00,4.50 271.60,248.00,4.51 271.60,250.00,4.52 271.60,252.00,4.54 271.60,254.00,4.55 271.60,256.00,4.57 271.60,258.00,4.58 271.60,260.00,4.60 271.60,262.00,4.61 271.60,264.00,4.62 271.60,266.00,4.64 271.60,266.80,4.65"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1" shape="270.00,270.00,4.67 266.00,270.00,4.64 264.00,270.00,4.62 262.00,270.00,4.61 260.00,270.00,4.60 258.00,270.00,4.58 256.00,270.00,4.57 254.00,270.00,4.55 252.00,270.00,4.54 250.00,270.00,4.52 248.00,270.00,4.51 246.00,270.00,4.50 244.00,270.00,4.48 242.00,270.00,4.47 240.00,270.00,4.46 238.00,270.00,4.44 236.00,270.00,4.43 234.00,270.00,4.41 232.00,270.00,4.40 230.00,270.00,4.38 228.00,270.00,4.37 226.00,270.00,4.36 224.00,270.00,4.34 222.00,270.00,4.33 220.00,270.00,4.31 218.00,270.00,4.30 216.00,270.00,4.28 214.00,270.00,4.27 212.00,270.00,4.26 210.00,270.00,4.24 208.00,270.00,4.23 206.00,270.00,4.21 204.00,270.00,4.20 202.00,270.00,4.19 200.00,270.00,4.17 198.00,270.00,4.16 196.00,270.00,4.14 194.00,270.00,4.13 192.00,270.00,4.12 190.00,270.00,4.10 188.00,270.00,4.09 180.00,270.00,4.03">
        <lane id="D3C3_0" index="0" speed="8.00" length="79.60" shape="266.80,271.60,4.65 266.00,271.60,4.64 264.00,271.60,4.62 262.00,271.60,4.61 260.00,271.60,4.60 258.00,271.60,4.58 256.00,271.60,4.57 254.00,271.60,4.55 252.00,271.60,4.54 250.00,271.60,4.52 248.00,271.60,4.51 246.00,271.60,4.50 244.00,271.60,4.48 242.00,271.60,4.47 240.00,271.60,4.46 238.00,271.60,4.44 236.00,271.60,4.43 234.00,271.60,4.41 232.00,271.60,4.40 230.00,271.60,4.38 228.00,271.60,4.37 226.00,271.60,4.36 224.00,271.60,4.34 222.00,271.60,4.33 220.00,271.60,4.31 218.00,271.60,4.30 216.00,271.60,4.28 214.00,271.60,4.27 212.00,271.60,4.26 210.00,271.60,4.24 208.00,271.60,4.23 206.00,271.60,4.21 204.00,271.60,4.20 202.00,271.60,4.19 200.00,271.60,4.17 198.00,271.60,4.16 196.00,271.60,4.14 194.00,271.60,4.13 192.00,271.60,4.12 190.00,271.60,4.10 188.00,271.60,4.09 187.20,271.60,4.08"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1" shape="270.00,270.00,4.67 270.00,266.00,4.64 270.00,264.00,4.62 270.00,262.00,4.61 270.00,260.00,4.60 270.00,258.00,4.58 270.00,256.00,4.57 270.00,254.00,4.55 270.00,252.00,4.54 270.00,250.00,4.52 270.00,248.00,4.51 270.00,246.00,4.50 270.00,244.00,4.48 270.00,242.00,4.47 270.00,240.00,4.46 270.00,238.00,4.44 270.00,236.00,4.43 270.00,234.00,4.41 270.00,232.00,4.40 270.00,230.00,4.38 270.00,228.00,4.37 270.00,226.00,4.36 270.00,224.00,4.34 270.00,222.00,4.33 270.00,220.00,4.31 270.00,218.00,4.30 270.00,216.00,4.28 270.00,214.00,4.27 270.00,212.00,4.26 270.00,210.00,4.24 270.00,208.00,4.23 270.00,206.00,4.21 270.00,204.00,4.20 270.00,202.00,4.19 270.00,200.00,4.17 270.00,198.00,4.16 270.00,196.00,4.14 270.00,194.00,4.13 270.00,192.00,4.12 270.00,190.00,4.10 270.00,188.00,4.09 270.00,180.00,4.03">
        <lane id="D3D2_0" index="0" speed="8.00" length="79.60" shape="268.40,266.80,4.65 268.40,266.00,4.64 268.40,264.00,4.62 268.40,262.00,4.61 268.40,260.00,4.60 268.40,258.00,4.58 268.40,256.00,4.57 268.40,254.00,4.55 268.40,252.00,4.54 268.40,250.00,4.52 268.40,248.00,4.51 268.40,246.00,4.50 268.40,244.00,4.48 268.40,242.00,4.47 268.40,240.00,4.46 268.40,238.00,4.44 268.40,236.00,4.43 268.40,234.00,4.41 268.40,232.00,4.40 268.40,230.00,4.38 268.40,228.00,4.37 268.40,226.00,4.36 268.40,224.00,4.34 268.40,222.00,4.33 268.40,220.00,4.31 268.40,218.00,4.30 268.40,216.00,4.28 268.40,214.00,4.27 268.40,212.00,4.26 268.40,210.00,4.24 268.40,208.00,4.23 268.40,206.00,4.21 268.40,204.00,4.20 268.40,202.00,4.19 268.40,200.00,4.17 268.40,198.00,4.16 268.40,196.00,4.14 268.40,194.00,4.13 268.40,192.00,4.12 268.40,190.00,4.10 268.40,188.00,4.09 268.40,187.20,4.08"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" z="0.85" incLanes="A1A0_0 B0A0_0" intLanes=":A0_0_0 :A0_1_0" shape="-3.20,3.20,0.85 3.20,3.20,0.85 3.20,-3.20,0.85 -0.36,-2.49,0.85 -1.60,-1.60,0.85 -2.49,-0.36,0.85 -3.02,1.24,0.85">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="90.00" z="1.48" incLanes="A2A1_0 B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_9_0 :A1_10_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_11_0" shape="-3.20,97.20,1.48 3.20,97.20,1.48 3.64,94.98,1.48 4.20,94.20,1.48 4.98,93.64,1.48 5.98,93.31,1.48 7.20,93.20,1.48 7.20,86.80,1.48 4.98,86.36,1.48 4.20,85.80,1.48 3.64,85.02,1.48 3.31,84.02,1.48 3.20,82.80,1.48 -3.20,82.80,1.48">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="180.00" z="2.12" incLanes="A3A2_0 B2A2_0 A1A2_0" intLanes=":A2_0_0 :A2_9_0 :A2_10_0 :A2_3_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_11_0" shape="-3.20,187.20,2.12 3.20,187.20,2.12 3.64,184.98,2.12 4.20,184.20,2.12 4.98,183.64,2.12 5.98,183.31,2.12 7.20,183.20,2.12 7.20,176.80,2.12 4.98,176.36,2.12 4.20,175.80,2.12 3.64,175.02,2.12 3.31,174.02,2.12 3.20,172.80,2.12 -3.20,172.80,2.12">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="270.00" z="2.76" incLanes="B3A3_0 A2A3_0" intLanes=":A3_0_0 :A3_1_0" shape="3.20,273.20,2.76 3.20,266.80,2.76 -3.20,266.80,2.76 -2.49,270.36,2.76 -1.60,271.60,2.76 -0.36,272.49,2.76 1.24,273.02,2.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="90.00" y="0.00" z="1.48" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_9_0 :B0_6_0 :B0_10_0 :B0_11_0" shape="86.80,7.20,1.48 93.20,7.20,1.48 93.64,4.98,1.48 94.20,4.20,1.48 94.98,3.64,1.48 95.98,3.31,1.48 97.20,3.20,1.48 97.20,-3.20,1.48 82.80,-3.20,1.48 82.80,3.20,1.48 85.02,3.64,1.48 85.80,4.20,1.48 86.36,4.98,1.48 86.69,5.98,1.48">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="90.00" y="90.00" z="2.12" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_16_0 :B1_17_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_18_0 :B1_19_0 :B1_12_0 :B1_13_0 :B1_14_0 :B1_15_0" shape="86.80,97.20,2.12 93.20,97.20,2.12 93.64,94.98,2.12 94.20,94.20,2.12 94.98,93.64,2.12 95.98,93.31,2.12 97.20,93.20,2.12 97.20,86.80,2.12 94.98,86.36,2.12 94.20,85.80,2.12 93.64,85.02,2.12 93.31,84.02,2.12 93.20,82.80,2.12 86.80,82.80,2.12 86.36,85.02,2.12 85.80,85.80,2.12 85.02,86.36,2.12 84.02,86.69,2.12 82.80,86.80,2.12 82.80,93.20,2.12 85.02,93.64,2.12 85.80,94.20,2.12 86.36,94.98,2.12 86.69,95.98,2.12">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="90.00" y="180.00" z="2.76" incLanes="B3B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_16_0 :B2_17_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_18_0 :B2_19_0 :B2_12_0 :B2_13_0 :B2_14_0 :B2_15_0" shape="86.80,187.20,2.76 93.20,187.20,2.76 93.64,184.98,2.76 94.20,184.20,2.76 94.98,183.64,2.76 95.98,183.31,2.76 97.20,183.20,2.76 97.20,176.80,2.76 94.98,176.36,2.76 94.20,175.80,2.76 93.64,175.02,2.76 93.31,174.02,2.76 93.20,172.80,2.76 86.80,172.80,2.76 86.36,175.02,2.76 85.80,175.80,2.76 85.02,176.36,2.76 84.02,176.69,2.76 82.80,176.80,2.76 82.80,183.20,2.76 85.02,183.64,2.76 85.80,184.20,2.76 86.36,184.98,2.76 86.69,185.98,2.76">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="90.00" y="270.00" z="3.39" incLanes="C3B3_0 B2B3_0 A3B3_0" intLanes=":B3_0_0 :B3_9_0 :B3_10_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_11_0" shape="97.20,273.20,3.39 97.20,266.80,3.39 94.98,266.36,3.39 94.20,265.80,3.39 93.64,265.02,3.39 93.31,264.02,3.39 93.20,262.80,3.39 86.80,262.80,3.39 86.36,265.02,3.39 85.80,265.80,3.39 85.02,266.36,3.39 84.02,266.69,3.39 82.80,266.80,3.39 82.80,273.20,3.39">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="C0" type="priority" x="180.00" y="0.00" z="2.12" incLanes="C1C0_0 D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_9_0 :C0_6_0 :C0_10_0 :C0_11_0" shape="176.80,7.20,2.12 183.20,7.20,2.12 183.64,4.98,2.12 184.20,4.20,2.12 184.98,3.64,2.12 185.98,3.31,2.12 187.20,3.20,2.12 187.20,-3.20,2.12 172.80,-3.20,2.12 172.80,3.20,2.12 175.02,3.64,2.12 175.80,4.20,2.12 176.36,4.98,2.12 176.69,5.98,2.12">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="180.00" y="90.00" z="2.76" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_16_0 :C1_17_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_18_0 :C1_19_0 :C1_12_0 :C1_13_0 :C1_14_0 :C1_15_0" shape="176.80,97.20,2.76 183.20,97.20,2.76 183.64,94.98,2.76 184.20,94.20,2.76 184.98,93.64,2.76 185.98,93.31,2.76 187.20,93.20,2.76 187.20,86.80,2.76 184.98,86.36,2.76 184.20,85.80,2.76 183.64,85.02,2.76 183.31,84.02,2.76 183.20,82.80,2.76 176.80,82.80,2.76 176.36,85.02,2.76 175.80,85.80,2.76 175.02,86.36,2.76 174.02,86.69,2.76 172.80,86.80,2.76 172.80,93.20,2.76 175.02,93.64,2.76 175.80,94.20,2.76 176.36,94.98,2.76 176.69,95.98,2.76">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="180.00" y="180.00" z="3.39" incLanes="C3C2_0 D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_16_0 :C2_17_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_18_0 :C2_19_0 :C2_12_0 :C2_13_0 :C2_14_0 :C2_15_0" shape="176.80,187.20,3.39 183.20,187.20,3.39 183.64,184.98,3.39 184.20,184.20,3.39 184.98,183.64,3.39 185.98,183.31,3.39 187.20,183.20,3.39 187.20,176.80,3.39 184.98,176.36,3.39 184.20,175.80,3.39 183.64,175.02,3.39 183.31,174.02,3.39 183.20,172.80,3.39 176.80,172.80,3.39 176.36,175.02,3.39 175.80,175.80,3.39 175.02,176.36,3.39 174.02,176.69,3.39 172.80,176.80,3.39 172.80,183.20,3.39 175.02,183.64,3.39 175.80,184.20,3.39 176.36,184.98,3.39 176.69,185.98,3.39">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="180.00" y="270.00" z="4.03" incLanes="D3C3_0 C2C3_0 B3C3_0" intLanes=":C3_0_0 :C3_9_0 :C3_10_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_11_0" shape="187.20,273.20,4.03 187.20,266.80,4.03 184.98,266.36,4.03 184.20,265.80,4.03 183.64,265.02,4.03 183.31,264.02,4.03 183.20,262.80,4.03 176.80,262.80,4.03 176.36,265.02,4.03 175.80,265.80,4.03 175.02,266.36,4.03 174.02,266.69,4.03 172.80,266.80,4.03 172.80,273.20,4.03">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="D0" type="priority" x="270.00" y="0.00" z="2.76" incLanes="D1D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0" shape="266.80,3.20,2.76 273.20,3.20,2.76 272.49,-0.36,2.76 271.60,-1.60,2.76 270.36,-2.49,2.76 268.76,-3.02,2.76 266.80,-3.20,2.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="270.00" y="90.00" z="3.39" incLanes="D2D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_9_0 :D1_3_0 :D1_10_0 :D1_11_0 :D1_6_0 :D1_7_0 :D1_8_0" shape="266.80,97.20,3.39 273.20,97.20,3.39 273.20,82.80,3.39 266.80,82.80,3.39 266.36,85.02,3.39 265.80,85.80,3.39 265.02,86.36,3.39 264.02,86.69,3.39 262.80,86.80,3.39 262.80,93.20,3.39 265.02,93.64,3.39 265.80,94.20,3.39 266.36,94.98,3.39 266.69,95.98,3.39">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="270.00" y="180.00" z="4.03" incLanes="D3D2_0 D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_9_0 :D2_3_0 :D2_10_0 :D2_11_0 :D2_6_0 :D2_7_0 :D2_8_0" shape="266.80,187.20,4.03 273.20,187.20,4.03 273.20,172.80,4.03 266.80,172.80,4.03 266.36,175.02,4.03 265.80,175.80,4.03 265.02,176.36,4.03 264.02,176.69,4.03 262.80,176.80,4.03 262.80,183.20,4.03 265.02,183.64,4.03 265.80,184.20,4.03 266.36,184.98,4.03 266.69,185.98,4.03">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="270.00" y="270.00" z="4.67" incLanes="D2D3_0 C3D3_0" intLanes=":D3_0_0 :D3_1_0" shape="273.20,266.80,4.67 266.80,266.80,4.67 266.80,273.20,4.67 270.36,272.49,4.67 271.60,271.60,4.67 272.49,270.36,4.67 273.02,268.76,4.67">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A1_9_0" type="internal" x="-0.96" y="93.20" z="1.53" incLanes=":A1_1_0 A0A1_0" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0"/>
    <junction id=":A1_10_0" type="internal" x="-0.80" y="96.00" z="1.53" incLanes=":A1_2_0 A0A1_0 B1A1_0" intLanes=":A1_3_0 :A1_7_0"/>
    <junction id=":A1_11_0" type="internal" x="0.80" y="84.00" z="1.44" incLanes=":A1_8_0 A2A1_0 B1A1_0" intLanes=":A1_0_0 :A1_4_0"/>
    <junction id=":A2_9_0" type="internal" x="-0.96" y="183.20" z="2.17" incLanes=":A2_1_0 A1A2_0" intLanes=":A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0"/>
    <junction id=":A2_10_0" type="internal" x="-0.80" y="186.00" z="2.17" incLanes=":A2_2_0 A1A2_0 B2A2_0" intLanes=":A2_3_0 :A2_7_0"/>
    <junction id=":A2_11_0" type="internal" x="0.80" y="174.00" z="2.07" incLanes=":A2_8_0 A3A2_0 B2A2_0" intLanes=":A2_0_0 :A2_4_0"/>
    <junction id=":B0_9_0" type="internal" x="96.00" y="0.80" z="1.53" incLanes=":B0_5_0 A0B0_0 B1B0_0" intLanes=":B0_1_0 :B0_6_0"/>
    <junction id=":B0_10_0" type="internal" x="86.80" y="-0.96" z="1.46" incLanes=":B0_7_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0"/>
    <junction id=":B0_11_0" type="internal" x="84.00" y="-0.80" z="1.44" incLanes=":B0_8_0 B1B0_0 C0B0_0" intLanes=":B0_0_0 :B0_4_0"/>
    <junction id=":B1_16_0" type="internal" x="89.04" y="93.20" z="2.17" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_13_0 :B1_14_0"/>
    <junction id=":B1_17_0" type="internal" x="89.20" y="96.00" z="2.17" incLanes=":B1_3_0 A1B1_0 B0B1_0 C1B1_0" intLanes=":B1_4_0 :B1_9_0 :B1_14_0"/>
    <junction id=":B1_18_0" type="internal" x="90.96" y="86.80" z="2.07" incLanes=":B1_10_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_5_0 :B1_6_0 :B1_13_0 :B1_14_0 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="90.80" y="84.00" z="2.07" incLanes=":B1_11_0 A1B1_0 B2B1_0 C1B1_0" intLanes=":B1_1_0 :B1_6_0 :B1_12_0"/>
    <junction id=":B2_16_0" type="internal" x="89.04" y="183.20" z="2.81" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_13_0 :B2_14_0"/>
    <junction id=":B2_17_0" type="internal" x="89.20" y="186.00" z="2.81" incLanes=":B2_3_0 A2B2_0 B1B2_0 C2B2_0" intLanes=":B2_4_0 :B2_9_0 :B2_14_0"/>
    <junction id=":B2_18_0" type="internal" x="90.96" y="176.80" z="2.71" incLanes=":B2_10_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_5_0 :B2_6_0 :B2_13_0 :B2_14_0 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="90.80" y="174.00" z="2.71" incLanes=":B2_11_0 A2B2_0 B3B2_0 C2B2_0" intLanes=":B2_1_0 :B2_6_0 :B2_12_0"/>
    <junction id=":B3_9_0" type="internal" x="93.20" y="270.96" z="3.42" incLanes=":B3_1_0 A3B3_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0"/>
    <junction id=":B3_10_0" type="internal" x="96.00" y="270.80" z="3.44" incLanes=":B3_2_0 A3B3_0 B2B3_0" intLanes=":B3_3_0 :B3_7_0"/>
    <junction id=":B3_11_0" type="internal" x="84.00" y="269.20" z="3.34" incLanes=":B3_8_0 B2B3_0 C3B3_0" intLanes=":B3_0_0 :B3_4_0"/>
    <junction id=":C0_9_0" type="internal" x="186.00" y="0.80" z="2.17" incLanes=":C0_5_0 B0C0_0 C1C0_0" intLanes=":C0_1_0 :C0_6_0"/>
    <junction id=":C0_10_0" type="internal" x="176.80" y="-0.96" z="2.10" incLanes=":C0_7_0 D0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0"/>
    <junction id=":C0_11_0" type="internal" x="174.00" y="-0.80" z="2.07" incLanes=":C0_8_0 C1C0_0 D0C0_0" intLanes=":C0_0_0 :C0_4_0"/>
    <junction id=":C1_16_0" type="internal" x="179.04" y="93.20" z="2.81" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_13_0 :C1_14_0"/>
    <junction id=":C1_17_0" type="internal" x="179.20" y="96.00" z="2.81" incLanes=":C1_3_0 B1C1_0 C0C1_0 D1C1_0" intLanes=":C1_4_0 :C1_9_0 :C1_14_0"/>
    <junction id=":C1_18_0" type="internal" x="180.96" y="86.80" z="2.71" incLanes=":C1_10_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_5_0 :C1_6_0 :C1_13_0 :C1_14_0 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="180.80" y="84.00" z="2.71" incLanes=":C1_11_0 B1C1_0 C2C1_0 D1C1_0" intLanes=":C1_1_0 :C1_6_0 :C1_12_0"/>
    <junction id=":C2_16_0" type="internal" x="179.04" y="183.20" z="3.44" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_13_0 :C2_14_0"/>
    <junction id=":C2_17_0" type="internal" x="179.20" y="186.00" z="3.44" incLanes=":C2_3_0 B2C2_0 C1C2_0 D2C2_0" intLanes=":C2_4_0 :C2_9_0 :C2_14_0"/>
    <junction id=":C2_18_0" type="internal" x="180.96" y="176.80" z="3.34" incLanes=":C2_10_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_5_0 :C2_6_0 :C2_13_0 :C2_14_0 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="180.80" y="174.00" z="3.34" incLanes=":C2_11_0 B2C2_0 C3C2_0 D2C2_0" intLanes=":C2_1_0 :C2_6_0 :C2_12_0"/>
    <junction id=":C3_9_0" type="internal" x="183.20" y="270.96" z="4.05" incLanes=":C3_1_0 B3C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0"/>
    <junction id=":C3_10_0" type="internal" x="186.00" y="270.80" z="4.08" incLanes=":C3_2_0 B3C3_0 C2C3_0" intLanes=":C3_3_0 :C3_7_0"/>
    <junction id=":C3_11_0" type="internal" x="174.00" y="269.20" z="3.98" incLanes=":C3_8_0 C2C3_0 D3C3_0" intLanes=":C3_0_0 :C3_4_0"/>
    <junction id=":D1_9_0" type="internal" x="269.20" y="96.00" z="3.44" incLanes=":D1_2_0 C1D1_0 D0D1_0" intLanes=":D1_3_0 :D1_7_0"/>
    <junction id=":D1_10_0" type="internal" x="270.96" y="86.80" z="3.34" incLanes=":D1_4_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_7_0 :D1_8_0"/>
    <junction id=":D1_11_0" type="internal" x="270.80" y="84.00" z="3.34" incLanes=":D1_5_0 C1D1_0 D2D1_0" intLanes=":D1_1_0 :D1_6_0"/>
    <junction id=":D2_9_0" type="internal" x="269.20" y="186.00" z="4.08" incLanes=":D2_2_0 C2D2_0 D1D2_0" intLanes=":D2_3_0 :D2_7_0"/>
    <junction id=":D2_10_0" type="internal" x="270.96" y="176.80" z="3.98" incLanes=":D2_4_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_7_0 :D2_8_0"/>
    <junction id=":D2_11_0" type="internal" x="270.80" y="174.00" z="3.98" incLanes=":D2_5_0 C2D2_0 D3D2_0" intLanes=":D2_1_0 :D2_6_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A0" fromLane="0" toLane="0" via=":A1_8_0" dir="t" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_8_0" dir="t" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A1" fromLane="0" toLane="0" via=":A2_8_0" dir="t" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_15_0" dir="t" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A2" fromLane="0" toLane="0" via=":A1_2_0" dir="t" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_1_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_15_0" dir="t" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_1_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A3" fromLane="0" toLane="0" via=":A2_2_0" dir="t" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_7_0" dir="s" state="M"/>
    <connection from="A3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_8_0" dir="t" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_1_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_10_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1B0" fromLane="0" toLane="0" via=":B1_11_0" dir="t" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_7_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_8_0" dir="t" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="t" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="t" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_10_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_11_0" dir="t" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_15_0" dir="t" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_4_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_5_0" dir="t" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="t" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_4_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="t" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_15_0" dir="t" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="t" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_7_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" dir="t" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="t" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_10_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1C0" fromLane="0" toLane="0" via=":C1_11_0" dir="t" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_1_0" dir="l" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" dir="t" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="t" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_10_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C1" fromLane="0" toLane="0" via=":C2_11_0" dir="t" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" dir="t" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" dir="t" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="t" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_3_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" dir="t" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" dir="t" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" dir="t" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" dir="t" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_5_0" dir="t" state="m"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1D0" fromLane="0" toLane="0" via=":D1_5_0" dir="t" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_7_0" dir="t" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" dir="t" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_6_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_7_0" dir="t" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1D2" fromLane="0" toLane="0" via=":D1_2_0" dir="t" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="l" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" dir="t" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2D3" fromLane="0" toLane="0" via=":D2_2_0" dir="t" state="m"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="0" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="0" via=":A1_10_0" dir="t" state="m"/>
    <connection from=":A1_10" to="A1A2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1A0" fromLane="0" toLane="0" via=":A1_11_0" dir="t" state="m"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="0" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="0" via=":A2_10_0" dir="t" state="m"/>
    <connection from=":A2_10" to="A2A3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_5" to="A2B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_8" to="A2A1" fromLane="0" toLane="0" via=":A2_11_0" dir="t" state="m"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="0" toLane="0" via=":B0_9_0" dir="t" state="m"/>
    <connection from=":B0_9" to="B0C0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="0" via=":B0_10_0" dir="l" state="m"/>
    <connection from=":B0_10" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="0" via=":B0_11_0" dir="t" state="m"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" via=":B1_17_0" dir="t" state="m"/>
    <connection from=":B1_17" to="B1B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_10" to="B1A1" fromLane="0" toLane="0" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_11" to="B1B0" fromLane="0" toLane="0" via=":B1_19_0" dir="t" state="m"/>
    <connection from=":B1_19" to="B1B0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_15" to="B1A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" via=":B2_17_0" dir="t" state="m"/>
    <connection from=":B2_17" to="B2B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_10" to="B2A2" fromLane="0" toLane="0" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_11" to="B2B1" fromLane="0" toLane="0" via=":B2_19_0" dir="t" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_14" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_15" to="B2A2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" dir="t" state="m"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="0" via=":B3_11_0" dir="t" state="m"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0D0" fromLane="0" toLane="0" via=":C0_9_0" dir="t" state="m"/>
    <connection from=":C0_9" to="C0D0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="0" via=":C0_10_0" dir="l" state="m"/>
    <connection from=":C0_10" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_8" to="C0B0" fromLane="0" toLane="0" via=":C0_11_0" dir="t" state="m"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" via=":C1_17_0" dir="t" state="m"/>
    <connection from=":C1_17" to="C1C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_7" to="C1D1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_10" to="C1B1" fromLane="0" toLane="0" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_11" to="C1C0" fromLane="0" toLane="0" via=":C1_19_0" dir="t" state="m"/>
    <connection from=":C1_19" to="C1C0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_14" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_15" to="C1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" via=":C2_17_0" dir="t" state="m"/>
    <connection from=":C2_17" to="C2C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_7" to="C2D2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_10" to="C2B2" fromLane="0" toLane="0" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_11" to="C2C1" fromLane="0" toLane="0" via=":C2_19_0" dir="t" state="m"/>
    <connection from=":C2_19" to="C2C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_14" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_15" to="C2B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" dir="l" state="m"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" dir="t" state="m"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" via=":C3_11_0" dir="t" state="m"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" dir="t" state="m"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" via=":D1_10_0" dir="l" state="m"/>
    <connection from=":D1_10" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" via=":D1_11_0" dir="t" state="m"/>
    <connection from=":D1_11" to="D1D0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D1_6" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" dir="t" state="m"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" via=":D2_10_0" dir="l" state="m"/>
    <connection from=":D2_10" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" via=":D2_11_0" dir="t" state="m"/>
    <connection from=":D2_11" to="D2D1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D2_6" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
