<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-402990.32,-5794389.48" convBoundary="1432.97,1330.57,2815.31,2583.21" origBoundary="13.576712,52.291597,13.630952,52.319872" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.primary" priority="9" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>
    <type id="highway.unclassified" priority="5" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="0"/>

    <edge id=":2038034122_0" function="internal">
        <lane id=":2038034122_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="17.70" length="9.92" shape="1747.33,2283.07 1746.81,2280.58 1746.29,2278.90 1745.46,2277.35 1744.04,2275.24"/>
        <lane id=":2038034122_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.02" length="9.92" shape="1747.33,2283.07 1747.22,2280.12 1747.69,2277.96 1747.80,2275.94 1746.67,2273.42"/>
        <lane id=":2038034122_0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="9.92" shape="1750.47,2282.47 1750.29,2279.14 1750.66,2276.71 1750.65,2274.44 1749.30,2271.60"/>
    </edge>
    <edge id=":21432413_0" function="internal">
        <lane id=":21432413_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="10.76" shape="1665.75,2395.12 1668.46,2393.74 1670.40,2392.69 1672.33,2391.48 1674.97,2389.60"/>
    </edge>
    <edge id=":21432419_0" function="internal">
        <lane id=":21432419_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="8.52" shape="1545.39,2331.84 1544.69,2334.26 1544.34,2335.97 1544.26,2337.70 1544.34,2340.22"/>
    </edge>
    <edge id=":21432419_1" function="internal">
        <lane id=":21432419_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="3.65" length="4.67" shape="1545.39,2331.84 1544.28,2332.76 1543.40,2332.91 1542.75,2332.30 1542.33,2330.92"/>
    </edge>
    <edge id=":21432419_2" function="internal">
        <lane id=":21432419_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.66" length="9.69" shape="1540.74,2340.43 1540.88,2337.56 1541.09,2335.60 1541.52,2333.67 1542.33,2330.92"/>
    </edge>
    <edge id=":2314229789_0" function="internal">
        <lane id=":2314229789_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="12.79" shape="1789.47,2315.50 1792.67,2313.47 1794.69,2311.81 1796.73,2310.18 1800.00,2308.28"/>
        <lane id=":2314229789_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="15.79" shape="1788.25,2319.84 1801.43,2311.14"/>
        <lane id=":2314229789_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="19.04" shape="1786.96,2324.41 1791.60,2321.18 1794.71,2318.85 1797.92,2316.69 1802.87,2314.00"/>
    </edge>
    <edge id=":2386430379_0" function="internal">
        <lane id=":2386430379_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="0.29" shape="1736.88,1973.62 1736.88,1973.88"/>
        <lane id=":2386430379_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="0.29" shape="1733.68,1973.57 1733.68,1973.89"/>
    </edge>
    <edge id=":2620251419_0" function="internal">
        <lane id=":2620251419_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="8.21" shape="1737.32,1892.83 1737.56,1895.23 1738.11,1896.84 1738.66,1898.44 1738.90,1900.84"/>
        <lane id=":2620251419_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="8.21" shape="1737.32,1892.83 1737.06,1895.23 1736.51,1896.83 1735.96,1898.43 1735.70,1900.83"/>
        <lane id=":2620251419_0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="8.21" shape="1734.12,1892.83 1733.86,1895.22 1733.31,1896.82 1732.76,1898.43 1732.50,1900.82"/>
    </edge>
    <edge id=":2620251421_0" function="internal">
        <lane id=":2620251421_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.39" shape="1643.07,1951.81 1651.07,1951.75"/>
        <lane id=":2620251421_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.39" shape="1643.07,1951.81 1645.53,1952.27 1647.07,1953.36 1648.61,1954.45 1651.07,1954.95"/>
    </edge>
    <edge id=":2620251424_0" function="internal">
        <lane id=":2620251424_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="11.01" shape="1738.22,2096.07 1737.94,2107.08"/>
        <lane id=":2620251424_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.14" length="8.44" shape="1738.22,2096.07 1738.07,2098.36 1737.45,2100.34 1736.36,2102.02 1734.79,2103.38"/>
        <lane id=":2620251424_0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.69" length="5.52" shape="1735.02,2096.19 1734.92,2097.65 1734.50,2098.93 1733.76,2100.02 1732.70,2100.93"/>
    </edge>
    <edge id=":2620251425_0" function="internal">
        <lane id=":2620251425_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="7.49" shape="1648.38,2228.89 1642.45,2233.46"/>
    </edge>
    <edge id=":2620251425_1" function="internal">
        <lane id=":2620251425_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="3.65" length="1.44" shape="1648.38,2228.89 1646.94,2228.93"/>
    </edge>
    <edge id=":2620251425_5" function="internal">
        <lane id=":2620251425_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="3.65" length="3.23" shape="1646.94,2228.93 1646.15,2228.51 1646.01,2227.63 1646.52,2226.28"/>
    </edge>
    <edge id=":2620251425_2" function="internal">
        <lane id=":2620251425_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="8.22" shape="1640.40,2231.01 1641.95,2229.06 1642.46,2227.24 1643.00,2225.47 1644.67,2223.67"/>
        <lane id=":2620251425_2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="8.22" shape="1640.40,2231.01 1646.52,2226.28"/>
    </edge>
    <edge id=":2620251425_4" function="internal">
        <lane id=":2620251425_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="3.65" length="1.44" shape="1640.40,2231.01 1641.83,2230.85"/>
    </edge>
    <edge id=":2620251425_6" function="internal">
        <lane id=":2620251425_6_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="3.65" length="3.23" shape="1641.83,2230.85 1642.65,2231.21 1642.86,2232.08 1642.45,2233.46"/>
    </edge>
    <edge id=":294676939_0" function="internal">
        <lane id=":294676939_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.20" length="11.27" shape="1512.79,2080.04 1510.20,2078.32 1507.69,2077.83 1505.26,2078.58 1502.91,2080.56"/>
    </edge>
    <edge id=":294676939_1" function="internal">
        <lane id=":294676939_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.73" length="1.84" shape="1512.79,2080.04 1511.45,2078.79"/>
    </edge>
    <edge id=":294676939_2" function="internal">
        <lane id=":294676939_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.99" length="1.52" shape="1512.79,2080.04 1511.73,2078.95"/>
    </edge>
    <edge id=":294676939_9" function="internal">
        <lane id=":294676939_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.73" length="9.33" shape="1511.45,2078.79 1509.77,2077.22 1507.60,2074.85 1506.29,2072.95 1505.82,2071.51"/>
    </edge>
    <edge id=":294676939_10" function="internal">
        <lane id=":294676939_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.99" length="3.41" shape="1511.73,2078.95 1511.50,2078.04 1512.09,2077.30 1513.50,2076.74"/>
    </edge>
    <edge id=":294676939_3" function="internal">
        <lane id=":294676939_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.56" length="7.60" shape="1509.02,2071.42 1509.35,2073.43 1510.21,2074.98 1511.59,2076.09 1513.50,2076.74"/>
    </edge>
    <edge id=":294676939_4" function="internal">
        <lane id=":294676939_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.49" length="11.44" shape="1509.02,2071.42 1508.60,2074.43 1507.27,2076.46 1505.29,2078.26 1502.91,2080.56"/>
    </edge>
    <edge id=":294676939_5" function="internal">
        <lane id=":294676939_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1509.02,2071.42 1508.26,2072.64 1507.47,2073.07 1506.66,2072.69 1505.82,2071.51"/>
    </edge>
    <edge id=":294676939_6" function="internal">
        <lane id=":294676939_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.80" length="7.72" shape="1501.83,2077.44 1503.63,2076.55 1504.89,2075.27 1505.62,2073.59 1505.82,2071.51"/>
    </edge>
    <edge id=":294676939_7" function="internal">
        <lane id=":294676939_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.88" shape="1501.83,2077.44 1504.96,2076.52 1507.60,2076.13 1510.28,2076.22 1513.50,2076.74"/>
    </edge>
    <edge id=":294676939_8" function="internal">
        <lane id=":294676939_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.96" length="1.18" shape="1501.83,2077.44 1502.97,2077.73"/>
    </edge>
    <edge id=":294676939_11" function="internal">
        <lane id=":294676939_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.96" length="3.64" shape="1502.97,2077.73 1503.27,2077.81 1503.93,2078.45 1503.81,2079.37 1502.91,2080.56"/>
    </edge>
    <edge id=":3038886133_0" function="internal">
        <lane id=":3038886133_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.10" shape="1633.49,1951.95 1633.49,1951.95"/>
    </edge>
    <edge id=":3038886134_0" function="internal">
        <lane id=":3038886134_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.10" shape="1579.25,1954.51 1579.25,1954.51"/>
    </edge>
    <edge id=":3038886135_0" function="internal">
        <lane id=":3038886135_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.30" shape="1633.79,1960.06 1633.49,1960.06"/>
    </edge>
    <edge id=":3038886136_0" function="internal">
        <lane id=":3038886136_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.10" shape="1580.39,1962.56 1580.39,1962.56"/>
    </edge>
    <edge id=":4340288398_0" function="internal">
        <lane id=":4340288398_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.62" length="2.52" shape="1510.16,2100.66 1509.45,2100.88 1508.94,2100.96 1508.43,2100.93 1507.70,2100.79"/>
    </edge>
    <edge id=":4340288398_1" function="internal">
        <lane id=":4340288398_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1510.16,2100.66 1508.77,2100.27"/>
    </edge>
    <edge id=":4340288398_4" function="internal">
        <lane id=":4340288398_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1508.77,2100.27 1508.15,2099.63 1508.28,2098.75 1509.18,2097.62"/>
    </edge>
    <edge id=":4340288398_2" function="internal">
        <lane id=":4340288398_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.84" shape="1508.36,2097.66 1508.60,2097.71 1508.77,2097.72 1508.94,2097.69 1509.18,2097.62"/>
    </edge>
    <edge id=":4340288398_3" function="internal">
        <lane id=":4340288398_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1508.36,2097.66 1509.37,2098.69"/>
    </edge>
    <edge id=":4340288398_5" function="internal">
        <lane id=":4340288398_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1509.37,2098.69 1509.59,2099.56 1509.04,2100.26 1507.70,2100.79"/>
    </edge>
    <edge id=":59909485_0" function="internal">
        <lane id=":59909485_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.90" length="8.48" shape="1515.41,1962.97 1513.05,1962.20 1510.98,1962.15 1509.21,1962.81 1507.73,1964.19"/>
    </edge>
    <edge id=":59909485_1" function="internal">
        <lane id=":59909485_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.68" length="13.71" shape="1515.41,1962.97 1512.08,1961.14 1509.40,1958.94 1507.40,1956.39 1506.07,1953.49"/>
    </edge>
    <edge id=":59909485_2" function="internal">
        <lane id=":59909485_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.66" length="5.18" shape="1515.41,1962.97 1513.41,1961.33 1512.83,1959.83 1513.35,1959.00"/>
    </edge>
    <edge id=":59909485_9" function="internal">
        <lane id=":59909485_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.66" length="3.22" shape="1513.35,1959.00 1513.69,1958.47 1515.97,1957.25"/>
    </edge>
    <edge id=":59909485_3" function="internal">
        <lane id=":59909485_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.41" length="9.55" shape="1508.83,1951.62 1509.81,1953.64 1511.33,1955.25 1513.39,1956.46 1515.97,1957.25"/>
    </edge>
    <edge id=":59909485_4" function="internal">
        <lane id=":59909485_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.34" length="3.82" shape="1508.83,1951.62 1509.71,1955.34"/>
    </edge>
    <edge id=":59909485_5" function="internal">
        <lane id=":59909485_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.70" length="1.66" shape="1508.83,1951.62 1508.84,1953.12 1508.76,1953.26"/>
    </edge>
    <edge id=":59909485_10" function="internal">
        <lane id=":59909485_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.34" length="9.30" shape="1509.71,1955.34 1509.82,1958.67 1509.16,1961.63 1507.73,1964.19"/>
    </edge>
    <edge id=":59909485_11" function="internal">
        <lane id=":59909485_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.70" length="3.20" shape="1508.76,1953.26 1508.38,1953.93 1507.46,1954.05 1506.07,1953.49"/>
    </edge>
    <edge id=":59909485_6" function="internal">
        <lane id=":59909485_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.71" length="9.16" shape="1505.19,1962.25 1506.22,1960.42 1506.71,1958.35 1506.66,1956.04 1506.07,1953.49"/>
    </edge>
    <edge id=":59909485_7" function="internal">
        <lane id=":59909485_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="9.20" length="12.56" shape="1505.19,1962.25 1507.65,1959.59 1510.27,1957.88 1513.04,1957.10 1515.97,1957.25"/>
    </edge>
    <edge id=":59909485_8" function="internal">
        <lane id=":59909485_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1505.19,1962.25 1506.55,1961.78 1507.43,1961.95 1507.82,1962.75 1507.73,1964.19"/>
    </edge>
    <edge id=":cluster_21432412_32500298_0" function="internal">
        <lane id=":cluster_21432412_32500298_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="12.60" shape="1741.77,2182.65 1743.87,2195.08"/>
        <lane id=":cluster_21432412_32500298_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="21.82" shape="1738.23,2180.06 1741.93,2201.56"/>
    </edge>
    <edge id=":cluster_21432412_32500298_2" function="internal">
        <lane id=":cluster_21432412_32500298_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="10.46" length="23.40" shape="1734.68,2177.47 1734.54,2183.67 1732.41,2188.53 1728.29,2192.04 1722.18,2194.20"/>
    </edge>
    <edge id=":cluster_21432412_32500298_3" function="internal">
        <lane id=":cluster_21432412_32500298_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="5.18" length="4.92" shape="1725.69,2186.93 1726.67,2186.49 1727.32,2185.68 1727.64,2184.49 1727.62,2182.92"/>
    </edge>
    <edge id=":cluster_21432412_32500298_4" function="internal">
        <lane id=":cluster_21432412_32500298_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="10.25" length="24.08" shape="1723.93,2190.56 1730.72,2190.06 1735.98,2191.73 1739.72,2195.56 1741.93,2201.56"/>
    </edge>
    <edge id=":cluster_21432412_32500298_5" function="internal">
        <lane id=":cluster_21432412_32500298_5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="6.60" length="9.48" shape="1727.82,2200.46 1726.97,2197.38 1725.74,2195.31 1724.14,2194.25 1722.18,2194.20"/>
    </edge>
    <edge id=":cluster_21432412_32500298_6" function="internal">
        <lane id=":cluster_21432412_32500298_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="20.57" shape="1731.58,2203.11 1727.62,2182.92"/>
        <lane id=":cluster_21432412_32500298_6_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="28.78" shape="1735.33,2205.76 1730.27,2177.43"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_0" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="9.59" shape="1738.78,1953.46 1738.51,1956.27 1737.92,1958.15 1737.32,1960.03 1737.02,1962.84"/>
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="16.52" shape="1735.59,1949.90 1735.31,1954.78 1734.72,1958.10 1734.10,1961.41 1733.78,1966.30"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_2" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.09" length="23.06" shape="1732.39,1946.34 1731.43,1952.17 1728.57,1956.34 1723.82,1958.86 1717.16,1959.72"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_3" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.09" length="4.27" shape="1732.39,1946.34 1728.54,1944.51"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_11" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.09" length="2.18" shape="1728.54,1944.51 1726.57,1943.58"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_4" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.33" length="11.76" shape="1715.30,1951.85 1718.83,1951.45 1721.35,1950.24 1722.86,1948.21 1723.37,1945.37"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_5" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.14" length="23.63" shape="1716.06,1955.05 1723.87,1955.76 1729.42,1957.87 1732.73,1961.38 1733.78,1966.30"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_6" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.22" length="7.01" shape="1716.06,1955.05 1718.09,1955.81 1718.95,1956.84 1718.64,1958.14 1717.16,1959.72"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_7" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.84" length="10.12" shape="1723.14,1966.27 1722.77,1963.40 1721.65,1961.35 1719.78,1960.12 1717.16,1959.72"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_8" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="20.91" shape="1723.14,1966.27 1723.37,1945.37"/>
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_8_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="24.63" shape="1726.34,1968.21 1726.57,1943.58"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_10" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.37" length="6.29" shape="1726.34,1968.21 1732.43,1966.64"/>
    </edge>
    <edge id=":cluster_2348249220_2620251422_59909497_59909498_12" function="internal">
        <lane id=":cluster_2348249220_2620251422_59909497_59909498_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.37" length="1.39" shape="1732.43,1966.64 1733.78,1966.30"/>
    </edge>

    <edge id="-24498410#1" from="cluster_21432412_32500298" to="2620251425" priority="12" type="highway.motorway_link" shape="1735.58,2190.18 1730.07,2190.91 1723.12,2192.37 1716.16,2193.83 1709.98,2195.54 1703.79,2197.25 1697.99,2199.03 1692.19,2200.81 1685.07,2204.12 1677.96,2207.44 1670.48,2211.59 1663.01,2215.74 1659.10,2218.92 1655.18,2222.09 1649.75,2225.95 1644.32,2229.81">
        <lane id="-24498410#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="82.48" shape="1722.18,2194.20 1716.54,2195.39 1710.41,2197.08 1704.24,2198.79 1698.46,2200.56 1692.76,2202.31 1685.75,2205.57 1678.69,2208.87 1671.26,2212.99 1663.91,2217.07 1660.11,2220.16 1656.15,2223.37 1650.68,2227.25 1648.38,2228.89">
            <param key="origId" value="24498410"/>
        </lane>
    </edge>
    <edge id="-256366919" from="21432419" to="2620251425" priority="12" type="highway.motorway_link" shape="1542.55,2335.72 1544.68,2328.65 1546.82,2321.59 1549.40,2316.05 1551.97,2310.52 1555.79,2305.48 1559.61,2300.43 1564.33,2295.48 1569.05,2290.54 1574.16,2286.14 1579.26,2281.75 1586.08,2276.47 1592.89,2271.18 1599.71,2265.90 1606.53,2260.62 1613.34,2255.33 1620.16,2250.05 1626.20,2244.99 1632.24,2239.93 1638.28,2234.87 1644.32,2229.81">
        <lane id="-256366919_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="142.66" shape="1542.33,2330.92 1543.15,2328.19 1545.32,2321.02 1547.95,2315.38 1550.59,2309.69 1554.51,2304.51 1558.39,2299.39 1563.17,2294.38 1567.95,2289.38 1573.12,2284.93 1578.25,2280.51 1585.10,2275.21 1591.91,2269.92 1598.73,2264.63 1605.55,2259.36 1612.36,2254.07 1619.16,2248.80 1625.17,2243.76 1631.21,2238.70 1637.25,2233.64 1640.40,2231.01">
            <param key="origId" value="256366919 256366918"/>
        </lane>
    </edge>
    <edge id="-256366931#0" from="3038886133" to="2620251421" name="Halskestraße" priority="5" type="highway.unclassified" shape="1633.51,1953.55 1640.30,1953.45 1647.09,1953.35">
        <lane id="-256366931#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.59" shape="1633.49,1951.95 1640.28,1951.85 1643.07,1951.81">
            <param key="origId" value="256366931"/>
        </lane>
    </edge>
    <edge id="-256366931#1" from="3038886134" to="3038886133" name="Halskestraße" priority="5" type="highway.unclassified" shape="1579.35,1956.11 1588.78,1955.53 1598.20,1954.95 1607.62,1954.37 1617.05,1953.79 1625.28,1953.67 1633.51,1953.55">
        <lane id="-256366931#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="54.31" shape="1579.25,1954.51 1588.68,1953.93 1598.10,1953.35 1607.52,1952.77 1616.99,1952.19 1625.26,1952.07 1633.49,1951.95">
            <param key="origId" value="256366931"/>
        </lane>
    </edge>
    <edge id="-256366931#3" from="59909485" to="3038886134" name="Halskestraße" priority="5" type="highway.unclassified" shape="1510.63,1957.78 1520.14,1959.75 1526.52,1959.36 1532.91,1958.97 1542.20,1958.40 1551.49,1957.83 1560.77,1957.25 1570.06,1956.68 1579.35,1956.11">
        <lane id="-256366931#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="63.48" shape="1515.97,1957.25 1520.26,1958.14 1526.42,1957.76 1532.81,1957.37 1542.10,1956.80 1551.39,1956.23 1560.67,1955.65 1569.96,1955.08 1579.25,1954.51">
            <param key="origId" value="256366931"/>
        </lane>
    </edge>
    <edge id="-26842749" from="59909485" to="294676939" priority="5" type="highway.unclassified" shape="1510.63,1957.78 1507.46,1961.91 1504.30,1966.04 1504.57,1975.30 1504.85,1984.57 1505.12,1993.83 1505.40,2003.09 1505.67,2012.36 1505.94,2021.62 1506.22,2030.88 1506.49,2040.15 1506.77,2049.41 1507.04,2058.67 1507.32,2067.94 1507.59,2077.20">
        <lane id="-26842749_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="107.89" shape="1507.73,1964.19 1505.92,1966.56 1506.17,1975.25 1506.45,1984.52 1506.72,1993.78 1507.00,2003.04 1507.27,2012.31 1507.54,2021.57 1507.82,2030.83 1508.09,2040.10 1508.37,2049.36 1508.64,2058.62 1508.92,2067.89 1509.02,2071.42">
            <param key="origId" value="26842749"/>
        </lane>
    </edge>
    <edge id="-436150918" from="294676939" to="4340288398" priority="5" type="highway.unclassified" shape="1507.59,2077.20 1502.14,2079.02 1498.33,2083.31 1497.16,2088.93 1498.96,2094.38 1503.24,2098.21 1508.86,2099.40">
        <lane id="-436150918_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="23.80" shape="1502.91,2080.56 1499.81,2084.05 1498.81,2088.84 1500.35,2093.47 1503.99,2096.73 1508.36,2097.66">
            <param key="origId" value="436150918"/>
        </lane>
    </edge>
    <edge id="-8008670#1" from="59909485" to="gneJ2" name="Siemensstraße" priority="5" type="highway.unclassified" shape="1510.63,1957.78 1507.81,1953.67 1506.29,1948.98 1505.42,1946.03 1505.14,1936.29 1504.87,1926.56 1504.59,1916.82 1504.31,1907.08 1504.04,1897.35 1503.76,1887.61 1503.48,1877.88 1503.20,1868.14 1502.93,1858.40 1502.65,1848.67 1502.37,1838.93 1502.10,1829.20 1501.82,1819.46 1501.17,1812.61 1500.52,1805.75 1499.87,1798.90 1498.46,1790.60 1497.04,1782.30 1495.63,1774.00 1493.40,1764.93 1491.17,1755.86 1489.24,1747.03 1486.40,1738.68 1483.55,1730.33 1479.97,1721.15 1476.39,1711.98 1472.81,1702.80 1469.24,1693.62 1465.66,1684.45 1462.08,1675.27 1458.50,1666.10 1454.92,1656.92 1452.55,1650.58 1450.19,1644.23 1447.82,1637.89 1445.02,1628.67 1442.22,1619.45 1439.99,1609.96 1437.76,1600.47 1436.32,1591.15 1435.94,1588.63 1435.20,1581.15 1434.45,1573.67 1433.81,1566.59 1432.97,1557.36 1433.42,1550.64 1433.88,1543.91 1434.32,1536.60 1434.76,1529.30 1435.49,1521.40 1436.22,1513.50 1437.24,1505.89 1438.26,1498.28 1440.63,1488.84 1443.00,1479.40 1445.38,1469.96 1447.75,1460.51 1450.12,1451.07 1452.49,1441.63 1454.86,1432.19 1457.24,1422.74 1459.61,1413.30 1461.98,1403.86 1464.35,1394.42 1465.93,1385.43 1467.51,1376.45 1469.09,1367.46 1469.94,1358.76 1470.80,1350.06 1471.03,1344.96 1471.26,1339.87">
        <lane id="-8008670#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="628.52" shape="1506.07,1953.49 1504.76,1949.46 1503.83,1946.28 1503.54,1936.34 1503.27,1926.61 1502.99,1916.87 1502.71,1907.13 1502.44,1897.40 1502.16,1887.66 1501.88,1877.93 1501.60,1868.19 1501.33,1858.45 1501.05,1848.72 1500.77,1838.98 1500.50,1829.25 1500.22,1819.56 1499.58,1812.76 1498.93,1805.90 1498.28,1799.11 1496.88,1790.87 1495.46,1782.57 1494.06,1774.33 1491.85,1765.31 1489.61,1756.22 1487.70,1747.46 1484.89,1739.20 1482.05,1730.88 1478.48,1721.73 1474.90,1712.56 1471.32,1703.38 1467.75,1694.20 1464.17,1685.03 1460.59,1675.85 1457.01,1666.68 1453.43,1657.49 1451.05,1651.14 1448.69,1644.79 1446.30,1638.40 1443.49,1629.13 1440.67,1619.87 1438.43,1610.33 1436.19,1600.78 1434.74,1591.39 1434.35,1588.83 1433.61,1581.31 1432.86,1573.82 1432.22,1566.73 1431.37,1557.38 1431.82,1550.53 1432.28,1543.81 1432.72,1536.50 1433.16,1529.18 1433.90,1521.25 1434.63,1513.32 1435.65,1505.68 1436.69,1497.98 1439.08,1488.45 1441.45,1479.01 1443.83,1469.57 1446.20,1460.12 1448.57,1450.68 1450.94,1441.24 1453.31,1431.80 1455.69,1422.35 1458.06,1412.91 1460.43,1403.47 1462.78,1394.09 1464.35,1385.15 1465.93,1376.17 1467.50,1367.24 1468.35,1358.60 1469.20,1349.95 1469.43,1344.89 1469.66,1339.80">
            <param key="origId" value="8008670"/>
        </lane>
    </edge>
    <edge id="-8008671" from="4340288398" to="294676939" priority="5" type="highway.unclassified" shape="1508.86,2099.40 1514.37,2097.63 1518.24,2093.33 1519.43,2087.66 1517.61,2082.18 1513.27,2078.33 1507.59,2077.20">
        <lane id="-8008671_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="23.87" shape="1509.18,2097.62 1513.47,2096.24 1516.76,2092.58 1517.78,2087.75 1516.23,2083.09 1512.79,2080.04">
            <param key="origId" value="8008671"/>
        </lane>
    </edge>
    <edge id="151495034" from="34160979" to="21432419" priority="12" type="highway.motorway_link" spreadType="center" shape="1489.66,2532.33 1485.92,2527.14 1493.32,2520.56 1500.72,2513.98 1508.12,2507.40 1515.52,2500.83 1522.92,2494.25 1530.32,2487.67 1533.90,2482.44 1537.47,2477.20 1541.40,2469.17 1544.34,2461.13 1546.60,2454.96 1548.30,2448.80 1549.78,2442.39 1550.42,2435.94 1551.00,2427.12 1550.58,2418.47 1549.29,2410.08 1548.00,2401.69 1546.71,2393.30 1545.42,2384.91 1543.92,2376.55 1542.41,2368.19 1541.28,2361.04 1540.14,2353.89 1540.55,2344.70 1540.96,2335.51 1542.55,2335.72">
        <lane id="151495034_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="218.40" shape="1489.66,2532.33 1485.92,2527.14 1493.32,2520.56 1500.72,2513.98 1508.12,2507.40 1515.52,2500.83 1522.92,2494.25 1530.32,2487.67 1533.90,2482.44 1537.47,2477.20 1541.40,2469.17 1544.34,2461.13 1546.60,2454.96 1548.30,2448.80 1549.78,2442.39 1550.42,2435.94 1551.00,2427.12 1550.58,2418.47 1549.29,2410.08 1548.00,2401.69 1546.71,2393.30 1545.42,2384.91 1543.92,2376.55 1542.41,2368.19 1541.28,2361.04 1540.14,2353.89 1540.55,2344.70 1540.74,2340.43">
            <param key="origId" value="151495034"/>
        </lane>
    </edge>
    <edge id="225981818#1" from="cluster_2348249220_2620251422_59909497_59909498" to="3038886135" name="Halskestraße" priority="5" type="highway.unclassified" spreadType="center" shape="1730.97,1958.04 1724.74,1959.69 1715.63,1959.73 1706.52,1959.76 1697.41,1959.80 1688.30,1959.84 1679.19,1959.88 1670.08,1959.91 1660.97,1959.95 1651.86,1959.99 1642.75,1960.02 1633.64,1960.06">
        <lane id="225981818#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="83.37" shape="1717.16,1959.72 1715.63,1959.73 1706.52,1959.76 1697.41,1959.80 1688.30,1959.84 1679.19,1959.88 1670.08,1959.91 1660.97,1959.95 1651.86,1959.99 1642.75,1960.02 1633.79,1960.06">
            <param key="origId" value="225981818"/>
        </lane>
    </edge>
    <edge id="225981818#2" from="3038886135" to="3038886136" name="Halskestraße" priority="5" type="highway.unclassified" spreadType="center" shape="1633.64,1960.06 1625.44,1960.09 1617.24,1960.12 1608.03,1960.73 1598.81,1961.34 1589.60,1961.95 1580.39,1962.56">
        <lane id="225981818#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="53.18" shape="1633.49,1960.06 1625.44,1960.09 1617.24,1960.12 1608.03,1960.73 1598.81,1961.34 1589.60,1961.95 1580.39,1962.56">
            <param key="origId" value="225981818"/>
        </lane>
    </edge>
    <edge id="225981818#3" from="3038886136" to="59909485" name="Halskestraße" priority="5" type="highway.unclassified" spreadType="center" shape="1580.39,1962.56 1570.99,1963.18 1561.58,1963.80 1552.18,1964.43 1542.77,1965.05 1533.37,1965.67 1528.14,1966.02 1522.91,1966.36 1515.16,1962.86 1509.44,1958.84">
        <lane id="225981818#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="65.83" shape="1580.39,1962.56 1570.99,1963.18 1561.58,1963.80 1552.18,1964.43 1542.77,1965.05 1533.37,1965.67 1528.14,1966.02 1522.91,1966.36 1515.41,1962.97">
            <param key="origId" value="225981818"/>
        </lane>
    </edge>
    <edge id="24498409" from="21432419" to="21432413" priority="12" type="highway.motorway_link" spreadType="center" shape="1542.55,2335.72 1544.14,2335.52 1544.54,2344.97 1544.93,2354.42 1546.70,2362.05 1548.46,2369.69 1552.56,2378.19 1556.66,2386.69 1562.64,2393.17 1568.63,2399.65 1576.24,2404.34 1583.86,2409.03 1591.49,2411.48 1599.12,2413.93 1607.28,2414.67 1615.44,2415.42 1622.58,2414.50 1629.73,2413.57 1638.05,2409.31 1646.37,2405.05 1654.69,2400.78 1663.01,2396.52 1671.33,2392.26 1676.39,2396.49">
        <lane id="24498409_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="171.59" shape="1544.34,2340.22 1544.54,2344.97 1544.93,2354.42 1546.70,2362.05 1548.46,2369.69 1552.56,2378.19 1556.66,2386.69 1562.64,2393.17 1568.63,2399.65 1576.24,2404.34 1583.86,2409.03 1591.49,2411.48 1599.12,2413.93 1607.28,2414.67 1615.44,2415.42 1622.58,2414.50 1629.73,2413.57 1638.05,2409.31 1646.37,2405.05 1654.69,2400.78 1663.01,2396.52 1665.75,2395.12">
            <param key="origId" value="24498409"/>
        </lane>
    </edge>
    <edge id="24498410#0" from="2620251425" to="cluster_21432412_32500298" priority="12" type="highway.motorway_link" shape="1644.32,2229.81 1649.75,2225.95 1655.18,2222.09 1659.10,2218.92 1663.01,2215.74 1670.48,2211.59 1677.96,2207.44 1685.07,2204.12 1692.19,2200.81 1697.99,2199.03 1703.79,2197.25 1709.98,2195.54 1716.16,2193.83 1723.12,2192.37 1730.07,2190.91 1735.58,2190.18">
        <lane id="24498410#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="88.16" shape="1644.67,2223.67 1646.97,2222.04 1652.28,2218.26 1656.08,2215.19 1660.31,2211.75 1668.15,2207.39 1675.78,2203.16 1683.04,2199.77 1690.47,2196.32 1696.58,2194.44 1702.45,2192.64 1708.70,2190.91 1715.03,2189.16 1722.13,2187.67 1725.69,2186.93">
            <param key="origId" value="24498410"/>
        </lane>
        <lane id="24498410#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="88.16" shape="1646.52,2226.28 1648.82,2224.65 1654.21,2220.81 1658.09,2217.68 1662.11,2214.41 1669.70,2210.19 1677.23,2206.01 1684.39,2202.67 1691.62,2199.31 1697.52,2197.50 1703.34,2195.71 1709.55,2194.00 1715.78,2192.27 1722.79,2190.80 1723.93,2190.56">
            <param key="origId" value="24498410"/>
        </lane>
    </edge>
    <edge id="256366918" from="2620251425" to="21432419" priority="12" type="highway.motorway_link" shape="1644.32,2229.81 1638.28,2234.87 1632.24,2239.93 1626.20,2244.99 1620.16,2250.05 1613.34,2255.33 1606.53,2260.62 1599.71,2265.90 1592.89,2271.18 1586.08,2276.47 1579.26,2281.75 1574.16,2286.14 1569.05,2290.54 1564.33,2295.48 1559.61,2300.43 1555.79,2305.48 1551.97,2310.52 1549.40,2316.05 1546.82,2321.59 1544.68,2328.65 1542.55,2335.72">
        <lane id="256366918_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="140.79" shape="1642.45,2233.46 1639.31,2236.10 1633.27,2241.16 1627.23,2246.22 1621.16,2251.30 1614.32,2256.59 1607.51,2261.88 1600.69,2267.17 1593.87,2272.44 1587.06,2277.73 1580.27,2282.99 1575.20,2287.35 1570.15,2291.70 1565.49,2296.58 1560.83,2301.47 1557.07,2306.45 1553.35,2311.35 1550.85,2316.72 1548.32,2322.16 1546.21,2329.11 1545.39,2331.84">
            <param key="origId" value="256366918 256366919"/>
        </lane>
    </edge>
    <edge id="256366921#0" from="2038034122" to="cluster_21432412_32500298" priority="9" type="highway.primary" spreadType="center" shape="1747.27,2274.29 1745.02,2271.04 1743.21,2261.94 1741.41,2252.83 1739.60,2243.73 1737.79,2234.62 1735.98,2225.52 1734.18,2216.41 1732.37,2207.31 1731.28,2201.54 1730.20,2195.76 1735.58,2190.18">
        <lane id="256366921#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="72.15" shape="1744.04,2275.24 1742.01,2272.32 1740.07,2262.56 1738.27,2253.45 1736.46,2244.35 1734.65,2235.24 1732.84,2226.14 1731.04,2217.03 1729.23,2207.92 1728.14,2202.13 1727.82,2200.46">
            <param key="origId" value="256366921"/>
        </lane>
        <lane id="256366921#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="72.15" shape="1746.67,2273.42 1745.02,2271.04 1743.21,2261.94 1741.41,2252.83 1739.60,2243.73 1737.79,2234.62 1735.98,2225.52 1734.18,2216.41 1732.37,2207.31 1731.58,2203.11">
            <param key="origId" value="256366921"/>
        </lane>
        <lane id="256366921#0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="72.15" shape="1749.30,2271.60 1748.03,2269.76 1746.35,2261.32 1744.55,2252.21 1742.74,2243.11 1740.93,2234.00 1739.12,2224.90 1737.32,2215.79 1735.51,2206.70 1735.33,2205.76">
            <param key="origId" value="256366921"/>
        </lane>
    </edge>
    <edge id="256366923#0" from="2620251419" to="cluster_2348249220_2620251422_59909497_59909498" priority="9" type="highway.primary" spreadType="center" shape="1735.71,1896.83 1735.69,1906.24 1735.67,1915.65 1735.64,1925.06 1735.62,1934.48 1735.60,1943.89 1735.58,1953.30 1730.19,1956.64">
        <lane id="256366923#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="49.07" shape="1738.90,1900.84 1738.89,1906.25 1738.87,1915.66 1738.84,1925.07 1738.82,1934.49 1738.80,1943.90 1738.78,1953.46">
            <param key="origId" value="256366923"/>
        </lane>
        <lane id="256366923#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="49.07" shape="1735.70,1900.83 1735.69,1906.24 1735.67,1915.65 1735.64,1925.06 1735.62,1934.48 1735.60,1943.89 1735.59,1949.90">
            <param key="origId" value="256366923"/>
        </lane>
        <lane id="256366923#0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="49.07" shape="1732.50,1900.82 1732.49,1906.23 1732.47,1915.64 1732.44,1925.05 1732.42,1934.47 1732.40,1943.88 1732.39,1946.34">
            <param key="origId" value="256366923"/>
        </lane>
    </edge>
    <edge id="256366925" from="cluster_21432412_32500298" to="32500292" priority="9" type="highway.primary" spreadType="center" shape="1735.58,2190.18 1741.09,2189.45 1742.82,2197.93 1744.55,2206.40 1746.28,2214.88 1748.01,2223.36 1749.74,2231.83 1751.47,2240.31 1753.21,2249.81 1754.96,2259.31 1756.70,2268.81 1758.45,2278.31 1760.19,2287.81 1761.73,2296.31 1763.28,2304.82 1764.82,2313.32 1765.53,2319.55 1766.24,2325.79 1767.02,2335.52 1767.79,2345.25 1767.92,2352.48 1768.06,2359.72 1767.96,2367.60 1767.86,2375.49 1767.16,2382.32 1766.47,2389.14 1765.77,2395.97 1764.39,2405.06 1763.00,2414.15 1761.62,2423.25 1760.24,2432.34 1758.17,2440.48 1756.10,2448.62 1754.04,2456.77 1751.97,2464.91">
        <lane id="256366925_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="270.37" shape="1743.87,2195.08 1744.39,2197.61 1746.12,2206.08 1747.85,2214.56 1749.58,2223.04 1751.31,2231.51 1753.04,2240.01 1754.78,2249.52 1756.53,2259.02 1758.27,2268.52 1760.02,2278.02 1761.76,2287.52 1763.30,2296.02 1764.85,2304.53 1766.40,2313.09 1767.12,2319.37 1767.83,2325.64 1768.61,2335.39 1769.39,2345.17 1769.52,2352.45 1769.66,2359.71 1769.56,2367.62 1769.46,2375.58 1768.75,2382.48 1768.06,2389.30 1767.36,2396.17 1765.97,2405.30 1764.58,2414.39 1763.20,2423.49 1761.81,2432.66 1759.72,2440.87 1757.65,2449.01 1755.59,2457.16 1753.52,2465.30">
            <param key="origId" value="256366925 151495013 151495010"/>
        </lane>
        <lane id="256366925_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="270.37" shape="1741.93,2201.56 1742.98,2206.72 1744.71,2215.20 1746.44,2223.68 1748.17,2232.15 1749.90,2240.61 1751.64,2250.10 1753.39,2259.60 1755.13,2269.10 1756.88,2278.60 1758.62,2288.10 1760.16,2296.60 1761.71,2305.11 1763.24,2313.55 1763.94,2319.73 1764.65,2325.94 1765.43,2335.65 1766.19,2345.33 1766.32,2352.51 1766.46,2359.73 1766.36,2367.58 1766.26,2375.40 1765.57,2382.16 1764.88,2388.98 1764.18,2395.77 1762.81,2404.82 1761.42,2413.91 1760.04,2423.01 1758.67,2432.02 1756.62,2440.09 1754.55,2448.23 1752.49,2456.38 1750.42,2464.52">
            <param key="origId" value="256366925 151495013 151495010"/>
        </lane>
    </edge>
    <edge id="256366926#0" from="cluster_2348249220_2620251422_59909497_59909498" to="2386430379" priority="9" type="highway.primary" spreadType="center" shape="1730.19,1956.64 1735.46,1960.12 1735.37,1966.93 1735.28,1973.74">
        <lane id="256366926#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="9.03" shape="1737.02,1962.84 1736.97,1966.95 1736.88,1973.62">
            <param key="origId" value="256366926"/>
        </lane>
        <lane id="256366926#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="9.03" shape="1733.78,1966.30 1733.77,1966.91 1733.68,1973.57">
            <param key="origId" value="256366926"/>
        </lane>
    </edge>
    <edge id="256366926#1" from="2386430379" to="2620251424" priority="9" type="highway.primary" spreadType="center" shape="1735.28,1973.74 1735.29,1983.53 1735.31,1993.32 1735.32,2003.11 1735.33,2012.90 1735.35,2022.68 1735.36,2032.47 1735.37,2042.26 1735.39,2052.05 1735.40,2061.84 1735.69,2069.87 1735.97,2077.91 1736.26,2085.94 1736.54,2093.98 1736.83,2102.01">
        <lane id="256366926#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="122.27" shape="1736.88,1973.88 1736.89,1983.53 1736.91,1993.32 1736.92,2003.11 1736.93,2012.90 1736.95,2022.68 1736.96,2032.47 1736.97,2042.26 1736.99,2052.05 1737.00,2061.81 1737.29,2069.81 1737.57,2077.85 1737.86,2085.88 1738.14,2093.92 1738.22,2096.07">
            <param key="origId" value="256366926"/>
        </lane>
        <lane id="256366926#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="122.27" shape="1733.68,1973.89 1733.69,1983.53 1733.71,1993.32 1733.72,2003.11 1733.73,2012.90 1733.75,2022.68 1733.76,2032.47 1733.77,2042.26 1733.79,2052.05 1733.80,2061.87 1734.09,2069.93 1734.37,2077.97 1734.66,2086.00 1734.94,2094.04 1735.02,2096.19">
            <param key="origId" value="256366926"/>
        </lane>
    </edge>
    <edge id="256366927" from="cluster_2348249220_2620251422_59909497_59909498" to="294384759" priority="9" type="highway.primary" spreadType="center" shape="1728.53,1959.37 1724.96,1953.46 1724.97,1943.54 1724.98,1933.62 1724.99,1923.69 1725.00,1913.77 1725.01,1903.85 1725.02,1893.93 1725.03,1884.01 1725.04,1874.08 1725.05,1864.16 1725.06,1854.24 1725.07,1844.32 1725.08,1834.40 1725.10,1824.48 1725.10,1814.55 1725.12,1804.63 1725.13,1794.71 1725.14,1784.79 1725.15,1774.86 1725.16,1764.94 1725.17,1755.02 1725.18,1745.10 1725.19,1735.18 1725.20,1725.26 1725.21,1715.33 1725.22,1705.41 1725.23,1695.49 1725.24,1685.57 1725.25,1675.64 1725.26,1665.72 1725.27,1655.80 1725.28,1645.88 1725.29,1635.96 1725.30,1626.04 1725.31,1616.11 1725.32,1606.19 1725.33,1596.27 1725.34,1586.35 1725.36,1576.42 1725.36,1566.50 1725.38,1556.58 1725.39,1546.66 1725.40,1536.74 1725.41,1526.82 1725.42,1516.89 1725.43,1506.97 1725.44,1497.05 1725.45,1487.13 1725.46,1477.21 1725.47,1467.28 1725.48,1457.36 1725.49,1447.44 1725.55,1437.92 1725.62,1428.40 1725.68,1418.87 1725.75,1409.35 1725.81,1399.83 1725.88,1390.30 1725.94,1380.78 1726.01,1371.26 1725.66,1362.81 1725.30,1354.36 1725.24,1344.70 1725.19,1335.03">
        <lane id="256366927_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="609.46" shape="1723.37,1945.37 1723.37,1943.54 1723.38,1933.62 1723.39,1923.69 1723.40,1913.77 1723.41,1903.85 1723.42,1893.93 1723.43,1884.01 1723.44,1874.08 1723.45,1864.16 1723.46,1854.24 1723.47,1844.32 1723.48,1834.40 1723.50,1824.48 1723.50,1814.55 1723.52,1804.63 1723.53,1794.71 1723.54,1784.79 1723.55,1774.86 1723.56,1764.94 1723.57,1755.02 1723.58,1745.10 1723.59,1735.18 1723.60,1725.26 1723.61,1715.33 1723.62,1705.41 1723.63,1695.49 1723.64,1685.57 1723.65,1675.64 1723.66,1665.72 1723.67,1655.80 1723.68,1645.88 1723.69,1635.96 1723.70,1626.04 1723.71,1616.11 1723.72,1606.19 1723.73,1596.27 1723.74,1586.35 1723.76,1576.42 1723.76,1566.50 1723.78,1556.58 1723.79,1546.66 1723.80,1536.74 1723.81,1526.82 1723.82,1516.89 1723.83,1506.97 1723.84,1497.05 1723.85,1487.13 1723.86,1477.21 1723.87,1467.28 1723.88,1457.36 1723.89,1447.43 1723.95,1437.91 1724.02,1428.39 1724.08,1418.86 1724.15,1409.34 1724.21,1399.82 1724.28,1390.29 1724.34,1380.77 1724.41,1371.29 1724.06,1362.88 1723.70,1354.40 1723.64,1344.71 1723.59,1335.04">
            <param key="origId" value="256366927"/>
        </lane>
        <lane id="256366927_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="609.46" shape="1726.57,1943.58 1726.58,1933.62 1726.59,1923.69 1726.60,1913.77 1726.61,1903.85 1726.62,1893.93 1726.63,1884.01 1726.64,1874.08 1726.65,1864.16 1726.66,1854.24 1726.67,1844.32 1726.68,1834.40 1726.70,1824.48 1726.70,1814.55 1726.72,1804.63 1726.73,1794.71 1726.74,1784.79 1726.75,1774.86 1726.76,1764.94 1726.77,1755.02 1726.78,1745.10 1726.79,1735.18 1726.80,1725.26 1726.81,1715.33 1726.82,1705.41 1726.83,1695.49 1726.84,1685.57 1726.85,1675.64 1726.86,1665.72 1726.87,1655.80 1726.88,1645.88 1726.89,1635.96 1726.90,1626.04 1726.91,1616.11 1726.92,1606.19 1726.93,1596.27 1726.94,1586.35 1726.96,1576.42 1726.96,1566.50 1726.98,1556.58 1726.99,1546.66 1727.00,1536.74 1727.01,1526.82 1727.02,1516.89 1727.03,1506.97 1727.04,1497.05 1727.05,1487.13 1727.06,1477.21 1727.07,1467.28 1727.08,1457.36 1727.09,1447.45 1727.15,1437.93 1727.22,1428.41 1727.28,1418.88 1727.35,1409.36 1727.41,1399.84 1727.48,1390.31 1727.54,1380.79 1727.61,1371.23 1727.26,1362.74 1726.90,1354.32 1726.84,1344.69 1726.79,1335.02">
            <param key="origId" value="256366927"/>
        </lane>
    </edge>
    <edge id="256366928#0" from="2620251424" to="cluster_21432412_32500298" priority="9" type="highway.primary" spreadType="center" shape="1736.83,2102.01 1734.68,2103.46 1734.84,2112.67 1735.01,2121.87 1735.17,2131.08 1735.33,2140.29 1735.50,2149.49 1735.66,2158.70 1736.24,2163.79 1736.83,2168.88 1737.93,2177.69 1739.03,2186.51 1735.58,2190.18">
        <lane id="256366928#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="76.66" shape="1737.94,2107.08 1738.04,2112.61 1738.21,2121.81 1738.37,2131.02 1738.53,2140.23 1738.70,2149.43 1738.86,2158.49 1739.42,2163.42 1740.01,2168.49 1741.11,2177.29 1741.77,2182.65">
            <param key="origId" value="256366928"/>
        </lane>
        <lane id="256366928#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="76.66" shape="1734.79,2103.38 1734.68,2103.46 1734.84,2112.67 1735.01,2121.87 1735.17,2131.08 1735.33,2140.29 1735.50,2149.49 1735.66,2158.70 1736.24,2163.79 1736.83,2168.88 1737.93,2177.69 1738.23,2180.06">
            <param key="origId" value="256366928"/>
        </lane>
        <lane id="256366928#0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="76.66" shape="1732.70,2100.93 1731.45,2101.78 1731.64,2112.73 1731.81,2121.93 1731.97,2131.14 1732.13,2140.35 1732.30,2149.55 1732.46,2158.91 1733.06,2164.16 1733.65,2169.27 1734.68,2177.47">
            <param key="origId" value="256366928"/>
        </lane>
    </edge>
    <edge id="256366930" from="2620251421" to="cluster_2348249220_2620251422_59909497_59909498" name="Halskestraße" priority="5" type="highway.unclassified" spreadType="center" shape="1647.09,1953.35 1656.82,1953.36 1666.56,1953.38 1676.29,1953.39 1686.02,1953.40 1695.76,1953.42 1705.49,1953.43 1715.23,1953.45 1724.96,1953.46 1731.85,1953.91">
        <lane id="256366930_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="64.61" shape="1651.07,1951.75 1656.82,1951.76 1666.56,1951.78 1676.29,1951.79 1686.02,1951.80 1695.76,1951.82 1705.49,1951.83 1715.30,1951.85">
            <param key="origId" value="256366930"/>
        </lane>
        <lane id="256366930_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="64.61" shape="1651.07,1954.95 1656.82,1954.96 1666.56,1954.98 1676.29,1954.99 1686.02,1955.00 1695.76,1955.02 1705.49,1955.03 1715.23,1955.05 1716.06,1955.05">
            <param key="origId" value="256366930"/>
        </lane>
    </edge>
    <edge id="264308376" from="2314229789" to="gneJ0" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1841.90,2290.80 1849.38,2287.04 1856.86,2283.28 1864.35,2279.51 1871.83,2275.75 1880.52,2271.77 1889.21,2267.78 1897.91,2263.80 1906.60,2259.81 1915.29,2255.83 1924.29,2252.35 1933.29,2248.86 1942.28,2245.38 1951.28,2241.90 1960.28,2238.41 1969.28,2234.93 1977.92,2231.85 1986.56,2228.76 1995.20,2225.68 2003.83,2222.60 2012.47,2219.51 2021.11,2216.43 2030.24,2214.32 2039.38,2212.21 2048.52,2210.10 2057.65,2207.99 2066.78,2205.88 2075.92,2203.77 2084.75,2202.06 2093.58,2200.36 2102.41,2198.65 2111.23,2196.95 2120.06,2195.24 2128.89,2193.54 2137.72,2191.83 2146.79,2190.53 2155.87,2189.23 2164.94,2187.93 2174.02,2186.63 2183.09,2185.33 2192.16,2184.03 2201.24,2182.73 2210.31,2181.43 2219.39,2180.13 2228.46,2178.83 2237.73,2177.64 2247.00,2176.46 2256.27,2175.27 2265.54,2174.08 2274.81,2172.90 2284.08,2171.71 2293.35,2170.52 2302.62,2169.33 2311.89,2168.15 2321.16,2166.96 2330.88,2165.74 2340.59,2164.51 2350.31,2163.29 2360.02,2162.06 2369.74,2160.84 2379.45,2159.61 2389.17,2158.39 2398.88,2157.16 2408.60,2155.94 2418.31,2154.71 2428.03,2153.49 2437.74,2152.26 2447.46,2151.04 2457.17,2149.82 2466.89,2148.59 2476.61,2147.37 2486.32,2146.14 2496.04,2144.92 2505.75,2143.69 2515.47,2142.47 2525.18,2141.24 2534.90,2140.02 2544.61,2138.79 2554.33,2137.57 2564.04,2136.34 2573.76,2135.12 2582.75,2134.05 2591.74,2132.98 2600.73,2131.91 2609.72,2130.84 2618.71,2129.76 2627.70,2128.69 2636.69,2127.62 2645.68,2126.55 2654.69,2125.33 2663.69,2124.12 2672.70,2122.90 2681.70,2121.68 2690.71,2120.47 2699.72,2119.25 2708.72,2118.04 2717.73,2116.82 2727.49,2115.58 2737.25,2114.34 2747.00,2113.11 2756.76,2111.87 2766.52,2110.63 2776.28,2109.39 2786.04,2108.15 2795.79,2106.92 2805.55,2105.68 2815.31,2104.44">
        <lane id="264308376_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1041.94" shape="1800.00,2308.28 1847.94,2284.18 1855.42,2280.42 1862.91,2276.65 1870.44,2272.86 1879.19,2268.86 1887.88,2264.87 1896.58,2260.89 1905.27,2256.90 1914.05,2252.88 1923.13,2249.37 1932.13,2245.88 1941.13,2242.40 1950.12,2238.92 1959.12,2235.43 1968.17,2231.93 1976.84,2228.84 1985.48,2225.75 1994.12,2222.67 2002.75,2219.59 2011.39,2216.50 2020.21,2213.35 2029.52,2211.20 2038.66,2209.09 2047.80,2206.98 2056.93,2204.87 2066.06,2202.76 2075.26,2200.64 2084.14,2198.92 2092.97,2197.22 2101.80,2195.51 2110.62,2193.81 2119.45,2192.10 2128.28,2190.40 2137.19,2188.67 2146.34,2187.36 2155.42,2186.06 2164.49,2184.76 2173.57,2183.46 2182.64,2182.16 2191.71,2180.86 2200.79,2179.56 2209.86,2178.26 2218.94,2176.96 2228.03,2175.66 2237.32,2174.47 2246.59,2173.29 2255.86,2172.10 2265.13,2170.91 2274.40,2169.73 2283.67,2168.54 2292.94,2167.35 2302.21,2166.16 2311.48,2164.98 2320.76,2163.79 2330.48,2162.57 2340.19,2161.34 2349.91,2160.12 2359.62,2158.89 2369.34,2157.67 2379.05,2156.44 2388.77,2155.22 2398.48,2153.99 2408.20,2152.77 2417.91,2151.54 2427.63,2150.32 2437.34,2149.09 2447.06,2147.86 2456.77,2146.65 2466.49,2145.42 2476.21,2144.20 2485.92,2142.97 2495.64,2141.75 2505.35,2140.52 2515.07,2139.30 2524.78,2138.07 2534.50,2136.85 2544.21,2135.62 2553.93,2134.40 2563.64,2133.17 2573.37,2131.94 2582.37,2130.87 2591.36,2129.80 2600.35,2128.73 2609.34,2127.66 2618.33,2126.58 2627.32,2125.51 2636.31,2124.44 2645.28,2123.38 2654.26,2122.16 2663.26,2120.95 2672.27,2119.73 2681.27,2118.51 2690.28,2117.30 2699.29,2116.08 2708.29,2114.87 2717.31,2113.65 2727.09,2112.41 2736.85,2111.17 2746.60,2109.94 2756.36,2108.70 2766.12,2107.46 2775.88,2106.22 2785.64,2104.98 2795.39,2103.75 2805.15,2102.51 2814.91,2101.27">
            <param key="origId" value="264308376"/>
        </lane>
        <lane id="264308376_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1041.94" shape="1801.43,2311.14 1849.38,2287.04 1856.86,2283.28 1864.35,2279.51 1871.83,2275.75 1880.52,2271.77 1889.21,2267.78 1897.91,2263.80 1906.60,2259.81 1915.29,2255.83 1924.29,2252.35 1933.29,2248.86 1942.28,2245.38 1951.28,2241.90 1960.28,2238.41 1969.28,2234.93 1977.92,2231.85 1986.56,2228.76 1995.20,2225.68 2003.83,2222.60 2012.47,2219.51 2021.11,2216.43 2030.24,2214.32 2039.38,2212.21 2048.52,2210.10 2057.65,2207.99 2066.78,2205.88 2075.92,2203.77 2084.75,2202.06 2093.58,2200.36 2102.41,2198.65 2111.23,2196.95 2120.06,2195.24 2128.89,2193.54 2137.72,2191.83 2146.79,2190.53 2155.87,2189.23 2164.94,2187.93 2174.02,2186.63 2183.09,2185.33 2192.16,2184.03 2201.24,2182.73 2210.31,2181.43 2219.39,2180.13 2228.46,2178.83 2237.73,2177.64 2247.00,2176.46 2256.27,2175.27 2265.54,2174.08 2274.81,2172.90 2284.08,2171.71 2293.35,2170.52 2302.62,2169.33 2311.89,2168.15 2321.16,2166.96 2330.88,2165.74 2340.59,2164.51 2350.31,2163.29 2360.02,2162.06 2369.74,2160.84 2379.45,2159.61 2389.17,2158.39 2398.88,2157.16 2408.60,2155.94 2418.31,2154.71 2428.03,2153.49 2437.74,2152.26 2447.46,2151.04 2457.17,2149.82 2466.89,2148.59 2476.61,2147.37 2486.32,2146.14 2496.04,2144.92 2505.75,2143.69 2515.47,2142.47 2525.18,2141.24 2534.90,2140.02 2544.61,2138.79 2554.33,2137.57 2564.04,2136.34 2573.76,2135.12 2582.75,2134.05 2591.74,2132.98 2600.73,2131.91 2609.72,2130.84 2618.71,2129.76 2627.70,2128.69 2636.69,2127.62 2645.68,2126.55 2654.69,2125.33 2663.69,2124.12 2672.70,2122.90 2681.70,2121.68 2690.71,2120.47 2699.72,2119.25 2708.72,2118.04 2717.73,2116.82 2727.49,2115.58 2737.25,2114.34 2747.00,2113.11 2756.76,2111.87 2766.52,2110.63 2776.28,2109.39 2786.04,2108.15 2795.79,2106.92 2805.55,2105.68 2815.31,2104.44">
            <param key="origId" value="264308376"/>
        </lane>
        <lane id="264308376_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1041.94" shape="1802.87,2314.00 1850.82,2289.90 1858.30,2286.14 1865.79,2282.37 1873.22,2278.64 1881.85,2274.68 1890.54,2270.69 1899.24,2266.71 1907.93,2262.72 1916.53,2258.78 1925.45,2255.33 1934.45,2251.84 1943.43,2248.36 1952.44,2244.88 1961.44,2241.39 1970.39,2237.93 1979.00,2234.86 1987.64,2231.77 1996.28,2228.69 2004.91,2225.61 2013.55,2222.52 2022.01,2219.51 2030.96,2217.44 2040.10,2215.33 2049.24,2213.22 2058.37,2211.11 2067.50,2209.00 2076.58,2206.90 2085.36,2205.20 2094.19,2203.50 2103.02,2201.79 2111.84,2200.09 2120.67,2198.38 2129.50,2196.68 2138.25,2194.99 2147.24,2193.70 2156.32,2192.40 2165.39,2191.10 2174.47,2189.80 2183.54,2188.50 2192.61,2187.20 2201.69,2185.90 2210.76,2184.60 2219.84,2183.30 2228.89,2182.00 2238.14,2180.81 2247.41,2179.63 2256.68,2178.44 2265.95,2177.25 2275.22,2176.07 2284.49,2174.88 2293.76,2173.69 2303.03,2172.50 2312.30,2171.32 2321.56,2170.13 2331.28,2168.91 2340.99,2167.68 2350.71,2166.46 2360.42,2165.23 2370.14,2164.01 2379.85,2162.78 2389.57,2161.56 2399.28,2160.33 2409.00,2159.11 2418.71,2157.88 2428.43,2156.66 2438.14,2155.43 2447.86,2154.22 2457.57,2152.99 2467.29,2151.76 2477.01,2150.54 2486.72,2149.31 2496.44,2148.09 2506.15,2146.86 2515.87,2145.64 2525.58,2144.41 2535.30,2143.19 2545.01,2141.96 2554.73,2140.74 2564.44,2139.51 2574.15,2138.30 2583.13,2137.23 2592.12,2136.16 2601.11,2135.09 2610.10,2134.02 2619.09,2132.94 2628.08,2131.87 2637.07,2130.80 2646.08,2129.72 2655.12,2128.50 2664.12,2127.29 2673.13,2126.07 2682.13,2124.85 2691.14,2123.64 2700.15,2122.42 2709.15,2121.21 2718.15,2119.99 2727.89,2118.75 2737.65,2117.51 2747.40,2116.28 2757.16,2115.04 2766.92,2113.80 2776.68,2112.56 2786.44,2111.32 2796.19,2110.09 2805.95,2108.85 2815.71,2107.61">
            <param key="origId" value="264308376"/>
        </lane>
    </edge>
    <edge id="26842749" from="294676939" to="59909485" priority="5" type="highway.unclassified" shape="1507.59,2077.20 1507.32,2067.94 1507.04,2058.67 1506.77,2049.41 1506.49,2040.15 1506.22,2030.88 1505.94,2021.62 1505.67,2012.36 1505.40,2003.09 1505.12,1993.83 1504.85,1984.57 1504.57,1975.30 1504.30,1966.04 1507.46,1961.91 1510.63,1957.78">
        <lane id="26842749_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="110.16" shape="1505.82,2071.51 1505.72,2067.99 1505.44,2058.72 1505.17,2049.46 1504.89,2040.20 1504.62,2030.93 1504.34,2021.67 1504.07,2012.41 1503.80,2003.14 1503.52,1993.88 1503.25,1984.62 1502.97,1975.35 1502.68,1965.52 1505.19,1962.25">
            <param key="origId" value="26842749"/>
        </lane>
    </edge>
    <edge id="308396219" from="cluster_1643085231_21432440_32500280_32500282" to="2038034122" priority="9" type="highway.primary" spreadType="center" shape="1673.32,2583.21 1674.62,2574.97 1680.17,2568.42 1685.72,2561.87 1691.27,2555.32 1696.68,2548.25 1702.10,2541.17 1707.51,2534.10 1711.90,2526.84 1716.29,2519.57 1720.68,2512.31 1724.21,2505.40 1727.75,2498.49 1731.28,2491.58 1734.38,2484.30 1737.47,2477.01 1739.97,2469.71 1742.47,2462.42 1744.75,2454.15 1747.03,2445.88 1749.31,2437.62 1751.59,2429.35 1753.27,2419.49 1754.96,2409.64 1756.64,2399.78 1757.09,2393.12 1757.53,2386.47 1757.98,2379.81 1758.41,2372.16 1758.84,2364.52 1758.66,2357.34 1758.47,2350.16 1757.94,2342.80 1757.40,2335.43 1756.87,2328.07 1755.93,2321.25 1754.99,2314.43 1753.45,2306.40 1751.90,2298.37 1750.36,2290.35 1748.81,2282.32 1747.27,2274.29">
        <lane id="308396219_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="322.97" shape="1671.74,2582.96 1673.11,2574.28 1678.95,2567.39 1684.50,2560.84 1690.02,2554.32 1695.41,2547.28 1700.83,2540.20 1706.19,2533.20 1710.53,2526.01 1714.92,2518.74 1719.28,2511.53 1722.79,2504.67 1726.33,2497.76 1729.83,2490.90 1732.91,2483.67 1735.97,2476.44 1738.46,2469.19 1740.94,2461.95 1743.21,2453.72 1745.49,2445.45 1747.77,2437.19 1750.03,2429.00 1751.69,2419.22 1753.38,2409.37 1755.05,2399.59 1755.49,2393.01 1755.93,2386.36 1756.38,2379.71 1756.81,2372.07 1757.24,2364.50 1757.06,2357.38 1756.87,2350.24 1756.34,2342.92 1755.80,2335.55 1755.28,2328.24 1754.34,2321.47 1753.41,2314.69 1751.88,2306.70 1750.33,2298.67 1748.79,2290.65 1747.33,2283.07">
            <param key="origId" value="308396219 151495011 151495012"/>
        </lane>
        <lane id="308396219_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="322.97" shape="1674.90,2583.46 1676.13,2575.66 1681.39,2569.45 1686.94,2562.90 1692.52,2556.32 1697.95,2549.22 1703.37,2542.14 1708.83,2535.00 1713.27,2527.67 1717.66,2520.40 1722.08,2513.09 1725.63,2506.13 1729.17,2499.22 1732.73,2492.26 1735.85,2484.93 1738.97,2477.58 1741.48,2470.23 1744.00,2462.89 1746.29,2454.58 1748.57,2446.31 1750.85,2438.05 1753.15,2429.70 1754.85,2419.76 1756.54,2409.91 1758.23,2399.97 1758.69,2393.23 1759.13,2386.58 1759.58,2379.91 1760.01,2372.25 1760.44,2364.54 1760.26,2357.30 1760.07,2350.08 1759.54,2342.68 1759.00,2335.31 1758.46,2327.90 1757.52,2321.03 1756.57,2314.17 1755.02,2306.10 1753.47,2298.07 1751.93,2290.05 1750.47,2282.47">
            <param key="origId" value="308396219 151495011 151495012"/>
        </lane>
    </edge>
    <edge id="360414561" from="gneJ1" to="2620251419" priority="9" type="highway.primary" spreadType="center" shape="1734.72,1330.57 1735.78,1339.16 1736.85,1347.76 1736.88,1355.16 1736.92,1362.57 1736.95,1369.97 1736.93,1379.91 1736.90,1389.85 1736.88,1399.79 1736.86,1409.73 1736.83,1419.67 1736.81,1429.62 1736.79,1439.55 1736.76,1449.50 1736.74,1459.44 1736.72,1469.38 1736.69,1479.32 1736.67,1489.26 1736.65,1499.20 1736.62,1509.14 1736.60,1519.08 1736.58,1529.02 1736.55,1538.96 1736.53,1548.90 1736.50,1558.84 1736.48,1568.78 1736.46,1578.73 1736.44,1588.67 1736.41,1598.61 1736.39,1608.55 1736.36,1618.49 1736.34,1628.43 1736.32,1638.37 1736.29,1648.31 1736.27,1658.25 1736.25,1668.19 1736.22,1678.13 1736.20,1688.07 1736.18,1698.02 1736.16,1707.96 1736.13,1717.90 1736.11,1727.84 1736.08,1737.78 1736.06,1747.72 1736.04,1757.66 1736.01,1767.60 1735.99,1777.54 1735.97,1787.48 1735.94,1797.42 1735.92,1807.36 1735.90,1817.30 1735.87,1827.24 1735.85,1837.18 1735.83,1847.13 1735.80,1857.07 1735.78,1867.01 1735.76,1876.95 1735.73,1886.89 1735.71,1896.83">
        <lane id="360414561_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="562.39" shape="1736.31,1330.37 1737.37,1338.96 1738.45,1347.66 1738.48,1355.15 1738.52,1362.56 1738.55,1369.97 1738.53,1379.91 1738.50,1389.85 1738.48,1399.79 1738.46,1409.73 1738.43,1419.67 1738.41,1429.62 1738.39,1439.55 1738.36,1449.50 1738.34,1459.44 1738.32,1469.38 1738.29,1479.32 1738.27,1489.26 1738.25,1499.20 1738.22,1509.14 1738.20,1519.08 1738.18,1529.02 1738.15,1538.96 1738.13,1548.90 1738.10,1558.84 1738.08,1568.78 1738.06,1578.73 1738.04,1588.67 1738.01,1598.61 1737.99,1608.55 1737.96,1618.49 1737.94,1628.43 1737.92,1638.37 1737.89,1648.31 1737.87,1658.25 1737.85,1668.19 1737.82,1678.13 1737.80,1688.07 1737.78,1698.02 1737.76,1707.96 1737.73,1717.90 1737.71,1727.84 1737.68,1737.78 1737.66,1747.72 1737.64,1757.66 1737.61,1767.60 1737.59,1777.54 1737.57,1787.48 1737.54,1797.42 1737.52,1807.36 1737.50,1817.30 1737.47,1827.24 1737.45,1837.18 1737.43,1847.13 1737.40,1857.07 1737.38,1867.01 1737.36,1876.95 1737.33,1886.89 1737.32,1892.83">
            <param key="origId" value="360414561"/>
        </lane>
        <lane id="360414561_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="562.39" shape="1733.13,1330.77 1734.19,1339.36 1735.25,1347.86 1735.28,1355.17 1735.32,1362.58 1735.35,1369.97 1735.33,1379.91 1735.30,1389.85 1735.28,1399.79 1735.26,1409.73 1735.23,1419.67 1735.21,1429.62 1735.19,1439.55 1735.16,1449.50 1735.14,1459.44 1735.12,1469.38 1735.09,1479.32 1735.07,1489.26 1735.05,1499.20 1735.02,1509.14 1735.00,1519.08 1734.98,1529.02 1734.95,1538.96 1734.93,1548.90 1734.90,1558.84 1734.88,1568.78 1734.86,1578.73 1734.84,1588.67 1734.81,1598.61 1734.79,1608.55 1734.76,1618.49 1734.74,1628.43 1734.72,1638.37 1734.69,1648.31 1734.67,1658.25 1734.65,1668.19 1734.62,1678.13 1734.60,1688.07 1734.58,1698.02 1734.56,1707.96 1734.53,1717.90 1734.51,1727.84 1734.48,1737.78 1734.46,1747.72 1734.44,1757.66 1734.41,1767.60 1734.39,1777.54 1734.37,1787.48 1734.34,1797.42 1734.32,1807.36 1734.30,1817.30 1734.27,1827.24 1734.25,1837.18 1734.23,1847.13 1734.20,1857.07 1734.18,1867.01 1734.16,1876.95 1734.13,1886.89 1734.12,1892.83">
            <param key="origId" value="360414561"/>
        </lane>
    </edge>
    <edge id="38234312" from="cluster_21432412_32500298" to="cluster_2348249220_2620251422_59909497_59909498" priority="9" type="highway.primary" spreadType="center" shape="1735.58,2190.18 1730.07,2190.91 1729.25,2183.11 1728.44,2175.31 1727.62,2167.51 1726.80,2159.71 1726.58,2150.17 1726.37,2140.63 1726.15,2131.09 1725.94,2121.55 1725.72,2112.02 1725.50,2102.48 1725.29,2092.94 1725.07,2083.40 1724.86,2073.86 1724.64,2064.32 1724.74,2055.34 1724.83,2046.35 1724.93,2037.37 1725.02,2028.38 1725.12,2019.40 1725.04,2010.28 1724.96,2001.15 1724.89,1992.03 1724.81,1982.90 1724.73,1973.78 1724.74,1966.74 1724.74,1959.69 1728.63,1953.85">
        <lane id="38234312_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="213.08" shape="1727.62,2182.92 1726.85,2175.48 1726.03,2167.68 1725.20,2159.81 1724.98,2150.21 1724.77,2140.67 1724.55,2131.13 1724.34,2121.59 1724.12,2112.06 1723.90,2102.52 1723.69,2092.98 1723.47,2083.44 1723.26,2073.90 1723.04,2064.33 1723.14,2055.32 1723.23,2046.33 1723.33,2037.35 1723.42,2028.36 1723.52,2019.40 1723.44,2010.29 1723.36,2001.16 1723.29,1992.04 1723.21,1982.91 1723.13,1973.79 1723.14,1966.74 1723.14,1966.27">
            <param key="origId" value="38234312 256366924"/>
        </lane>
        <lane id="38234312_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="19.44" length="213.08" shape="1730.27,2177.43 1730.03,2175.14 1729.21,2167.34 1728.40,2159.61 1728.18,2150.13 1727.97,2140.59 1727.75,2131.05 1727.54,2121.51 1727.32,2111.98 1727.10,2102.44 1726.89,2092.90 1726.67,2083.36 1726.46,2073.82 1726.24,2064.31 1726.34,2055.36 1726.43,2046.37 1726.53,2037.39 1726.62,2028.40 1726.72,2019.40 1726.64,2010.27 1726.56,2001.14 1726.49,1992.02 1726.41,1982.89 1726.33,1973.77 1726.34,1968.21">
            <param key="origId" value="38234312 256366924"/>
        </lane>
    </edge>
    <edge id="4054057" from="21432413" to="2314229789" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1669.95,2401.23 1674.15,2396.14 1682.06,2390.38 1689.97,2384.62 1697.88,2378.86 1705.78,2373.11 1713.69,2367.35 1721.60,2361.59 1729.70,2356.27 1737.80,2350.95 1745.90,2345.63 1754.00,2340.31 1762.10,2334.99 1770.20,2329.67 1778.30,2324.35 1786.40,2319.03 1794.91,2314.32 1803.41,2309.61 1811.92,2304.90 1819.23,2301.02 1826.54,2297.14 1833.84,2293.27 1841.15,2289.39 1841.90,2290.80">
        <lane id="4054057_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="133.27" acceleration="1" shape="1674.97,2389.60 1679.23,2386.50 1687.14,2380.74 1695.05,2374.98 1702.95,2369.23 1710.86,2363.47 1718.87,2357.64 1727.06,2352.26 1735.16,2346.94 1743.26,2341.62 1751.36,2336.30 1759.46,2330.98 1767.56,2325.66 1775.66,2320.34 1783.92,2314.92 1790.70,2311.16">
            <param key="origId" value="4054057"/>
        </lane>
        <lane id="4054057_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="133.27" shape="1677.51,2391.71 1681.12,2389.09 1689.03,2383.33 1696.94,2377.57 1704.84,2371.82 1712.75,2366.06 1720.69,2360.27 1728.82,2354.93 1736.92,2349.61 1745.02,2344.29 1753.12,2338.97 1761.22,2333.65 1769.32,2328.33 1777.42,2323.01 1785.57,2317.66 1789.47,2315.50">
            <param key="origId" value="4054057"/>
        </lane>
        <lane id="4054057_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="133.27" shape="1680.05,2393.82 1683.00,2391.67 1690.91,2385.91 1698.82,2380.15 1706.72,2374.40 1714.63,2368.64 1722.51,2362.91 1730.58,2357.61 1738.68,2352.29 1746.78,2346.97 1754.88,2341.65 1762.98,2336.33 1771.08,2331.01 1779.18,2325.69 1787.23,2320.40 1788.25,2319.84">
            <param key="origId" value="4054057"/>
        </lane>
        <lane id="4054057_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="133.27" shape="1682.59,2395.94 1684.89,2394.26 1692.80,2388.50 1700.71,2382.74 1708.61,2376.99 1716.52,2371.23 1724.33,2365.54 1732.34,2360.28 1740.44,2354.96 1748.54,2349.64 1756.64,2344.32 1764.74,2339.00 1772.84,2333.68 1780.94,2328.36 1786.96,2324.41">
            <param key="origId" value="4054057"/>
        </lane>
    </edge>
    <edge id="436150918" from="4340288398" to="294676939" priority="5" type="highway.unclassified" shape="1508.86,2099.40 1503.24,2098.21 1498.96,2094.38 1497.16,2088.93 1498.33,2083.31 1502.14,2079.02 1507.59,2077.20">
        <lane id="436150918_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="32.33" shape="1507.70,2100.79 1502.49,2099.69 1497.57,2095.29 1495.51,2089.02 1496.85,2082.57 1501.23,2077.64 1501.83,2077.44">
            <param key="origId" value="436150918"/>
        </lane>
    </edge>
    <edge id="8008670#0" from="gneJ2" to="59909485" name="Siemensstraße" priority="5" type="highway.unclassified" shape="1471.26,1339.87 1471.03,1344.96 1470.80,1350.06 1469.94,1358.76 1469.09,1367.46 1467.51,1376.45 1465.93,1385.43 1464.35,1394.42 1461.98,1403.86 1459.61,1413.30 1457.24,1422.74 1454.86,1432.19 1452.49,1441.63 1450.12,1451.07 1447.75,1460.51 1445.38,1469.96 1443.00,1479.40 1440.63,1488.84 1438.26,1498.28 1437.24,1505.89 1436.22,1513.50 1435.49,1521.40 1434.76,1529.30 1434.32,1536.60 1433.88,1543.91 1433.42,1550.64 1432.97,1557.36 1433.81,1566.59 1434.45,1573.67 1435.20,1581.15 1435.94,1588.63 1436.32,1591.15 1437.76,1600.47 1439.99,1609.96 1442.22,1619.45 1445.02,1628.67 1447.82,1637.89 1450.19,1644.23 1452.55,1650.58 1454.92,1656.92 1458.50,1666.10 1462.08,1675.27 1465.66,1684.45 1469.24,1693.62 1472.81,1702.80 1476.39,1711.98 1479.97,1721.15 1483.55,1730.33 1486.40,1738.68 1489.24,1747.03 1491.17,1755.86 1493.40,1764.93 1495.63,1774.00 1497.04,1782.30 1498.46,1790.60 1499.87,1798.90 1500.52,1805.75 1501.17,1812.61 1501.82,1819.46 1502.10,1829.20 1502.37,1838.93 1502.65,1848.67 1502.93,1858.40 1503.20,1868.14 1503.48,1877.88 1503.76,1887.61 1504.04,1897.35 1504.31,1907.08 1504.59,1916.82 1504.87,1926.56 1505.14,1936.29 1505.42,1946.03 1506.29,1948.98 1507.81,1953.67 1510.63,1957.78">
        <lane id="8008670#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="626.44" shape="1472.86,1339.94 1472.63,1345.03 1472.40,1350.17 1471.53,1358.92 1470.68,1367.68 1469.09,1376.73 1467.51,1385.71 1465.92,1394.75 1463.53,1404.25 1461.16,1413.69 1458.79,1423.13 1456.41,1432.58 1454.04,1442.02 1451.67,1451.46 1449.30,1460.90 1446.93,1470.35 1444.55,1479.79 1442.18,1489.23 1439.83,1498.58 1438.83,1506.10 1437.81,1513.68 1437.08,1521.55 1436.36,1529.42 1435.92,1536.70 1435.48,1544.01 1435.02,1550.75 1434.57,1557.34 1435.40,1566.45 1436.04,1573.52 1436.79,1580.99 1437.53,1588.43 1437.90,1590.91 1439.33,1600.16 1441.55,1609.59 1443.77,1619.03 1446.55,1628.21 1449.34,1637.38 1451.69,1643.67 1454.05,1650.02 1456.41,1656.35 1459.99,1665.52 1463.57,1674.69 1467.15,1683.87 1470.73,1693.04 1474.30,1702.22 1477.88,1711.40 1481.46,1720.57 1485.05,1729.78 1487.91,1738.16 1490.78,1746.60 1492.73,1755.50 1494.95,1764.55 1497.20,1773.67 1498.62,1782.03 1500.04,1790.33 1501.46,1798.69 1502.11,1805.60 1502.76,1812.46 1503.42,1819.36 1503.70,1829.15 1503.97,1838.88 1504.25,1848.62 1504.53,1858.35 1504.80,1868.09 1505.08,1877.83 1505.36,1887.56 1505.64,1897.30 1505.91,1907.03 1506.19,1916.77 1506.47,1926.51 1506.74,1936.24 1507.01,1945.78 1507.82,1948.51 1508.83,1951.62">
            <param key="origId" value="8008670"/>
        </lane>
    </edge>
    <edge id="8008671" from="294676939" to="4340288398" priority="5" type="highway.unclassified" shape="1507.59,2077.20 1513.27,2078.33 1517.61,2082.18 1519.43,2087.66 1518.24,2093.33 1514.37,2097.63 1508.86,2099.40">
        <lane id="8008671_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="32.49" shape="1513.50,2076.74 1514.01,2076.85 1518.99,2081.27 1521.08,2087.57 1519.72,2094.08 1515.27,2099.02 1510.16,2100.66">
            <param key="origId" value="8008671"/>
        </lane>
    </edge>

    <tlLogic id="GS_cluster_21432412_32500298" type="static" programID="0" offset="0">
        <phase duration="4"  state="yrrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrr"/>
        <phase duration="10000" state="GGGGGrrrr"/>
        <phase duration="4"  state="yyyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrr"/>
        <phase duration="10000" state="rrrrrGrrr"/>
        <phase duration="4"  state="rrrrryrrr"/>
        <phase duration="2"  state="rrrrrrrrr"/>
        <phase duration="10000" state="GrrrrrGGG"/>
    </tlLogic>

    <junction id="2038034122" type="priority" x="1747.27" y="2274.29" incLanes="308396219_0 308396219_1" intLanes=":2038034122_0_0 :2038034122_0_1 :2038034122_0_2" shape="1745.75,2283.37 1752.04,2282.17 1751.78,2279.68 1751.91,2277.72 1752.15,2276.08 1752.20,2274.52 1751.79,2272.80 1750.62,2270.69 1742.72,2276.16 1744.33,2278.60 1744.80,2279.53 1745.13,2280.51 1745.43,2281.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="21432413" type="priority" x="1675.10" y="2397.43" incLanes="24498409_0" intLanes=":21432413_0_0" shape="1683.85,2396.99 1673.70,2388.55 1671.30,2390.27 1670.43,2390.84 1669.53,2391.36 1668.42,2391.95 1666.91,2392.73 1664.60,2397.51 1668.46,2396.34 1671.67,2396.68 1674.52,2397.73 1677.31,2398.67 1680.32,2398.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="21432419" type="priority" x="1542.55" y="2335.72" incLanes="256366918_0 151495034_0" intLanes=":21432419_0_0 :21432419_1_0 :21432419_2_0" shape="1539.13,2340.52 1545.94,2340.13 1545.86,2337.19 1545.94,2336.16 1546.12,2335.14 1546.44,2333.92 1546.92,2332.30 1540.79,2330.46 1540.18,2332.54 1539.76,2334.10 1539.50,2335.41 1539.34,2336.73 1539.23,2338.35">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="2314229789" type="priority" x="1841.90" y="2290.80" incLanes="4054057_0 4054057_1 4054057_2 4054057_3" intLanes=":2314229789_0_0 :2314229789_0_1 :2314229789_0_2" shape="1803.59,2315.43 1799.28,2306.85 1796.38,2307.79 1795.27,2307.87 1794.16,2307.96 1792.90,2308.27 1791.31,2309.00 1786.29,2326.76 1789.93,2324.27 1792.56,2322.33 1794.72,2320.71 1796.92,2319.17 1799.70,2317.49">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2386430379" type="priority" x="1735.28" y="1973.74" incLanes="256366926#0_0 256366926#0_1" intLanes=":2386430379_0_0 :2386430379_0_1" shape="1732.08,1973.89 1738.48,1973.88 1738.48,1973.64 1732.08,1973.55">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2620251419" type="priority" x="1735.71" y="1896.83" incLanes="360414561_0 360414561_1" intLanes=":2620251419_0_0 :2620251419_0_1 :2620251419_0_2" shape="1738.92,1892.84 1732.52,1892.82 1732.10,1895.80 1731.32,1897.84 1731.02,1899.09 1730.90,1900.82 1740.50,1900.84 1740.09,1897.86 1739.33,1895.82 1739.03,1894.56">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2620251421" type="priority" x="1647.09" y="1953.35" incLanes="-256366931#0_0" intLanes=":2620251421_0_0 :2620251421_0_1" shape="1651.07,1956.55 1651.07,1950.15 1643.05,1950.21 1643.10,1953.41 1646.12,1954.20 1647.08,1954.96 1648.05,1955.72 1649.29,1956.32">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2620251424" type="priority" x="1736.83" y="2102.01" incLanes="256366926#1_0 256366926#1_1" intLanes=":2620251424_0_0 :2620251424_0_1 :2620251424_0_2" shape="1739.82,2096.02 1733.42,2096.25 1733.26,2097.62 1733.02,2098.22 1732.67,2098.77 1732.22,2099.27 1731.66,2099.71 1739.57,2108.99">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2620251425" type="priority" x="1644.32" y="2229.81" incLanes="-24498410#1_0 -256366919_0" intLanes=":2620251425_0_0 :2620251425_5_0 :2620251425_2_0 :2620251425_2_1 :2620251425_6_0" shape="1649.31,2230.19 1643.74,2222.37 1641.78,2224.78 1641.48,2225.97 1641.19,2227.19 1640.59,2228.45 1639.37,2229.78 1643.48,2234.69">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01100" foes="01100" cont="1"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="1"/>
    </junction>
    <junction id="294384759" type="dead_end" x="1725.19" y="1335.03" incLanes="256366927_0 256366927_1" intLanes="" shape="1721.99,1335.05 1728.39,1335.01"/>
    <junction id="294676939" type="priority" x="1507.59" y="2077.20" incLanes="-8008671_0 -26842749_0 436150918_0" intLanes=":294676939_0_0 :294676939_9_0 :294676939_10_0 :294676939_3_0 :294676939_4_0 :294676939_5_0 :294676939_6_0 :294676939_7_0 :294676939_11_0" shape="1512.40,2081.84 1513.84,2075.18 1512.09,2074.48 1511.47,2073.92 1511.02,2073.21 1510.74,2072.36 1510.62,2071.37 1504.22,2071.56 1503.94,2073.54 1503.54,2074.33 1502.97,2074.99 1502.22,2075.53 1501.30,2075.93 1503.52,2082.29 1506.34,2080.17 1507.81,2079.84 1509.31,2080.02 1510.84,2080.68">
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
    <junction id="3038886133" type="priority" x="1633.51" y="1953.55" incLanes="-256366931#1_0" intLanes=":3038886133_0_0" shape="1633.51,1953.55 1633.46,1950.35 1633.51,1953.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3038886134" type="priority" x="1579.35" y="1956.11" incLanes="-256366931#3_0" intLanes=":3038886134_0_0" shape="1579.35,1956.11 1579.15,1952.92 1579.35,1956.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3038886135" type="priority" x="1633.64" y="1960.06" incLanes="225981818#1_0" intLanes=":3038886135_0_0" shape="1633.80,1961.66 1633.78,1958.46 1633.48,1958.46 1633.50,1961.66">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3038886136" type="priority" x="1580.39" y="1962.56" incLanes="225981818#2_0" intLanes=":3038886136_0_0" shape="1580.50,1964.16 1580.28,1960.96 1580.49,1964.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="32500292" type="dead_end" x="1751.97" y="2464.91" incLanes="256366925_0 256366925_1" intLanes="" shape="1755.07,2465.70 1748.87,2464.12"/>
    <junction id="34160979" type="dead_end" x="1489.66" y="2532.33" incLanes="" intLanes="" shape="1490.96,2531.39 1488.36,2533.27"/>
    <junction id="4340288398" type="priority" x="1508.86" y="2099.40" incLanes="8008671_0 -436150918_0" intLanes=":4340288398_0_0 :4340288398_4_0 :4340288398_2_0 :4340288398_5_0" shape="1510.65,2102.19 1508.69,2096.09 1507.37,2102.35 1508.58,2102.57 1509.02,2102.59 1509.46,2102.53 1509.97,2102.40">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="59909485" type="priority" x="1510.63" y="1957.78" incLanes="225981818#3_0 8008670#0_0 26842749_0" intLanes=":59909485_0_0 :59909485_1_0 :59909485_9_0 :59909485_3_0 :59909485_10_0 :59909485_11_0 :59909485_6_0 :59909485_7_0 :59909485_8_0" shape="1514.48,1964.31 1516.35,1961.64 1515.65,1958.82 1516.30,1955.69 1513.49,1954.69 1512.38,1953.94 1511.46,1953.02 1510.74,1951.94 1510.21,1950.68 1504.69,1954.42 1505.20,1957.01 1505.16,1958.19 1504.94,1959.29 1504.52,1960.32 1503.92,1961.27 1509.00,1965.17 1510.45,1963.97 1511.32,1963.71 1512.28,1963.68 1513.33,1963.88">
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
    <junction id="cluster_1643085231_21432440_32500280_32500282" type="dead_end" x="1673.32" y="2583.21" incLanes="" intLanes="" shape="1676.48,2583.71 1670.16,2582.71"/>
    <junction id="cluster_21432412_32500298" type="traffic_light" x="1735.58" y="2190.18" incLanes="256366928#0_0 256366928#0_1 256366928#0_2 24498410#0_0 24498410#0_1 256366921#0_0 256366921#0_1 256366921#0_2" intLanes=":cluster_21432412_32500298_0_0 :cluster_21432412_32500298_0_1 :cluster_21432412_32500298_2_0 :cluster_21432412_32500298_3_0 :cluster_21432412_32500298_4_0 :cluster_21432412_32500298_5_0 :cluster_21432412_32500298_6_0 :cluster_21432412_32500298_6_1" shape="1740.96,2204.81 1744.84,2191.83 1743.55,2183.94 1732.90,2176.18 1731.59,2174.69 1721.30,2196.02 1723.55,2196.00 1724.42,2196.39 1725.10,2197.04 1725.61,2197.95 1725.95,2199.13 1737.22,2207.09">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="00000000" foes="11110000" cont="0"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000100" foes="00000100" cont="0"/>
        <request index="6" response="00000100" foes="00011100" cont="0"/>
        <request index="7" response="00000100" foes="00011100" cont="0"/>
    </junction>
    <junction id="cluster_2348249220_2620251422_59909497_59909498" type="priority" x="1730.19" y="1956.64" incLanes="256366923#0_0 256366923#0_1 256366923#0_2 256366930_0 256366930_1 38234312_0 38234312_1" intLanes=":cluster_2348249220_2620251422_59909497_59909498_0_0 :cluster_2348249220_2620251422_59909497_59909498_0_1 :cluster_2348249220_2620251422_59909497_59909498_2_0 :cluster_2348249220_2620251422_59909497_59909498_11_0 :cluster_2348249220_2620251422_59909497_59909498_4_0 :cluster_2348249220_2620251422_59909497_59909498_5_0 :cluster_2348249220_2620251422_59909497_59909498_6_0 :cluster_2348249220_2620251422_59909497_59909498_7_0 :cluster_2348249220_2620251422_59909497_59909498_8_0 :cluster_2348249220_2620251422_59909497_59909498_8_1 :cluster_2348249220_2620251422_59909497_59909498_12_0" shape="1732.16,1968.02 1738.65,1961.11 1739.11,1958.91 1739.52,1958.18 1739.93,1957.44 1740.25,1956.53 1740.38,1955.24 1730.80,1944.56 1728.17,1942.69 1721.77,1946.26 1721.01,1948.48 1720.05,1949.26 1718.72,1949.81 1717.01,1950.14 1714.92,1950.25 1717.54,1961.32 1719.76,1961.76 1720.54,1962.31 1721.10,1963.08 1721.43,1964.08 1721.54,1965.30 1727.94,1969.18">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="0"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="11100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00010000100" foes="00010000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00001000100" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="gneJ0" type="dead_end" x="2815.31" y="2104.44" incLanes="264308376_0 264308376_1 264308376_2" intLanes="" shape="2814.71,2099.68 2815.91,2109.20"/>
    <junction id="gneJ1" type="dead_end" x="1734.72" y="1330.57" incLanes="" intLanes="" shape="1731.54,1330.96 1737.90,1330.18"/>
    <junction id="gneJ2" type="dead_end" x="1471.26" y="1339.87" incLanes="-8008670#1_0" intLanes="" shape="1471.26,1339.87 1468.06,1339.73 1471.26,1339.87"/>

    <junction id=":2620251425_5_0" type="internal" x="1646.94" y="2228.93" incLanes=":2620251425_1_0 -256366919_0" intLanes=":2620251425_2_0 :2620251425_2_1"/>
    <junction id=":2620251425_6_0" type="internal" x="1641.83" y="2230.85" incLanes=":2620251425_4_0 -24498410#1_0" intLanes=":2620251425_0_0"/>
    <junction id=":294676939_9_0" type="internal" x="1511.45" y="2078.79" incLanes=":294676939_1_0 436150918_0" intLanes=":294676939_4_0 :294676939_5_0 :294676939_6_0 :294676939_7_0"/>
    <junction id=":294676939_10_0" type="internal" x="1511.73" y="2078.95" incLanes=":294676939_2_0 -26842749_0 436150918_0" intLanes=":294676939_3_0 :294676939_7_0"/>
    <junction id=":294676939_11_0" type="internal" x="1502.97" y="2077.73" incLanes=":294676939_8_0 -26842749_0 -8008671_0" intLanes=":294676939_0_0 :294676939_4_0"/>
    <junction id=":4340288398_4_0" type="internal" x="1508.77" y="2100.27" incLanes=":4340288398_1_0 -436150918_0" intLanes=":4340288398_2_0"/>
    <junction id=":4340288398_5_0" type="internal" x="1509.37" y="2098.69" incLanes=":4340288398_3_0 8008671_0" intLanes=":4340288398_0_0"/>
    <junction id=":59909485_9_0" type="internal" x="1513.35" y="1959.00" incLanes=":59909485_2_0 26842749_0 8008670#0_0" intLanes=":59909485_3_0 :59909485_7_0"/>
    <junction id=":59909485_10_0" type="internal" x="1509.71" y="1955.34" incLanes=":59909485_4_0 225981818#3_0" intLanes=":59909485_0_0 :59909485_1_0 :59909485_7_0 :59909485_8_0"/>
    <junction id=":59909485_11_0" type="internal" x="1508.76" y="1953.26" incLanes=":59909485_5_0 225981818#3_0 26842749_0" intLanes=":59909485_1_0 :59909485_6_0"/>
    <junction id=":cluster_2348249220_2620251422_59909497_59909498_11_0" type="internal" x="1728.54" y="1944.51" incLanes=":cluster_2348249220_2620251422_59909497_59909498_3_0 38234312_0 38234312_1" intLanes=":cluster_2348249220_2620251422_59909497_59909498_4_0 :cluster_2348249220_2620251422_59909497_59909498_8_0 :cluster_2348249220_2620251422_59909497_59909498_8_1"/>
    <junction id=":cluster_2348249220_2620251422_59909497_59909498_12_0" type="internal" x="1732.43" y="1966.64" incLanes=":cluster_2348249220_2620251422_59909497_59909498_10_0 256366923#0_0 256366923#0_1" intLanes=":cluster_2348249220_2620251422_59909497_59909498_0_0 :cluster_2348249220_2620251422_59909497_59909498_0_1 :cluster_2348249220_2620251422_59909497_59909498_5_0"/>

    <connection from="-24498410#1" to="256366918" fromLane="0" toLane="0" keepClear="0" via=":2620251425_0_0" dir="s" state="M"/>
    <connection from="-24498410#1" to="24498410#0" fromLane="0" toLane="1" via=":2620251425_1_0" dir="t" state="m"/>
    <connection from="-256366919" to="24498410#0" fromLane="0" toLane="0" keepClear="0" via=":2620251425_2_0" dir="s" state="M"/>
    <connection from="-256366919" to="24498410#0" fromLane="0" toLane="1" keepClear="0" via=":2620251425_2_1" dir="s" state="M"/>
    <connection from="-256366919" to="256366918" fromLane="0" toLane="0" via=":2620251425_4_0" dir="t" state="m"/>
    <connection from="-256366931#0" to="256366930" fromLane="0" toLane="0" via=":2620251421_0_0" dir="s" state="M"/>
    <connection from="-256366931#0" to="256366930" fromLane="0" toLane="1" via=":2620251421_0_1" dir="s" state="M"/>
    <connection from="-256366931#1" to="-256366931#0" fromLane="0" toLane="0" via=":3038886133_0_0" dir="s" state="M"/>
    <connection from="-256366931#3" to="-256366931#1" fromLane="0" toLane="0" via=":3038886134_0_0" dir="s" state="M"/>
    <connection from="-26842749" to="8008671" fromLane="0" toLane="0" via=":294676939_3_0" dir="r" state="m"/>
    <connection from="-26842749" to="-436150918" fromLane="0" toLane="0" via=":294676939_4_0" dir="l" state="m"/>
    <connection from="-26842749" to="26842749" fromLane="0" toLane="0" via=":294676939_5_0" dir="t" state="m"/>
    <connection from="-436150918" to="-8008671" fromLane="0" toLane="0" keepClear="0" via=":4340288398_2_0" dir="s" state="M"/>
    <connection from="-436150918" to="436150918" fromLane="0" toLane="0" via=":4340288398_3_0" dir="t" state="m"/>
    <connection from="-8008671" to="-436150918" fromLane="0" toLane="0" via=":294676939_0_0" dir="s" state="M"/>
    <connection from="-8008671" to="26842749" fromLane="0" toLane="0" via=":294676939_1_0" dir="l" state="m"/>
    <connection from="-8008671" to="8008671" fromLane="0" toLane="0" via=":294676939_2_0" dir="t" state="m"/>
    <connection from="151495034" to="-256366919" fromLane="0" toLane="0" via=":21432419_2_0" dir="r" state="M"/>
    <connection from="225981818#1" to="225981818#2" fromLane="0" toLane="0" via=":3038886135_0_0" dir="s" state="M"/>
    <connection from="225981818#2" to="225981818#3" fromLane="0" toLane="0" via=":3038886136_0_0" dir="s" state="M"/>
    <connection from="225981818#3" to="-26842749" fromLane="0" toLane="0" via=":59909485_0_0" dir="r" state="M"/>
    <connection from="225981818#3" to="-8008670#1" fromLane="0" toLane="0" via=":59909485_1_0" dir="s" state="M"/>
    <connection from="225981818#3" to="-256366931#3" fromLane="0" toLane="0" via=":59909485_2_0" dir="t" state="m"/>
    <connection from="24498409" to="4054057" fromLane="0" toLane="0" pass="1" via=":21432413_0_0" dir="r" state="M"/>
    <connection from="24498410#0" to="38234312" fromLane="0" toLane="0" via=":cluster_21432412_32500298_3_0" tl="GS_cluster_21432412_32500298" linkIndex="6" dir="l" state="o"/>
    <connection from="24498410#0" to="256366925" fromLane="1" toLane="1" via=":cluster_21432412_32500298_4_0" tl="GS_cluster_21432412_32500298" linkIndex="8" dir="s" state="o"/>
    <connection from="256366918" to="24498409" fromLane="0" toLane="0" via=":21432419_0_0" dir="r" state="M"/>
    <connection from="256366918" to="-256366919" fromLane="0" toLane="0" via=":21432419_1_0" dir="t" state="m"/>
    <connection from="256366921#0" to="-24498410#1" fromLane="0" toLane="0" via=":cluster_21432412_32500298_5_0" tl="GS_cluster_21432412_32500298" linkIndex="0" dir="r" state="o"/>
    <connection from="256366921#0" to="38234312" fromLane="1" toLane="0" via=":cluster_21432412_32500298_6_0" tl="GS_cluster_21432412_32500298" linkIndex="1" dir="r" state="o"/>
    <connection from="256366921#0" to="38234312" fromLane="2" toLane="1" via=":cluster_21432412_32500298_6_1" tl="GS_cluster_21432412_32500298" linkIndex="2" dir="r" state="o"/>
    <connection from="256366923#0" to="256366926#0" fromLane="0" toLane="0" via=":cluster_2348249220_2620251422_59909497_59909498_0_0" dir="r" state="M"/>
    <connection from="256366923#0" to="256366926#0" fromLane="1" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_0_1" dir="r" state="M"/>
    <connection from="256366923#0" to="225981818#1" fromLane="2" toLane="0" via=":cluster_2348249220_2620251422_59909497_59909498_2_0" dir="s" state="m"/>
    <connection from="256366923#0" to="256366927" fromLane="2" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_3_0" dir="l" state="m"/>
    <connection from="256366926#0" to="256366926#1" fromLane="0" toLane="0" via=":2386430379_0_0" dir="s" state="M"/>
    <connection from="256366926#0" to="256366926#1" fromLane="1" toLane="1" via=":2386430379_0_1" dir="s" state="M"/>
    <connection from="256366926#1" to="256366928#0" fromLane="0" toLane="0" via=":2620251424_0_0" dir="l" state="M"/>
    <connection from="256366926#1" to="256366928#0" fromLane="0" toLane="1" via=":2620251424_0_1" dir="l" state="M"/>
    <connection from="256366926#1" to="256366928#0" fromLane="1" toLane="2" via=":2620251424_0_2" dir="l" state="M"/>
    <connection from="256366928#0" to="256366925" fromLane="0" toLane="0" via=":cluster_21432412_32500298_0_0" tl="GS_cluster_21432412_32500298" linkIndex="3" dir="r" state="O"/>
    <connection from="256366928#0" to="256366925" fromLane="1" toLane="1" via=":cluster_21432412_32500298_0_1" tl="GS_cluster_21432412_32500298" linkIndex="4" dir="r" state="O"/>
    <connection from="256366928#0" to="-24498410#1" fromLane="2" toLane="0" via=":cluster_21432412_32500298_2_0" tl="GS_cluster_21432412_32500298" linkIndex="5" dir="s" state="O"/>
    <connection from="256366930" to="256366927" fromLane="0" toLane="0" via=":cluster_2348249220_2620251422_59909497_59909498_4_0" dir="r" state="m"/>
    <connection from="256366930" to="256366926#0" fromLane="1" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_5_0" dir="s" state="m"/>
    <connection from="256366930" to="225981818#1" fromLane="1" toLane="0" via=":cluster_2348249220_2620251422_59909497_59909498_6_0" dir="t" state="m"/>
    <connection from="26842749" to="-8008670#1" fromLane="0" toLane="0" via=":59909485_6_0" dir="r" state="m"/>
    <connection from="26842749" to="-256366931#3" fromLane="0" toLane="0" via=":59909485_7_0" dir="l" state="m"/>
    <connection from="26842749" to="-26842749" fromLane="0" toLane="0" via=":59909485_8_0" dir="t" state="m"/>
    <connection from="308396219" to="256366921#0" fromLane="0" toLane="0" via=":2038034122_0_0" dir="s" state="M"/>
    <connection from="308396219" to="256366921#0" fromLane="0" toLane="1" via=":2038034122_0_1" dir="s" state="M"/>
    <connection from="308396219" to="256366921#0" fromLane="1" toLane="2" via=":2038034122_0_2" dir="s" state="M"/>
    <connection from="360414561" to="256366923#0" fromLane="0" toLane="0" via=":2620251419_0_0" dir="s" state="M"/>
    <connection from="360414561" to="256366923#0" fromLane="0" toLane="1" via=":2620251419_0_1" dir="s" state="M"/>
    <connection from="360414561" to="256366923#0" fromLane="1" toLane="2" via=":2620251419_0_2" dir="s" state="M"/>
    <connection from="38234312" to="225981818#1" fromLane="0" toLane="0" via=":cluster_2348249220_2620251422_59909497_59909498_7_0" dir="r" state="M"/>
    <connection from="38234312" to="256366927" fromLane="0" toLane="0" via=":cluster_2348249220_2620251422_59909497_59909498_8_0" dir="R" state="M"/>
    <connection from="38234312" to="256366927" fromLane="1" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_8_1" dir="R" state="M"/>
    <connection from="38234312" to="256366926#0" fromLane="1" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_10_0" dir="l" state="m"/>
    <connection from="4054057" to="264308376" fromLane="1" toLane="0" via=":2314229789_0_0" dir="r" state="M"/>
    <connection from="4054057" to="264308376" fromLane="2" toLane="1" via=":2314229789_0_1" dir="r" state="M"/>
    <connection from="4054057" to="264308376" fromLane="3" toLane="2" via=":2314229789_0_2" dir="r" state="M"/>
    <connection from="436150918" to="26842749" fromLane="0" toLane="0" via=":294676939_6_0" dir="r" state="M"/>
    <connection from="436150918" to="8008671" fromLane="0" toLane="0" via=":294676939_7_0" dir="s" state="M"/>
    <connection from="436150918" to="-436150918" fromLane="0" toLane="0" via=":294676939_8_0" dir="t" state="m"/>
    <connection from="8008670#0" to="-256366931#3" fromLane="0" toLane="0" via=":59909485_3_0" dir="s" state="M"/>
    <connection from="8008670#0" to="-26842749" fromLane="0" toLane="0" via=":59909485_4_0" dir="l" state="m"/>
    <connection from="8008670#0" to="-8008670#1" fromLane="0" toLane="0" via=":59909485_5_0" dir="t" state="m"/>
    <connection from="8008671" to="436150918" fromLane="0" toLane="0" keepClear="0" via=":4340288398_0_0" dir="s" state="M"/>
    <connection from="8008671" to="-8008671" fromLane="0" toLane="0" via=":4340288398_1_0" dir="t" state="m"/>

    <connection from=":2038034122_0" to="256366921#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2038034122_0" to="256366921#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2038034122_0" to="256366921#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":21432413_0" to="4054057" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21432419_0" to="24498409" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21432419_1" to="-256366919" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":21432419_2" to="-256366919" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2314229789_0" to="264308376" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2314229789_0" to="264308376" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":2314229789_0" to="264308376" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":2386430379_0" to="256366926#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2386430379_0" to="256366926#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2620251419_0" to="256366923#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2620251419_0" to="256366923#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2620251419_0" to="256366923#0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2620251421_0" to="256366930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2620251421_0" to="256366930" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2620251424_0" to="256366928#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2620251424_0" to="256366928#0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":2620251424_0" to="256366928#0" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":2620251425_0" to="256366918" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2620251425_1" to="24498410#0" fromLane="0" toLane="1" via=":2620251425_5_0" dir="t" state="m"/>
    <connection from=":2620251425_5" to="24498410#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2620251425_2" to="24498410#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2620251425_2" to="24498410#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2620251425_4" to="256366918" fromLane="0" toLane="0" via=":2620251425_6_0" dir="t" state="m"/>
    <connection from=":2620251425_6" to="256366918" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294676939_0" to="-436150918" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294676939_1" to="26842749" fromLane="0" toLane="0" via=":294676939_9_0" dir="l" state="m"/>
    <connection from=":294676939_9" to="26842749" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294676939_2" to="8008671" fromLane="0" toLane="0" via=":294676939_10_0" dir="t" state="m"/>
    <connection from=":294676939_10" to="8008671" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294676939_3" to="8008671" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":294676939_4" to="-436150918" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294676939_5" to="26842749" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294676939_6" to="26842749" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":294676939_7" to="8008671" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294676939_8" to="-436150918" fromLane="0" toLane="0" via=":294676939_11_0" dir="t" state="m"/>
    <connection from=":294676939_11" to="-436150918" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3038886133_0" to="-256366931#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3038886134_0" to="-256366931#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3038886135_0" to="225981818#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3038886136_0" to="225981818#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4340288398_0" to="436150918" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4340288398_1" to="-8008671" fromLane="0" toLane="0" via=":4340288398_4_0" dir="t" state="m"/>
    <connection from=":4340288398_4" to="-8008671" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4340288398_2" to="-8008671" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4340288398_3" to="436150918" fromLane="0" toLane="0" via=":4340288398_5_0" dir="t" state="m"/>
    <connection from=":4340288398_5" to="436150918" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":59909485_0" to="-26842749" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":59909485_1" to="-8008670#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59909485_2" to="-256366931#3" fromLane="0" toLane="0" via=":59909485_9_0" dir="t" state="m"/>
    <connection from=":59909485_9" to="-256366931#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":59909485_3" to="-256366931#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59909485_4" to="-26842749" fromLane="0" toLane="0" via=":59909485_10_0" dir="l" state="m"/>
    <connection from=":59909485_10" to="-26842749" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":59909485_5" to="-8008670#1" fromLane="0" toLane="0" via=":59909485_11_0" dir="t" state="m"/>
    <connection from=":59909485_11" to="-8008670#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":59909485_6" to="-8008670#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":59909485_7" to="-256366931#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":59909485_8" to="-26842749" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_21432412_32500298_0" to="256366925" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_21432412_32500298_0" to="256366925" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_21432412_32500298_2" to="-24498410#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_21432412_32500298_3" to="38234312" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_21432412_32500298_4" to="256366925" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_21432412_32500298_5" to="-24498410#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_21432412_32500298_6" to="38234312" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_21432412_32500298_6" to="38234312" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_0" to="256366926#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_0" to="256366926#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_2" to="225981818#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_3" to="256366927" fromLane="0" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_11_0" dir="l" state="m"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_11" to="256366927" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_4" to="256366927" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_5" to="256366926#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_6" to="225981818#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_7" to="225981818#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_8" to="256366927" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_8" to="256366927" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_10" to="256366926#0" fromLane="0" toLane="1" via=":cluster_2348249220_2620251422_59909497_59909498_12_0" dir="l" state="m"/>
    <connection from=":cluster_2348249220_2620251422_59909497_59909498_12" to="256366926#0" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
