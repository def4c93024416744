<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 11:02:36 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="5"/>
        <grid.length value="120"/>
        <grid.attach-length value="60"/>
    </grid_network>

    <output>
        <output-file value="urban.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A0,A1,A2,A3,A4,B0,B1,B2,B3,B4,C0,C1,C2,C3,C4,D0,D1,D2,D3,D4,E0,E1,E2,E3,E4"/>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,600.00" origBoundary="0.00,0.00,600.00,600.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="55.20,70.40 54.85,67.95 53.80,66.20 52.05,65.15 49.60,64.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="55.20,70.40 55.20,49.60"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="58.40,70.40 58.40,49.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="58.40,70.40 59.11,65.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="59.11,65.44 59.15,65.15 61.40,61.40 65.15,59.15 70.40,58.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="70.40,64.80 67.95,65.15 66.20,66.20 65.15,67.95 64.80,70.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="70.40,64.80 49.60,64.80"/>
        <lane id=":A0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="70.40,61.60 49.60,61.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="70.40,61.60 65.44,60.89"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="65.44,60.89 65.15,60.85 61.40,58.60 59.15,54.85 58.40,49.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="64.80,49.60 65.15,52.05 66.20,53.80 67.95,54.85 70.40,55.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="64.80,49.60 64.80,70.40"/>
        <lane id=":A0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="61.60,49.60 61.60,70.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="61.60,49.60 60.89,54.56"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="60.89,54.56 60.85,54.85 58.60,58.60 54.85,60.85 49.60,61.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="49.60,55.20 52.05,54.85 53.80,53.80 54.85,52.05 55.20,49.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="49.60,55.20 70.40,55.20"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="49.60,58.40 70.40,58.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="49.60,58.40 54.56,59.11"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="54.56,59.11 54.85,59.15 58.60,61.40 60.85,65.15 61.60,70.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="55.20,190.40 54.85,187.95 53.80,186.20 52.05,185.15 49.60,184.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="55.20,190.40 55.20,169.60"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="58.40,190.40 58.40,169.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="58.40,190.40 59.11,185.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="59.11,185.44 59.15,185.15 61.40,181.40 65.15,179.15 70.40,178.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="70.40,184.80 67.95,185.15 66.20,186.20 65.15,187.95 64.80,190.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="70.40,184.80 49.60,184.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="70.40,181.60 49.60,181.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="70.40,181.60 65.44,180.89"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="65.44,180.89 65.15,180.85 61.40,178.60 59.15,174.85 58.40,169.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="64.80,169.60 65.15,172.05 66.20,173.80 67.95,174.85 70.40,175.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="64.80,169.60 64.80,190.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="61.60,169.60 61.60,190.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="61.60,169.60 60.89,174.56"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="60.89,174.56 60.85,174.85 58.60,178.60 54.85,180.85 49.60,181.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="49.60,175.20 52.05,174.85 53.80,173.80 54.85,172.05 55.20,169.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="49.60,175.20 70.40,175.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="49.60,178.40 70.40,178.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="49.60,178.40 54.56,179.11"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="54.56,179.11 54.85,179.15 58.60,181.40 60.85,185.15 61.60,190.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="55.20,310.40 54.85,307.95 53.80,306.20 52.05,305.15 49.60,304.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="55.20,310.40 55.20,289.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="58.40,310.40 58.40,289.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="58.40,310.40 59.11,305.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="59.11,305.44 59.15,305.15 61.40,301.40 65.15,299.15 70.40,298.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="70.40,304.80 67.95,305.15 66.20,306.20 65.15,307.95 64.80,310.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="70.40,304.80 49.60,304.80"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="70.40,301.60 49.60,301.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="70.40,301.60 65.44,300.89"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="65.44,300.89 65.15,300.85 61.40,298.60 59.15,294.85 58.40,289.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="64.80,289.60 65.15,292.05 66.20,293.80 67.95,294.85 70.40,295.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="64.80,289.60 64.80,310.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="61.60,289.60 61.60,310.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="61.60,289.60 60.89,294.56"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="60.89,294.56 60.85,294.85 58.60,298.60 54.85,300.85 49.60,301.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="49.60,295.20 52.05,294.85 53.80,293.80 54.85,292.05 55.20,289.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="49.60,295.20 70.40,295.20"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="49.60,298.40 70.40,298.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="49.60,298.40 54.56,299.11"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="54.56,299.11 54.85,299.15 58.60,301.40 60.85,305.15 61.60,310.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="55.20,430.40 54.85,427.95 53.80,426.20 52.05,425.15 49.60,424.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="55.20,430.40 55.20,409.60"/>
        <lane id=":A3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="58.40,430.40 58.40,409.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="58.40,430.40 59.11,425.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="59.11,425.44 59.15,425.15 61.40,421.40 65.15,419.15 70.40,418.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="70.40,424.80 67.95,425.15 66.20,426.20 65.15,427.95 64.80,430.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="70.40,424.80 49.60,424.80"/>
        <lane id=":A3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="70.40,421.60 49.60,421.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="70.40,421.60 65.44,420.89"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="65.44,420.89 65.15,420.85 61.40,418.60 59.15,414.85 58.40,409.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="64.80,409.60 65.15,412.05 66.20,413.80 67.95,414.85 70.40,415.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="64.80,409.60 64.80,430.40"/>
        <lane id=":A3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="61.60,409.60 61.60,430.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="61.60,409.60 60.89,414.56"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="60.89,414.56 60.85,414.85 58.60,418.60 54.85,420.85 49.60,421.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="49.60,415.20 52.05,414.85 53.80,413.80 54.85,412.05 55.20,409.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="49.60,415.20 70.40,415.20"/>
        <lane id=":A3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="49.60,418.40 70.40,418.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="49.60,418.40 54.56,419.11"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="54.56,419.11 54.85,419.15 58.60,421.40 60.85,425.15 61.60,430.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="55.20,550.40 54.85,547.95 53.80,546.20 52.05,545.15 49.60,544.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="55.20,550.40 55.20,529.60"/>
        <lane id=":A4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="58.40,550.40 58.40,529.60"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="58.40,550.40 59.11,545.44"/>
    </edge>
    <edge id=":A4_16" function="internal">
        <lane id=":A4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="59.11,545.44 59.15,545.15 61.40,541.40 65.15,539.15 70.40,538.40"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="70.40,544.80 67.95,545.15 66.20,546.20 65.15,547.95 64.80,550.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="70.40,544.80 49.60,544.80"/>
        <lane id=":A4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="70.40,541.60 49.60,541.60"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="70.40,541.60 65.44,540.89"/>
    </edge>
    <edge id=":A4_17" function="internal">
        <lane id=":A4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="65.44,540.89 65.15,540.85 61.40,538.60 59.15,534.85 58.40,529.60"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="64.80,529.60 65.15,532.05 66.20,533.80 67.95,534.85 70.40,535.20"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="64.80,529.60 64.80,550.40"/>
        <lane id=":A4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="61.60,529.60 61.60,550.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="61.60,529.60 60.89,534.56"/>
    </edge>
    <edge id=":A4_18" function="internal">
        <lane id=":A4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="60.89,534.56 60.85,534.85 58.60,538.60 54.85,540.85 49.60,541.60"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="49.60,535.20 52.05,534.85 53.80,533.80 54.85,532.05 55.20,529.60"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="49.60,535.20 70.40,535.20"/>
        <lane id=":A4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="49.60,538.40 70.40,538.40"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="49.60,538.40 54.56,539.11"/>
    </edge>
    <edge id=":A4_19" function="internal">
        <lane id=":A4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="54.56,539.11 54.85,539.15 58.60,541.40 60.85,545.15 61.60,550.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="175.20,70.40 174.85,67.95 173.80,66.20 172.05,65.15 169.60,64.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="175.20,70.40 175.20,49.60"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="178.40,70.40 178.40,49.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="178.40,70.40 179.11,65.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="179.11,65.44 179.15,65.15 181.40,61.40 185.15,59.15 190.40,58.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="190.40,64.80 187.95,65.15 186.20,66.20 185.15,67.95 184.80,70.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="190.40,64.80 169.60,64.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="190.40,61.60 169.60,61.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="190.40,61.60 185.44,60.89"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="185.44,60.89 185.15,60.85 181.40,58.60 179.15,54.85 178.40,49.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="184.80,49.60 185.15,52.05 186.20,53.80 187.95,54.85 190.40,55.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="184.80,49.60 184.80,70.40"/>
        <lane id=":B0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="181.60,49.60 181.60,70.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="181.60,49.60 180.89,54.56"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="180.89,54.56 180.85,54.85 178.60,58.60 174.85,60.85 169.60,61.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="169.60,55.20 172.05,54.85 173.80,53.80 174.85,52.05 175.20,49.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="169.60,55.20 190.40,55.20"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="169.60,58.40 190.40,58.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="169.60,58.40 174.56,59.11"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="174.56,59.11 174.85,59.15 178.60,61.40 180.85,65.15 181.60,70.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="175.20,190.40 174.85,187.95 173.80,186.20 172.05,185.15 169.60,184.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="175.20,190.40 175.20,169.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="178.40,190.40 178.40,169.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="178.40,190.40 179.11,185.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="179.11,185.44 179.15,185.15 181.40,181.40 185.15,179.15 190.40,178.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="190.40,184.80 187.95,185.15 186.20,186.20 185.15,187.95 184.80,190.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="190.40,184.80 169.60,184.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="190.40,181.60 169.60,181.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="190.40,181.60 185.44,180.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="185.44,180.89 185.15,180.85 181.40,178.60 179.15,174.85 178.40,169.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="184.80,169.60 185.15,172.05 186.20,173.80 187.95,174.85 190.40,175.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="184.80,169.60 184.80,190.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="181.60,169.60 181.60,190.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="181.60,169.60 180.89,174.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="180.89,174.56 180.85,174.85 178.60,178.60 174.85,180.85 169.60,181.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="169.60,175.20 172.05,174.85 173.80,173.80 174.85,172.05 175.20,169.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="169.60,175.20 190.40,175.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="169.60,178.40 190.40,178.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="169.60,178.40 174.56,179.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="174.56,179.11 174.85,179.15 178.60,181.40 180.85,185.15 181.60,190.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="175.20,310.40 174.85,307.95 173.80,306.20 172.05,305.15 169.60,304.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="175.20,310.40 175.20,289.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="178.40,310.40 178.40,289.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="178.40,310.40 179.11,305.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="179.11,305.44 179.15,305.15 181.40,301.40 185.15,299.15 190.40,298.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="190.40,304.80 187.95,305.15 186.20,306.20 185.15,307.95 184.80,310.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="190.40,304.80 169.60,304.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="190.40,301.60 169.60,301.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="190.40,301.60 185.44,300.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="185.44,300.89 185.15,300.85 181.40,298.60 179.15,294.85 178.40,289.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="184.80,289.60 185.15,292.05 186.20,293.80 187.95,294.85 190.40,295.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="184.80,289.60 184.80,310.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="181.60,289.60 181.60,310.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="181.60,289.60 180.89,294.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="180.89,294.56 180.85,294.85 178.60,298.60 174.85,300.85 169.60,301.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="169.60,295.20 172.05,294.85 173.80,293.80 174.85,292.05 175.20,289.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="169.60,295.20 190.40,295.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="169.60,298.40 190.40,298.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="169.60,298.40 174.56,299.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="174.56,299.11 174.85,299.15 178.60,301.40 180.85,305.15 181.60,310.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="175.20,430.40 174.85,427.95 173.80,426.20 172.05,425.15 169.60,424.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="175.20,430.40 175.20,409.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="178.40,430.40 178.40,409.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="178.40,430.40 179.11,425.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="179.11,425.44 179.15,425.15 181.40,421.40 185.15,419.15 190.40,418.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="190.40,424.80 187.95,425.15 186.20,426.20 185.15,427.95 184.80,430.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="190.40,424.80 169.60,424.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="190.40,421.60 169.60,421.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="190.40,421.60 185.44,420.89"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="185.44,420.89 185.15,420.85 181.40,418.60 179.15,414.85 178.40,409.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="184.80,409.60 185.15,412.05 186.20,413.80 187.95,414.85 190.40,415.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="184.80,409.60 184.80,430.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="181.60,409.60 181.60,430.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="181.60,409.60 180.89,414.56"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="180.89,414.56 180.85,414.85 178.60,418.60 174.85,420.85 169.60,421.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="169.60,415.20 172.05,414.85 173.80,413.80 174.85,412.05 175.20,409.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="169.60,415.20 190.40,415.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="169.60,418.40 190.40,418.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="169.60,418.40 174.56,419.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="174.56,419.11 174.85,419.15 178.60,421.40 180.85,425.15 181.60,430.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="175.20,550.40 174.85,547.95 173.80,546.20 172.05,545.15 169.60,544.80"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="175.20,550.40 175.20,529.60"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="178.40,550.40 178.40,529.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="178.40,550.40 179.11,545.44"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="179.11,545.44 179.15,545.15 181.40,541.40 185.15,539.15 190.40,538.40"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="190.40,544.80 187.95,545.15 186.20,546.20 185.15,547.95 184.80,550.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="190.40,544.80 169.60,544.80"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="190.40,541.60 169.60,541.60"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="190.40,541.60 185.44,540.89"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="185.44,540.89 185.15,540.85 181.40,538.60 179.15,534.85 178.40,529.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="184.80,529.60 185.15,532.05 186.20,533.80 187.95,534.85 190.40,535.20"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="184.80,529.60 184.80,550.40"/>
        <lane id=":B4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="181.60,529.60 181.60,550.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="181.60,529.60 180.89,534.56"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="180.89,534.56 180.85,534.85 178.60,538.60 174.85,540.85 169.60,541.60"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="169.60,535.20 172.05,534.85 173.80,533.80 174.85,532.05 175.20,529.60"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="169.60,535.20 190.40,535.20"/>
        <lane id=":B4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="169.60,538.40 190.40,538.40"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="169.60,538.40 174.56,539.11"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="174.56,539.11 174.85,539.15 178.60,541.40 180.85,545.15 181.60,550.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,70.40 294.85,67.95 293.80,66.20 292.05,65.15 289.60,64.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,70.40 295.20,49.60"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,70.40 298.40,49.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,70.40 299.11,65.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,65.44 299.15,65.15 301.40,61.40 305.15,59.15 310.40,58.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,64.80 307.95,65.15 306.20,66.20 305.15,67.95 304.80,70.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,64.80 289.60,64.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,61.60 289.60,61.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,61.60 305.44,60.89"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,60.89 305.15,60.85 301.40,58.60 299.15,54.85 298.40,49.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,49.60 305.15,52.05 306.20,53.80 307.95,54.85 310.40,55.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,49.60 304.80,70.40"/>
        <lane id=":C0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,49.60 301.60,70.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,49.60 300.89,54.56"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,54.56 300.85,54.85 298.60,58.60 294.85,60.85 289.60,61.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,55.20 292.05,54.85 293.80,53.80 294.85,52.05 295.20,49.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,55.20 310.40,55.20"/>
        <lane id=":C0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,58.40 310.40,58.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,58.40 294.56,59.11"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,59.11 294.85,59.15 298.60,61.40 300.85,65.15 301.60,70.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,190.40 294.85,187.95 293.80,186.20 292.05,185.15 289.60,184.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,190.40 295.20,169.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,190.40 298.40,169.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,190.40 299.11,185.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,185.44 299.15,185.15 301.40,181.40 305.15,179.15 310.40,178.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,184.80 307.95,185.15 306.20,186.20 305.15,187.95 304.80,190.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,184.80 289.60,184.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,181.60 289.60,181.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,181.60 305.44,180.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,180.89 305.15,180.85 301.40,178.60 299.15,174.85 298.40,169.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,169.60 305.15,172.05 306.20,173.80 307.95,174.85 310.40,175.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,169.60 304.80,190.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,169.60 301.60,190.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,169.60 300.89,174.56"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,174.56 300.85,174.85 298.60,178.60 294.85,180.85 289.60,181.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,175.20 292.05,174.85 293.80,173.80 294.85,172.05 295.20,169.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,175.20 310.40,175.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,178.40 310.40,178.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,178.40 294.56,179.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,179.11 294.85,179.15 298.60,181.40 300.85,185.15 301.60,190.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,310.40 294.85,307.95 293.80,306.20 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,310.40 295.20,289.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,310.40 299.11,305.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,305.44 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,304.80 307.95,305.15 306.20,306.20 305.15,307.95 304.80,310.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,304.80 289.60,304.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,301.60 305.44,300.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,300.89 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,289.60 305.15,292.05 306.20,293.80 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,289.60 304.80,310.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,289.60 300.89,294.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,294.56 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,295.20 292.05,294.85 293.80,293.80 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,298.40 294.56,299.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,299.11 294.85,299.15 298.60,301.40 300.85,305.15 301.60,310.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,430.40 294.85,427.95 293.80,426.20 292.05,425.15 289.60,424.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,430.40 295.20,409.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,430.40 298.40,409.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,430.40 299.11,425.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,425.44 299.15,425.15 301.40,421.40 305.15,419.15 310.40,418.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,424.80 307.95,425.15 306.20,426.20 305.15,427.95 304.80,430.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,424.80 289.60,424.80"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,421.60 289.60,421.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,421.60 305.44,420.89"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,420.89 305.15,420.85 301.40,418.60 299.15,414.85 298.40,409.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,409.60 305.15,412.05 306.20,413.80 307.95,414.85 310.40,415.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,409.60 304.80,430.40"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,409.60 301.60,430.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,409.60 300.89,414.56"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,414.56 300.85,414.85 298.60,418.60 294.85,420.85 289.60,421.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,415.20 292.05,414.85 293.80,413.80 294.85,412.05 295.20,409.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,415.20 310.40,415.20"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,418.40 310.40,418.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,418.40 294.56,419.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,419.11 294.85,419.15 298.60,421.40 300.85,425.15 301.60,430.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,550.40 294.85,547.95 293.80,546.20 292.05,545.15 289.60,544.80"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,550.40 295.20,529.60"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,550.40 298.40,529.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,550.40 299.11,545.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,545.44 299.15,545.15 301.40,541.40 305.15,539.15 310.40,538.40"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,544.80 307.95,545.15 306.20,546.20 305.15,547.95 304.80,550.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,544.80 289.60,544.80"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,541.60 289.60,541.60"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,541.60 305.44,540.89"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,540.89 305.15,540.85 301.40,538.60 299.15,534.85 298.40,529.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,529.60 305.15,532.05 306.20,533.80 307.95,534.85 310.40,535.20"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,529.60 304.80,550.40"/>
        <lane id=":C4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,529.60 301.60,550.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,529.60 300.89,534.56"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,534.56 300.85,534.85 298.60,538.60 294.85,540.85 289.60,541.60"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,535.20 292.05,534.85 293.80,533.80 294.85,532.05 295.20,529.60"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,535.20 310.40,535.20"/>
        <lane id=":C4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,538.40 310.40,538.40"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,538.40 294.56,539.11"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,539.11 294.85,539.15 298.60,541.40 300.85,545.15 301.60,550.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="415.20,70.40 414.85,67.95 413.80,66.20 412.05,65.15 409.60,64.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="415.20,70.40 415.20,49.60"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="418.40,70.40 418.40,49.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="418.40,70.40 419.11,65.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="419.11,65.44 419.15,65.15 421.40,61.40 425.15,59.15 430.40,58.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="430.40,64.80 427.95,65.15 426.20,66.20 425.15,67.95 424.80,70.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="430.40,64.80 409.60,64.80"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="430.40,61.60 409.60,61.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="430.40,61.60 425.44,60.89"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="425.44,60.89 425.15,60.85 421.40,58.60 419.15,54.85 418.40,49.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="424.80,49.60 425.15,52.05 426.20,53.80 427.95,54.85 430.40,55.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="424.80,49.60 424.80,70.40"/>
        <lane id=":D0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="421.60,49.60 421.60,70.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="421.60,49.60 420.89,54.56"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="420.89,54.56 420.85,54.85 418.60,58.60 414.85,60.85 409.60,61.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="409.60,55.20 412.05,54.85 413.80,53.80 414.85,52.05 415.20,49.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="409.60,55.20 430.40,55.20"/>
        <lane id=":D0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="409.60,58.40 430.40,58.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="409.60,58.40 414.56,59.11"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="414.56,59.11 414.85,59.15 418.60,61.40 420.85,65.15 421.60,70.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="415.20,190.40 414.85,187.95 413.80,186.20 412.05,185.15 409.60,184.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="415.20,190.40 415.20,169.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="418.40,190.40 418.40,169.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="418.40,190.40 419.11,185.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="419.11,185.44 419.15,185.15 421.40,181.40 425.15,179.15 430.40,178.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="430.40,184.80 427.95,185.15 426.20,186.20 425.15,187.95 424.80,190.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="430.40,184.80 409.60,184.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="430.40,181.60 409.60,181.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="430.40,181.60 425.44,180.89"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="425.44,180.89 425.15,180.85 421.40,178.60 419.15,174.85 418.40,169.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="424.80,169.60 425.15,172.05 426.20,173.80 427.95,174.85 430.40,175.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="424.80,169.60 424.80,190.40"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="421.60,169.60 421.60,190.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="421.60,169.60 420.89,174.56"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="420.89,174.56 420.85,174.85 418.60,178.60 414.85,180.85 409.60,181.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="409.60,175.20 412.05,174.85 413.80,173.80 414.85,172.05 415.20,169.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="409.60,175.20 430.40,175.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="409.60,178.40 430.40,178.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="409.60,178.40 414.56,179.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="414.56,179.11 414.85,179.15 418.60,181.40 420.85,185.15 421.60,190.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="415.20,310.40 414.85,307.95 413.80,306.20 412.05,305.15 409.60,304.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="415.20,310.40 415.20,289.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="418.40,310.40 418.40,289.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="418.40,310.40 419.11,305.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="419.11,305.44 419.15,305.15 421.40,301.40 425.15,299.15 430.40,298.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="430.40,304.80 427.95,305.15 426.20,306.20 425.15,307.95 424.80,310.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="430.40,304.80 409.60,304.80"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="430.40,301.60 409.60,301.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="430.40,301.60 425.44,300.89"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="425.44,300.89 425.15,300.85 421.40,298.60 419.15,294.85 418.40,289.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="424.80,289.60 425.15,292.05 426.20,293.80 427.95,294.85 430.40,295.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="424.80,289.60 424.80,310.40"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="421.60,289.60 421.60,310.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="421.60,289.60 420.89,294.56"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="420.89,294.56 420.85,294.85 418.60,298.60 414.85,300.85 409.60,301.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="409.60,295.20 412.05,294.85 413.80,293.80 414.85,292.05 415.20,289.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="409.60,295.20 430.40,295.20"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="409.60,298.40 430.40,298.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="409.60,298.40 414.56,299.11"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="414.56,299.11 414.85,299.15 418.60,301.40 420.85,305.15 421.60,310.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="415.20,430.40 414.85,427.95 413.80,426.20 412.05,425.15 409.60,424.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="415.20,430.40 415.20,409.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="418.40,430.40 418.40,409.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="418.40,430.40 419.11,425.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="419.11,425.44 419.15,425.15 421.40,421.40 425.15,419.15 430.40,418.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="430.40,424.80 427.95,425.15 426.20,426.20 425.15,427.95 424.80,430.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="430.40,424.80 409.60,424.80"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="430.40,421.60 409.60,421.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="430.40,421.60 425.44,420.89"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="425.44,420.89 425.15,420.85 421.40,418.60 419.15,414.85 418.40,409.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="424.80,409.60 425.15,412.05 426.20,413.80 427.95,414.85 430.40,415.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="424.80,409.60 424.80,430.40"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="421.60,409.60 421.60,430.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="421.60,409.60 420.89,414.56"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="420.89,414.56 420.85,414.85 418.60,418.60 414.85,420.85 409.60,421.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="409.60,415.20 412.05,414.85 413.80,413.80 414.85,412.05 415.20,409.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="409.60,415.20 430.40,415.20"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="409.60,418.40 430.40,418.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="409.60,418.40 414.56,419.11"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="414.56,419.11 414.85,419.15 418.60,421.40 420.85,425.15 421.60,430.40"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="415.20,550.40 414.85,547.95 413.80,546.20 412.05,545.15 409.60,544.80"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="415.20,550.40 415.20,529.60"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="418.40,550.40 418.40,529.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="418.40,550.40 419.11,545.44"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="419.11,545.44 419.15,545.15 421.40,541.40 425.15,539.15 430.40,538.40"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="430.40,544.80 427.95,545.15 426.20,546.20 425.15,547.95 424.80,550.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="430.40,544.80 409.60,544.80"/>
        <lane id=":D4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="430.40,541.60 409.60,541.60"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="430.40,541.60 425.44,540.89"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="425.44,540.89 425.15,540.85 421.40,538.60 419.15,534.85 418.40,529.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="424.80,529.60 425.15,532.05 426.20,533.80 427.95,534.85 430.40,535.20"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="424.80,529.60 424.80,550.40"/>
        <lane id=":D4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="421.60,529.60 421.60,550.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="421.60,529.60 420.89,534.56"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="420.89,534.56 420.85,534.85 418.60,538.60 414.85,540.85 409.60,541.60"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="409.60,535.20 412.05,534.85 413.80,533.80 414.85,532.05 415.20,529.60"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="409.60,535.20 430.40,535.20"/>
        <lane id=":D4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="409.60,538.40 430.40,538.40"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="409.60,538.40 414.56,539.11"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="414.56,539.11 414.85,539.15 418.60,541.40 420.85,545.15 421.60,550.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="535.20,70.40 534.85,67.95 533.80,66.20 532.05,65.15 529.60,64.80"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="535.20,70.40 535.20,49.60"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="538.40,70.40 538.40,49.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="538.40,70.40 539.11,65.44"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="539.11,65.44 539.15,65.15 541.40,61.40 545.15,59.15 550.40,58.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="550.40,64.80 547.95,65.15 546.20,66.20 545.15,67.95 544.80,70.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="550.40,64.80 529.60,64.80"/>
        <lane id=":E0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="550.40,61.60 529.60,61.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="550.40,61.60 545.44,60.89"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="545.44,60.89 545.15,60.85 541.40,58.60 539.15,54.85 538.40,49.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="544.80,49.60 545.15,52.05 546.20,53.80 547.95,54.85 550.40,55.20"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="544.80,49.60 544.80,70.40"/>
        <lane id=":E0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="541.60,49.60 541.60,70.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="541.60,49.60 540.89,54.56"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="540.89,54.56 540.85,54.85 538.60,58.60 534.85,60.85 529.60,61.60"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="529.60,55.20 532.05,54.85 533.80,53.80 534.85,52.05 535.20,49.60"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="529.60,55.20 550.40,55.20"/>
        <lane id=":E0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="529.60,58.40 550.40,58.40"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="529.60,58.40 534.56,59.11"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="534.56,59.11 534.85,59.15 538.60,61.40 540.85,65.15 541.60,70.40"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="535.20,190.40 534.85,187.95 533.80,186.20 532.05,185.15 529.60,184.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="535.20,190.40 535.20,169.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="538.40,190.40 538.40,169.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="538.40,190.40 539.11,185.44"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="539.11,185.44 539.15,185.15 541.40,181.40 545.15,179.15 550.40,178.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="550.40,184.80 547.95,185.15 546.20,186.20 545.15,187.95 544.80,190.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="550.40,184.80 529.60,184.80"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="550.40,181.60 529.60,181.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="550.40,181.60 545.44,180.89"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="545.44,180.89 545.15,180.85 541.40,178.60 539.15,174.85 538.40,169.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="544.80,169.60 545.15,172.05 546.20,173.80 547.95,174.85 550.40,175.20"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="544.80,169.60 544.80,190.40"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="541.60,169.60 541.60,190.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="541.60,169.60 540.89,174.56"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="540.89,174.56 540.85,174.85 538.60,178.60 534.85,180.85 529.60,181.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="529.60,175.20 532.05,174.85 533.80,173.80 534.85,172.05 535.20,169.60"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="529.60,175.20 550.40,175.20"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="529.60,178.40 550.40,178.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="529.60,178.40 534.56,179.11"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="534.56,179.11 534.85,179.15 538.60,181.40 540.85,185.15 541.60,190.40"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="535.20,310.40 534.85,307.95 533.80,306.20 532.05,305.15 529.60,304.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="535.20,310.40 535.20,289.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="538.40,310.40 538.40,289.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="538.40,310.40 539.11,305.44"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="539.11,305.44 539.15,305.15 541.40,301.40 545.15,299.15 550.40,298.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="550.40,304.80 547.95,305.15 546.20,306.20 545.15,307.95 544.80,310.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="550.40,304.80 529.60,304.80"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="550.40,301.60 529.60,301.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="550.40,301.60 545.44,300.89"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="545.44,300.89 545.15,300.85 541.40,298.60 539.15,294.85 538.40,289.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="544.80,289.60 545.15,292.05 546.20,293.80 547.95,294.85 550.40,295.20"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="544.80,289.60 544.80,310.40"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="541.60,289.60 541.60,310.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="541.60,289.60 540.89,294.56"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="540.89,294.56 540.85,294.85 538.60,298.60 534.85,300.85 529.60,301.60"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="529.60,295.20 532.05,294.85 533.80,293.80 534.85,292.05 535.20,289.60"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="529.60,295.20 550.40,295.20"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="529.60,298.40 550.40,298.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="529.60,298.40 534.56,299.11"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="534.56,299.11 534.85,299.15 538.60,301.40 540.85,305.15 541.60,310.40"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="535.20,430.40 534.85,427.95 533.80,426.20 532.05,425.15 529.60,424.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="535.20,430.40 535.20,409.60"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="538.40,430.40 538.40,409.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="538.40,430.40 539.11,425.44"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="539.11,425.44 539.15,425.15 541.40,421.40 545.15,419.15 550.40,418.40"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="550.40,424.80 547.95,425.15 546.20,426.20 545.15,427.95 544.80,430.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="550.40,424.80 529.60,424.80"/>
        <lane id=":E3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="550.40,421.60 529.60,421.60"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="550.40,421.60 545.44,420.89"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="545.44,420.89 545.15,420.85 541.40,418.60 539.15,414.85 538.40,409.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="544.80,409.60 545.15,412.05 546.20,413.80 547.95,414.85 550.40,415.20"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="544.80,409.60 544.80,430.40"/>
        <lane id=":E3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="541.60,409.60 541.60,430.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="541.60,409.60 540.89,414.56"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="540.89,414.56 540.85,414.85 538.60,418.60 534.85,420.85 529.60,421.60"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="529.60,415.20 532.05,414.85 533.80,413.80 534.85,412.05 535.20,409.60"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="529.60,415.20 550.40,415.20"/>
        <lane id=":E3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="529.60,418.40 550.40,418.40"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="529.60,418.40 534.56,419.11"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="534.56,419.11 534.85,419.15 538.60,421.40 540.85,425.15 541.60,430.40"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="535.20,550.40 534.85,547.95 533.80,546.20 532.05,545.15 529.60,544.80"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="535.20,550.40 535.20,529.60"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="538.40,550.40 538.40,529.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="538.40,550.40 539.11,545.44"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="539.11,545.44 539.15,545.15 541.40,541.40 545.15,539.15 550.40,538.40"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="550.40,544.80 547.95,545.15 546.20,546.20 545.15,547.95 544.80,550.40"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="550.40,544.80 529.60,544.80"/>
        <lane id=":E4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="550.40,541.60 529.60,541.60"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="550.40,541.60 545.44,540.89"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="545.44,540.89 545.15,540.85 541.40,538.60 539.15,534.85 538.40,529.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="544.80,529.60 545.15,532.05 546.20,533.80 547.95,534.85 550.40,535.20"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="544.80,529.60 544.80,550.40"/>
        <lane id=":E4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="541.60,529.60 541.60,550.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="541.60,529.60 540.89,534.56"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="540.89,534.56 540.85,534.85 538.60,538.60 534.85,540.85 529.60,541.60"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="529.60,535.20 532.05,534.85 533.80,533.80 534.85,532.05 535.20,529.60"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="529.60,535.20 550.40,535.20"/>
        <lane id=":E4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="529.60,538.40 550.40,538.40"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="529.60,538.40 534.56,539.11"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="534.56,539.11 534.85,539.15 538.60,541.40 540.85,545.15 541.60,550.40"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="64.80,70.40 64.80,169.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="61.60,70.40 61.60,169.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="70.40,55.20 169.60,55.20"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="70.40,58.40 169.60,58.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="55.20,49.60 55.20,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="58.40,49.60 58.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="49.60,64.80 0.00,64.80"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="49.60,61.60 0.00,61.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="55.20,169.60 55.20,70.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="58.40,169.60 58.40,70.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="64.80,190.40 64.80,289.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="61.60,190.40 61.60,289.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="70.40,175.20 169.60,175.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="70.40,178.40 169.60,178.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="49.60" width="3.20" shape="49.60,184.80 0.00,184.80"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="49.60" width="3.20" shape="49.60,181.60 0.00,181.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="55.20,289.60 55.20,190.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="58.40,289.60 58.40,190.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="64.80,310.40 64.80,409.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="61.60,310.40 61.60,409.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="70.40,295.20 169.60,295.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="70.40,298.40 169.60,298.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="49.60" width="3.20" shape="49.60,304.80 0.00,304.80"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="49.60" width="3.20" shape="49.60,301.60 0.00,301.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="55.20,409.60 55.20,310.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="58.40,409.60 58.40,310.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="64.80,430.40 64.80,529.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="61.60,430.40 61.60,529.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="70.40,415.20 169.60,415.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="70.40,418.40 169.60,418.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="13.89" length="49.60" width="3.20" shape="49.60,424.80 0.00,424.80"/>
        <lane id="A3left3_1" index="1" speed="13.89" length="49.60" width="3.20" shape="49.60,421.60 0.00,421.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="55.20,529.60 55.20,430.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="58.40,529.60 58.40,430.40"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="70.40,535.20 169.60,535.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="70.40,538.40 169.60,538.40"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="-1">
        <lane id="A4left4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="49.60,544.80 0.00,544.80"/>
        <lane id="A4left4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="49.60,541.60 0.00,541.60"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="-1">
        <lane id="A4top0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="64.80,550.40 64.80,600.00"/>
        <lane id="A4top0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="61.60,550.40 61.60,600.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="169.60,64.80 70.40,64.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="169.60,61.60 70.40,61.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="184.80,70.40 184.80,169.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="181.60,70.40 181.60,169.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="190.40,55.20 289.60,55.20"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="190.40,58.40 289.60,58.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="49.60" width="3.20" shape="175.20,49.60 175.20,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="49.60" width="3.20" shape="178.40,49.60 178.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="169.60,184.80 70.40,184.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="169.60,181.60 70.40,181.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="175.20,169.60 175.20,70.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="178.40,169.60 178.40,70.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="184.80,190.40 184.80,289.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="181.60,190.40 181.60,289.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="190.40,175.20 289.60,175.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="190.40,178.40 289.60,178.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="169.60,304.80 70.40,304.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="169.60,301.60 70.40,301.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="175.20,289.60 175.20,190.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="178.40,289.60 178.40,190.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="184.80,310.40 184.80,409.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="181.60,310.40 181.60,409.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="190.40,295.20 289.60,295.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="190.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="169.60,424.80 70.40,424.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="169.60,421.60 70.40,421.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="175.20,409.60 175.20,310.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="178.40,409.60 178.40,310.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="184.80,430.40 184.80,529.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="181.60,430.40 181.60,529.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="190.40,415.20 289.60,415.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="190.40,418.40 289.60,418.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="169.60,544.80 70.40,544.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="169.60,541.60 70.40,541.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="175.20,529.60 175.20,430.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="178.40,529.60 178.40,430.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="190.40,535.20 289.60,535.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="190.40,538.40 289.60,538.40"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="-1">
        <lane id="B4top1_0" index="0" speed="13.89" length="49.60" width="3.20" shape="184.80,550.40 184.80,600.00"/>
        <lane id="B4top1_1" index="1" speed="13.89" length="49.60" width="3.20" shape="181.60,550.40 181.60,600.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="289.60,64.80 190.40,64.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="289.60,61.60 190.40,61.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="304.80,70.40 304.80,169.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="301.60,70.40 301.60,169.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="310.40,55.20 409.60,55.20"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="310.40,58.40 409.60,58.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="49.60" width="3.20" shape="295.20,49.60 295.20,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="49.60" width="3.20" shape="298.40,49.60 298.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="289.60,184.80 190.40,184.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="289.60,181.60 190.40,181.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="295.20,169.60 295.20,70.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="298.40,169.60 298.40,70.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="304.80,190.40 304.80,289.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="301.60,190.40 301.60,289.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="310.40,175.20 409.60,175.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="310.40,178.40 409.60,178.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="289.60,304.80 190.40,304.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="289.60,301.60 190.40,301.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="295.20,289.60 295.20,190.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="298.40,289.60 298.40,190.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="304.80,310.40 304.80,409.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="301.60,310.40 301.60,409.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="310.40,295.20 409.60,295.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="310.40,298.40 409.60,298.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="289.60,424.80 190.40,424.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="289.60,421.60 190.40,421.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="295.20,409.60 295.20,310.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="298.40,409.60 298.40,310.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="304.80,430.40 304.80,529.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="301.60,430.40 301.60,529.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="310.40,415.20 409.60,415.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="310.40,418.40 409.60,418.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="289.60,544.80 190.40,544.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="289.60,541.60 190.40,541.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="295.20,529.60 295.20,430.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="298.40,529.60 298.40,430.40"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="310.40,535.20 409.60,535.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="310.40,538.40 409.60,538.40"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="-1">
        <lane id="C4top2_0" index="0" speed="13.89" length="49.60" width="3.20" shape="304.80,550.40 304.80,600.00"/>
        <lane id="C4top2_1" index="1" speed="13.89" length="49.60" width="3.20" shape="301.60,550.40 301.60,600.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="409.60,64.80 310.40,64.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="409.60,61.60 310.40,61.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="424.80,70.40 424.80,169.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="421.60,70.40 421.60,169.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="430.40,55.20 529.60,55.20"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="430.40,58.40 529.60,58.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="49.60" width="3.20" shape="415.20,49.60 415.20,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="49.60" width="3.20" shape="418.40,49.60 418.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="409.60,184.80 310.40,184.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="409.60,181.60 310.40,181.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="415.20,169.60 415.20,70.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="418.40,169.60 418.40,70.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="424.80,190.40 424.80,289.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="421.60,190.40 421.60,289.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="430.40,175.20 529.60,175.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="430.40,178.40 529.60,178.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="409.60,304.80 310.40,304.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="409.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="415.20,289.60 415.20,190.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="418.40,289.60 418.40,190.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="424.80,310.40 424.80,409.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="421.60,310.40 421.60,409.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="430.40,295.20 529.60,295.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="430.40,298.40 529.60,298.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="409.60,424.80 310.40,424.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="409.60,421.60 310.40,421.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="415.20,409.60 415.20,310.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="418.40,409.60 418.40,310.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="424.80,430.40 424.80,529.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="421.60,430.40 421.60,529.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="430.40,415.20 529.60,415.20"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="430.40,418.40 529.60,418.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="409.60,544.80 310.40,544.80"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="409.60,541.60 310.40,541.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="415.20,529.60 415.20,430.40"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="418.40,529.60 418.40,430.40"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="430.40,535.20 529.60,535.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="430.40,538.40 529.60,538.40"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="-1">
        <lane id="D4top3_0" index="0" speed="13.89" length="49.60" width="3.20" shape="424.80,550.40 424.80,600.00"/>
        <lane id="D4top3_1" index="1" speed="13.89" length="49.60" width="3.20" shape="421.60,550.40 421.60,600.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="529.60,64.80 430.40,64.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="529.60,61.60 430.40,61.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="544.80,70.40 544.80,169.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="541.60,70.40 541.60,169.60"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="535.20,49.60 535.20,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="538.40,49.60 538.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="550.40,55.20 600.00,55.20"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="550.40,58.40 600.00,58.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="529.60,184.80 430.40,184.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="529.60,181.60 430.40,181.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="99.20" width="3.20" shape="535.20,169.60 535.20,70.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="99.20" width="3.20" shape="538.40,169.60 538.40,70.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="544.80,190.40 544.80,289.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="541.60,190.40 541.60,289.60"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" speed="13.89" length="49.60" width="3.20" shape="550.40,175.20 600.00,175.20"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="49.60" width="3.20" shape="550.40,178.40 600.00,178.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="529.60,304.80 430.40,304.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="529.60,301.60 430.40,301.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="99.20" width="3.20" shape="535.20,289.60 535.20,190.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="99.20" width="3.20" shape="538.40,289.60 538.40,190.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="544.80,310.40 544.80,409.60"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="541.60,310.40 541.60,409.60"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1">
        <lane id="E2right2_0" index="0" speed="13.89" length="49.60" width="3.20" shape="550.40,295.20 600.00,295.20"/>
        <lane id="E2right2_1" index="1" speed="13.89" length="49.60" width="3.20" shape="550.40,298.40 600.00,298.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="529.60,424.80 430.40,424.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="529.60,421.60 430.40,421.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="99.20" width="3.20" shape="535.20,409.60 535.20,310.40"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="99.20" width="3.20" shape="538.40,409.60 538.40,310.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="544.80,430.40 544.80,529.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="541.60,430.40 541.60,529.60"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="-1">
        <lane id="E3right3_0" index="0" speed="13.89" length="49.60" width="3.20" shape="550.40,415.20 600.00,415.20"/>
        <lane id="E3right3_1" index="1" speed="13.89" length="49.60" width="3.20" shape="550.40,418.40 600.00,418.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="99.20" width="3.20" shape="529.60,544.80 430.40,544.80"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="99.20" width="3.20" shape="529.60,541.60 430.40,541.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="99.20" width="3.20" shape="535.20,529.60 535.20,430.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="99.20" width="3.20" shape="538.40,529.60 538.40,430.40"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="-1">
        <lane id="E4right4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="550.40,535.20 600.00,535.20"/>
        <lane id="E4right4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="550.40,538.40 600.00,538.40"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="-1">
        <lane id="E4top4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="544.80,550.40 544.80,600.00"/>
        <lane id="E4top4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="541.60,550.40 541.60,600.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="64.80,0.00 64.80,49.60"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="61.60,0.00 61.60,49.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="184.80,0.00 184.80,49.60"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="181.60,0.00 181.60,49.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="304.80,0.00 304.80,49.60"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="301.60,0.00 301.60,49.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="424.80,0.00 424.80,49.60"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="421.60,0.00 421.60,49.60"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="-1">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="544.80,0.00 544.80,49.60"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="541.60,0.00 541.60,49.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="0.00,55.20 49.60,55.20"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="0.00,58.40 49.60,58.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="49.60" width="3.20" shape="0.00,175.20 49.60,175.20"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="49.60" width="3.20" shape="0.00,178.40 49.60,178.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="49.60" width="3.20" shape="0.00,295.20 49.60,295.20"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="49.60" width="3.20" shape="0.00,298.40 49.60,298.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="13.89" length="49.60" width="3.20" shape="0.00,415.20 49.60,415.20"/>
        <lane id="left3A3_1" index="1" speed="13.89" length="49.60" width="3.20" shape="0.00,418.40 49.60,418.40"/>
    </edge>
    <edge id="left4A4" from="left4" to="A4" priority="-1">
        <lane id="left4A4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="0.00,535.20 49.60,535.20"/>
        <lane id="left4A4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="0.00,538.40 49.60,538.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="-1">
        <lane id="right0E0_0" index="0" speed="13.89" length="49.60" width="3.20" shape="600.00,64.80 550.40,64.80"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="49.60" width="3.20" shape="600.00,61.60 550.40,61.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="-1">
        <lane id="right1E1_0" index="0" speed="13.89" length="49.60" width="3.20" shape="600.00,184.80 550.40,184.80"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="49.60" width="3.20" shape="600.00,181.60 550.40,181.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="-1">
        <lane id="right2E2_0" index="0" speed="13.89" length="49.60" width="3.20" shape="600.00,304.80 550.40,304.80"/>
        <lane id="right2E2_1" index="1" speed="13.89" length="49.60" width="3.20" shape="600.00,301.60 550.40,301.60"/>
    </edge>
    <edge id="right3E3" from="right3" to="E3" priority="-1">
        <lane id="right3E3_0" index="0" speed="13.89" length="49.60" width="3.20" shape="600.00,424.80 550.40,424.80"/>
        <lane id="right3E3_1" index="1" speed="13.89" length="49.60" width="3.20" shape="600.00,421.60 550.40,421.60"/>
    </edge>
    <edge id="right4E4" from="right4" to="E4" priority="-1">
        <lane id="right4E4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="600.00,544.80 550.40,544.80"/>
        <lane id="right4E4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="600.00,541.60 550.40,541.60"/>
    </edge>
    <edge id="top0A4" from="top0" to="A4" priority="-1">
        <lane id="top0A4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="55.20,600.00 55.20,550.40"/>
        <lane id="top0A4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="58.40,600.00 58.40,550.40"/>
    </edge>
    <edge id="top1B4" from="top1" to="B4" priority="-1">
        <lane id="top1B4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="175.20,600.00 175.20,550.40"/>
        <lane id="top1B4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="178.40,600.00 178.40,550.40"/>
    </edge>
    <edge id="top2C4" from="top2" to="C4" priority="-1">
        <lane id="top2C4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="295.20,600.00 295.20,550.40"/>
        <lane id="top2C4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="298.40,600.00 298.40,550.40"/>
    </edge>
    <edge id="top3D4" from="top3" to="D4" priority="-1">
        <lane id="top3D4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="415.20,600.00 415.20,550.40"/>
        <lane id="top3D4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="418.40,600.00 418.40,550.40"/>
    </edge>
    <edge id="top4E4" from="top4" to="E4" priority="-1">
        <lane id="top4E4_0" index="0" speed="13.89" length="49.60" width="3.20" shape="535.20,600.00 535.20,550.40"/>
        <lane id="top4E4_1" index="1" speed="13.89" length="49.60" width="3.20" shape="538.40,600.00 538.40,550.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="60.00" y="60.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_17_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_18_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_19_0" shape="53.60,70.40 66.40,70.40 66.84,68.18 67.40,67.40 68.18,66.84 69.18,66.51 70.40,66.40 70.40,53.60 68.18,53.16 67.40,52.60 66.84,51.82 66.51,50.82 66.40,49.60 53.60,49.60 53.16,51.82 52.60,52.60 51.82,53.16 50.82,53.49 49.60,53.60 49.60,66.40 51.82,66.84 52.60,67.40 53.16,68.18 53.49,69.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A1" type="traffic_light" x="60.00" y="180.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="53.60,190.40 66.40,190.40 66.84,188.18 67.40,187.40 68.18,186.84 69.18,186.51 70.40,186.40 70.40,173.60 68.18,173.16 67.40,172.60 66.84,171.82 66.51,170.82 66.40,169.60 53.60,169.60 53.16,171.82 52.60,172.60 51.82,173.16 50.82,173.49 49.60,173.60 49.60,186.40 51.82,186.84 52.60,187.40 53.16,188.18 53.49,189.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="60.00" y="300.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_17_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_18_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_19_0" shape="53.60,310.40 66.40,310.40 66.84,308.18 67.40,307.40 68.18,306.84 69.18,306.51 70.40,306.40 70.40,293.60 68.18,293.16 67.40,292.60 66.84,291.82 66.51,290.82 66.40,289.60 53.60,289.60 53.16,291.82 52.60,292.60 51.82,293.16 50.82,293.49 49.60,293.60 49.60,306.40 51.82,306.84 52.60,307.40 53.16,308.18 53.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light" x="60.00" y="420.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 left3A3_0 left3A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_16_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_17_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_18_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_19_0" shape="53.60,430.40 66.40,430.40 66.84,428.18 67.40,427.40 68.18,426.84 69.18,426.51 70.40,426.40 70.40,413.60 68.18,413.16 67.40,412.60 66.84,411.82 66.51,410.82 66.40,409.60 53.60,409.60 53.16,411.82 52.60,412.60 51.82,413.16 50.82,413.49 49.60,413.60 49.60,426.40 51.82,426.84 52.60,427.40 53.16,428.18 53.49,429.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A4" type="traffic_light" x="60.00" y="540.00" incLanes="top0A4_0 top0A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1 left4A4_0 left4A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_16_0 :A4_4_0 :A4_5_0 :A4_5_1 :A4_17_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_18_0 :A4_12_0 :A4_13_0 :A4_13_1 :A4_19_0" shape="53.60,550.40 66.40,550.40 66.84,548.18 67.40,547.40 68.18,546.84 69.18,546.51 70.40,546.40 70.40,533.60 68.18,533.16 67.40,532.60 66.84,531.82 66.51,530.82 66.40,529.60 53.60,529.60 53.16,531.82 52.60,532.60 51.82,533.16 50.82,533.49 49.60,533.60 49.60,546.40 51.82,546.84 52.60,547.40 53.16,548.18 53.49,549.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B0" type="traffic_light" x="180.00" y="60.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_17_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_18_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_19_0" shape="173.60,70.40 186.40,70.40 186.84,68.18 187.40,67.40 188.18,66.84 189.18,66.51 190.40,66.40 190.40,53.60 188.18,53.16 187.40,52.60 186.84,51.82 186.51,50.82 186.40,49.60 173.60,49.60 173.16,51.82 172.60,52.60 171.82,53.16 170.82,53.49 169.60,53.60 169.60,66.40 171.82,66.84 172.60,67.40 173.16,68.18 173.49,69.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="180.00" y="180.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="173.60,190.40 186.40,190.40 186.84,188.18 187.40,187.40 188.18,186.84 189.18,186.51 190.40,186.40 190.40,173.60 188.18,173.16 187.40,172.60 186.84,171.82 186.51,170.82 186.40,169.60 173.60,169.60 173.16,171.82 172.60,172.60 171.82,173.16 170.82,173.49 169.60,173.60 169.60,186.40 171.82,186.84 172.60,187.40 173.16,188.18 173.49,189.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="180.00" y="300.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="173.60,310.40 186.40,310.40 186.84,308.18 187.40,307.40 188.18,306.84 189.18,306.51 190.40,306.40 190.40,293.60 188.18,293.16 187.40,292.60 186.84,291.82 186.51,290.82 186.40,289.60 173.60,289.60 173.16,291.82 172.60,292.60 171.82,293.16 170.82,293.49 169.60,293.60 169.60,306.40 171.82,306.84 172.60,307.40 173.16,308.18 173.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="180.00" y="420.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_18_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="173.60,430.40 186.40,430.40 186.84,428.18 187.40,427.40 188.18,426.84 189.18,426.51 190.40,426.40 190.40,413.60 188.18,413.16 187.40,412.60 186.84,411.82 186.51,410.82 186.40,409.60 173.60,409.60 173.16,411.82 172.60,412.60 171.82,413.16 170.82,413.49 169.60,413.60 169.60,426.40 171.82,426.84 172.60,427.40 173.16,428.18 173.49,429.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="180.00" y="540.00" incLanes="top1B4_0 top1B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_17_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_18_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_19_0" shape="173.60,550.40 186.40,550.40 186.84,548.18 187.40,547.40 188.18,546.84 189.18,546.51 190.40,546.40 190.40,533.60 188.18,533.16 187.40,532.60 186.84,531.82 186.51,530.82 186.40,529.60 173.60,529.60 173.16,531.82 172.60,532.60 171.82,533.16 170.82,533.49 169.60,533.60 169.60,546.40 171.82,546.84 172.60,547.40 173.16,548.18 173.49,549.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light" x="300.00" y="60.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_17_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_18_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_19_0" shape="293.60,70.40 306.40,70.40 306.84,68.18 307.40,67.40 308.18,66.84 309.18,66.51 310.40,66.40 310.40,53.60 308.18,53.16 307.40,52.60 306.84,51.82 306.51,50.82 306.40,49.60 293.60,49.60 293.16,51.82 292.60,52.60 291.82,53.16 290.82,53.49 289.60,53.60 289.60,66.40 291.82,66.84 292.60,67.40 293.16,68.18 293.49,69.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="300.00" y="180.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="293.60,190.40 306.40,190.40 306.84,188.18 307.40,187.40 308.18,186.84 309.18,186.51 310.40,186.40 310.40,173.60 308.18,173.16 307.40,172.60 306.84,171.82 306.51,170.82 306.40,169.60 293.60,169.60 293.16,171.82 292.60,172.60 291.82,173.16 290.82,173.49 289.60,173.60 289.60,186.40 291.82,186.84 292.60,187.40 293.16,188.18 293.49,189.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="300.00" y="300.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="293.60,310.40 306.40,310.40 306.84,308.18 307.40,307.40 308.18,306.84 309.18,306.51 310.40,306.40 310.40,293.60 308.18,293.16 307.40,292.60 306.84,291.82 306.51,290.82 306.40,289.60 293.60,289.60 293.16,291.82 292.60,292.60 291.82,293.16 290.82,293.49 289.60,293.60 289.60,306.40 291.82,306.84 292.60,307.40 293.16,308.18 293.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="300.00" y="420.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_18_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="293.60,430.40 306.40,430.40 306.84,428.18 307.40,427.40 308.18,426.84 309.18,426.51 310.40,426.40 310.40,413.60 308.18,413.16 307.40,412.60 306.84,411.82 306.51,410.82 306.40,409.60 293.60,409.60 293.16,411.82 292.60,412.60 291.82,413.16 290.82,413.49 289.60,413.60 289.60,426.40 291.82,426.84 292.60,427.40 293.16,428.18 293.49,429.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="300.00" y="540.00" incLanes="top2C4_0 top2C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_16_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_17_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_18_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_19_0" shape="293.60,550.40 306.40,550.40 306.84,548.18 307.40,547.40 308.18,546.84 309.18,546.51 310.40,546.40 310.40,533.60 308.18,533.16 307.40,532.60 306.84,531.82 306.51,530.82 306.40,529.60 293.60,529.60 293.16,531.82 292.60,532.60 291.82,533.16 290.82,533.49 289.60,533.60 289.60,546.40 291.82,546.84 292.60,547.40 293.16,548.18 293.49,549.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D0" type="traffic_light" x="420.00" y="60.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_17_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_18_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_19_0" shape="413.60,70.40 426.40,70.40 426.84,68.18 427.40,67.40 428.18,66.84 429.18,66.51 430.40,66.40 430.40,53.60 428.18,53.16 427.40,52.60 426.84,51.82 426.51,50.82 426.40,49.60 413.60,49.60 413.16,51.82 412.60,52.60 411.82,53.16 410.82,53.49 409.60,53.60 409.60,66.40 411.82,66.84 412.60,67.40 413.16,68.18 413.49,69.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="420.00" y="180.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="413.60,190.40 426.40,190.40 426.84,188.18 427.40,187.40 428.18,186.84 429.18,186.51 430.40,186.40 430.40,173.60 428.18,173.16 427.40,172.60 426.84,171.82 426.51,170.82 426.40,169.60 413.60,169.60 413.16,171.82 412.60,172.60 411.82,173.16 410.82,173.49 409.60,173.60 409.60,186.40 411.82,186.84 412.60,187.40 413.16,188.18 413.49,189.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="420.00" y="300.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_17_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_18_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_19_0" shape="413.60,310.40 426.40,310.40 426.84,308.18 427.40,307.40 428.18,306.84 429.18,306.51 430.40,306.40 430.40,293.60 428.18,293.16 427.40,292.60 426.84,291.82 426.51,290.82 426.40,289.60 413.60,289.60 413.16,291.82 412.60,292.60 411.82,293.16 410.82,293.49 409.60,293.60 409.60,306.40 411.82,306.84 412.60,307.40 413.16,308.18 413.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="420.00" y="420.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_17_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_18_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_19_0" shape="413.60,430.40 426.40,430.40 426.84,428.18 427.40,427.40 428.18,426.84 429.18,426.51 430.40,426.40 430.40,413.60 428.18,413.16 427.40,412.60 426.84,411.82 426.51,410.82 426.40,409.60 413.60,409.60 413.16,411.82 412.60,412.60 411.82,413.16 410.82,413.49 409.60,413.60 409.60,426.40 411.82,426.84 412.60,427.40 413.16,428.18 413.49,429.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="420.00" y="540.00" incLanes="top3D4_0 top3D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_16_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_17_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_18_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_19_0" shape="413.60,550.40 426.40,550.40 426.84,548.18 427.40,547.40 428.18,546.84 429.18,546.51 430.40,546.40 430.40,533.60 428.18,533.16 427.40,532.60 426.84,531.82 426.51,530.82 426.40,529.60 413.60,529.60 413.16,531.82 412.60,532.60 411.82,533.16 410.82,533.49 409.60,533.60 409.60,546.40 411.82,546.84 412.60,547.40 413.16,548.18 413.49,549.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E0" type="traffic_light" x="540.00" y="60.00" incLanes="E1E0_0 E1E0_1 right0E0_0 right0E0_1 bottom4E0_0 bottom4E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_16_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_17_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_18_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_19_0" shape="533.60,70.40 546.40,70.40 546.84,68.18 547.40,67.40 548.18,66.84 549.18,66.51 550.40,66.40 550.40,53.60 548.18,53.16 547.40,52.60 546.84,51.82 546.51,50.82 546.40,49.60 533.60,49.60 533.16,51.82 532.60,52.60 531.82,53.16 530.82,53.49 529.60,53.60 529.60,66.40 531.82,66.84 532.60,67.40 533.16,68.18 533.49,69.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="540.00" y="180.00" incLanes="E2E1_0 E2E1_1 right1E1_0 right1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_17_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_18_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_19_0" shape="533.60,190.40 546.40,190.40 546.84,188.18 547.40,187.40 548.18,186.84 549.18,186.51 550.40,186.40 550.40,173.60 548.18,173.16 547.40,172.60 546.84,171.82 546.51,170.82 546.40,169.60 533.60,169.60 533.16,171.82 532.60,172.60 531.82,173.16 530.82,173.49 529.60,173.60 529.60,186.40 531.82,186.84 532.60,187.40 533.16,188.18 533.49,189.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="540.00" y="300.00" incLanes="E3E2_0 E3E2_1 right2E2_0 right2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_17_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_18_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_19_0" shape="533.60,310.40 546.40,310.40 546.84,308.18 547.40,307.40 548.18,306.84 549.18,306.51 550.40,306.40 550.40,293.60 548.18,293.16 547.40,292.60 546.84,291.82 546.51,290.82 546.40,289.60 533.60,289.60 533.16,291.82 532.60,292.60 531.82,293.16 530.82,293.49 529.60,293.60 529.60,306.40 531.82,306.84 532.60,307.40 533.16,308.18 533.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="540.00" y="420.00" incLanes="E4E3_0 E4E3_1 right3E3_0 right3E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_16_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_17_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_18_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_19_0" shape="533.60,430.40 546.40,430.40 546.84,428.18 547.40,427.40 548.18,426.84 549.18,426.51 550.40,426.40 550.40,413.60 548.18,413.16 547.40,412.60 546.84,411.82 546.51,410.82 546.40,409.60 533.60,409.60 533.16,411.82 532.60,412.60 531.82,413.16 530.82,413.49 529.60,413.60 529.60,426.40 531.82,426.84 532.60,427.40 533.16,428.18 533.49,429.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="540.00" y="540.00" incLanes="top4E4_0 top4E4_1 right4E4_0 right4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_16_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_17_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_18_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_19_0" shape="533.60,550.40 546.40,550.40 546.84,548.18 547.40,547.40 548.18,546.84 549.18,546.51 550.40,546.40 550.40,533.60 548.18,533.16 547.40,532.60 546.84,531.82 546.51,530.82 546.40,529.60 533.60,529.60 533.16,531.82 532.60,532.60 531.82,533.16 530.82,533.49 529.60,533.60 529.60,546.40 531.82,546.84 532.60,547.40 533.16,548.18 533.49,549.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="60.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="60.00,0.00 53.60,0.00 60.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="180.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="180.00,0.00 173.60,0.00 180.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="300.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="300.00,0.00 293.60,0.00 300.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="420.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="420.00,0.00 413.60,0.00 420.00,0.00" fringe="outer"/>
    <junction id="bottom4" type="dead_end" x="540.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes="" shape="540.00,0.00 533.60,0.00 540.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="60.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,60.00 0.00,66.40 0.00,60.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="180.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,180.00 0.00,186.40 0.00,180.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="300.00" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="420.00" incLanes="A3left3_0 A3left3_1" intLanes="" shape="0.00,420.00 0.00,426.40 0.00,420.00" fringe="outer"/>
    <junction id="left4" type="dead_end" x="0.00" y="540.00" incLanes="A4left4_0 A4left4_1" intLanes="" shape="0.00,540.00 0.00,546.40 0.00,540.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="600.00" y="60.00" incLanes="E0right0_0 E0right0_1" intLanes="" shape="600.00,60.00 600.00,53.60 600.00,60.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="600.00" y="180.00" incLanes="E1right1_0 E1right1_1" intLanes="" shape="600.00,180.00 600.00,173.60 600.00,180.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="600.00" y="300.00" incLanes="E2right2_0 E2right2_1" intLanes="" shape="600.00,300.00 600.00,293.60 600.00,300.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="600.00" y="420.00" incLanes="E3right3_0 E3right3_1" intLanes="" shape="600.00,420.00 600.00,413.60 600.00,420.00" fringe="outer"/>
    <junction id="right4" type="dead_end" x="600.00" y="540.00" incLanes="E4right4_0 E4right4_1" intLanes="" shape="600.00,540.00 600.00,533.60 600.00,540.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="60.00" y="600.00" incLanes="A4top0_0 A4top0_1" intLanes="" shape="60.00,600.00 66.40,600.00 60.00,600.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="180.00" y="600.00" incLanes="B4top1_0 B4top1_1" intLanes="" shape="180.00,600.00 186.40,600.00 180.00,600.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="300.00" y="600.00" incLanes="C4top2_0 C4top2_1" intLanes="" shape="300.00,600.00 306.40,600.00 300.00,600.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="420.00" y="600.00" incLanes="D4top3_0 D4top3_1" intLanes="" shape="420.00,600.00 426.40,600.00 420.00,600.00" fringe="outer"/>
    <junction id="top4" type="dead_end" x="540.00" y="600.00" incLanes="E4top4_0 E4top4_1" intLanes="" shape="540.00,600.00 546.40,600.00 540.00,600.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="59.11" y="65.44" incLanes=":A0_3_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="65.44" y="60.89" incLanes=":A0_7_0 left0A0_0 left0A0_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1"/>
    <junction id=":A0_18_0" type="internal" x="60.89" y="54.56" incLanes=":A0_11_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_19_0" type="internal" x="54.56" y="59.11" incLanes=":A0_15_0 B0A0_0 B0A0_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0"/>
    <junction id=":A1_16_0" type="internal" x="59.11" y="185.44" incLanes=":A1_3_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="65.44" y="180.89" incLanes=":A1_7_0 left1A1_0 left1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="60.89" y="174.56" incLanes=":A1_11_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="54.56" y="179.11" incLanes=":A1_15_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":A2_16_0" type="internal" x="59.11" y="305.44" incLanes=":A2_3_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="65.44" y="300.89" incLanes=":A2_7_0 left2A2_0 left2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1"/>
    <junction id=":A2_18_0" type="internal" x="60.89" y="294.56" incLanes=":A2_11_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_19_0" type="internal" x="54.56" y="299.11" incLanes=":A2_15_0 B2A2_0 B2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0"/>
    <junction id=":A3_16_0" type="internal" x="59.11" y="425.44" incLanes=":A3_3_0 A2A3_0 A2A3_1" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_17_0" type="internal" x="65.44" y="420.89" incLanes=":A3_7_0 left3A3_0 left3A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_9_0 :A3_9_1 :A3_11_0 :A3_12_0 :A3_13_0 :A3_13_1"/>
    <junction id=":A3_18_0" type="internal" x="60.89" y="414.56" incLanes=":A3_11_0 A4A3_0 A4A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_19_0" type="internal" x="54.56" y="419.11" incLanes=":A3_15_0 B3A3_0 B3A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_9_0 :A3_9_1 :A3_11_0"/>
    <junction id=":A4_16_0" type="internal" x="59.11" y="545.44" incLanes=":A4_3_0 A3A4_0 A3A4_1" intLanes=":A4_5_0 :A4_5_1 :A4_7_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_13_0 :A4_13_1 :A4_15_0"/>
    <junction id=":A4_17_0" type="internal" x="65.44" y="540.89" incLanes=":A4_7_0 left4A4_0 left4A4_1" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_9_0 :A4_9_1 :A4_11_0 :A4_12_0 :A4_13_0 :A4_13_1"/>
    <junction id=":A4_18_0" type="internal" x="60.89" y="534.56" incLanes=":A4_11_0 top0A4_0 top0A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_5_0 :A4_5_1 :A4_7_0 :A4_13_0 :A4_13_1 :A4_15_0"/>
    <junction id=":A4_19_0" type="internal" x="54.56" y="539.11" incLanes=":A4_15_0 B4A4_0 B4A4_1" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_4_0 :A4_5_0 :A4_5_1 :A4_9_0 :A4_9_1 :A4_11_0"/>
    <junction id=":B0_16_0" type="internal" x="179.11" y="65.44" incLanes=":B0_3_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="185.44" y="60.89" incLanes=":B0_7_0 A0B0_0 A0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1"/>
    <junction id=":B0_18_0" type="internal" x="180.89" y="54.56" incLanes=":B0_11_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_19_0" type="internal" x="174.56" y="59.11" incLanes=":B0_15_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0"/>
    <junction id=":B1_16_0" type="internal" x="179.11" y="185.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="185.44" y="180.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="180.89" y="174.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="174.56" y="179.11" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="179.11" y="305.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="185.44" y="300.89" incLanes=":B2_7_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="180.89" y="294.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="174.56" y="299.11" incLanes=":B2_15_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="179.11" y="425.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="185.44" y="420.89" incLanes=":B3_7_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="180.89" y="414.56" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="174.56" y="419.11" incLanes=":B3_15_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0"/>
    <junction id=":B4_16_0" type="internal" x="179.11" y="545.44" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_17_0" type="internal" x="185.44" y="540.89" incLanes=":B4_7_0 A4B4_0 A4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_12_0 :B4_13_0 :B4_13_1"/>
    <junction id=":B4_18_0" type="internal" x="180.89" y="534.56" incLanes=":B4_11_0 top1B4_0 top1B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_19_0" type="internal" x="174.56" y="539.11" incLanes=":B4_15_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_9_1 :B4_11_0"/>
    <junction id=":C0_16_0" type="internal" x="299.11" y="65.44" incLanes=":C0_3_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="305.44" y="60.89" incLanes=":C0_7_0 B0C0_0 B0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1"/>
    <junction id=":C0_18_0" type="internal" x="300.89" y="54.56" incLanes=":C0_11_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_19_0" type="internal" x="294.56" y="59.11" incLanes=":C0_15_0 D0C0_0 D0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0"/>
    <junction id=":C1_16_0" type="internal" x="299.11" y="185.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="305.44" y="180.89" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="300.89" y="174.56" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="294.56" y="179.11" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="299.11" y="305.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="305.44" y="300.89" incLanes=":C2_7_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="300.89" y="294.56" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="294.56" y="299.11" incLanes=":C2_15_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="299.11" y="425.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="305.44" y="420.89" incLanes=":C3_7_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="300.89" y="414.56" incLanes=":C3_11_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="294.56" y="419.11" incLanes=":C3_15_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0"/>
    <junction id=":C4_16_0" type="internal" x="299.11" y="545.44" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_17_0" type="internal" x="305.44" y="540.89" incLanes=":C4_7_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_12_0 :C4_13_0 :C4_13_1"/>
    <junction id=":C4_18_0" type="internal" x="300.89" y="534.56" incLanes=":C4_11_0 top2C4_0 top2C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_19_0" type="internal" x="294.56" y="539.11" incLanes=":C4_15_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_9_1 :C4_11_0"/>
    <junction id=":D0_16_0" type="internal" x="419.11" y="65.44" incLanes=":D0_3_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="425.44" y="60.89" incLanes=":D0_7_0 C0D0_0 C0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_9_0 :D0_9_1 :D0_11_0 :D0_12_0 :D0_13_0 :D0_13_1"/>
    <junction id=":D0_18_0" type="internal" x="420.89" y="54.56" incLanes=":D0_11_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_19_0" type="internal" x="414.56" y="59.11" incLanes=":D0_15_0 E0D0_0 E0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_9_0 :D0_9_1 :D0_11_0"/>
    <junction id=":D1_16_0" type="internal" x="419.11" y="185.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="425.44" y="180.89" incLanes=":D1_7_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="420.89" y="174.56" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="414.56" y="179.11" incLanes=":D1_15_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="419.11" y="305.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="425.44" y="300.89" incLanes=":D2_7_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1"/>
    <junction id=":D2_18_0" type="internal" x="420.89" y="294.56" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_19_0" type="internal" x="414.56" y="299.11" incLanes=":D2_15_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0"/>
    <junction id=":D3_16_0" type="internal" x="419.11" y="425.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="425.44" y="420.89" incLanes=":D3_7_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1"/>
    <junction id=":D3_18_0" type="internal" x="420.89" y="414.56" incLanes=":D3_11_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_19_0" type="internal" x="414.56" y="419.11" incLanes=":D3_15_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0"/>
    <junction id=":D4_16_0" type="internal" x="419.11" y="545.44" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_17_0" type="internal" x="425.44" y="540.89" incLanes=":D4_7_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1"/>
    <junction id=":D4_18_0" type="internal" x="420.89" y="534.56" incLanes=":D4_11_0 top3D4_0 top3D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_19_0" type="internal" x="414.56" y="539.11" incLanes=":D4_15_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0"/>
    <junction id=":E0_16_0" type="internal" x="539.11" y="65.44" incLanes=":E0_3_0 bottom4E0_0 bottom4E0_1" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_17_0" type="internal" x="545.44" y="60.89" incLanes=":E0_7_0 D0E0_0 D0E0_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_9_0 :E0_9_1 :E0_11_0 :E0_12_0 :E0_13_0 :E0_13_1"/>
    <junction id=":E0_18_0" type="internal" x="540.89" y="54.56" incLanes=":E0_11_0 E1E0_0 E1E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_19_0" type="internal" x="534.56" y="59.11" incLanes=":E0_15_0 right0E0_0 right0E0_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_9_0 :E0_9_1 :E0_11_0"/>
    <junction id=":E1_16_0" type="internal" x="539.11" y="185.44" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="545.44" y="180.89" incLanes=":E1_7_0 D1E1_0 D1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1"/>
    <junction id=":E1_18_0" type="internal" x="540.89" y="174.56" incLanes=":E1_11_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_19_0" type="internal" x="534.56" y="179.11" incLanes=":E1_15_0 right1E1_0 right1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0"/>
    <junction id=":E2_16_0" type="internal" x="539.11" y="305.44" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="545.44" y="300.89" incLanes=":E2_7_0 D2E2_0 D2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_9_0 :E2_9_1 :E2_11_0 :E2_12_0 :E2_13_0 :E2_13_1"/>
    <junction id=":E2_18_0" type="internal" x="540.89" y="294.56" incLanes=":E2_11_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_19_0" type="internal" x="534.56" y="299.11" incLanes=":E2_15_0 right2E2_0 right2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_9_0 :E2_9_1 :E2_11_0"/>
    <junction id=":E3_16_0" type="internal" x="539.11" y="425.44" incLanes=":E3_3_0 E2E3_0 E2E3_1" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_17_0" type="internal" x="545.44" y="420.89" incLanes=":E3_7_0 D3E3_0 D3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_9_0 :E3_9_1 :E3_11_0 :E3_12_0 :E3_13_0 :E3_13_1"/>
    <junction id=":E3_18_0" type="internal" x="540.89" y="414.56" incLanes=":E3_11_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_19_0" type="internal" x="534.56" y="419.11" incLanes=":E3_15_0 right3E3_0 right3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_9_0 :E3_9_1 :E3_11_0"/>
    <junction id=":E4_16_0" type="internal" x="539.11" y="545.44" incLanes=":E4_3_0 E3E4_0 E3E4_1" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_17_0" type="internal" x="545.44" y="540.89" incLanes=":E4_7_0 D4E4_0 D4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1"/>
    <junction id=":E4_18_0" type="internal" x="540.89" y="534.56" incLanes=":E4_11_0 top4E4_0 top4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_19_0" type="internal" x="534.56" y="539.11" incLanes=":E4_15_0 right4E4_0 right4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_9_0 :E4_9_1 :E4_11_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_9_1" tl="A3" linkIndex="10" dir="s" state="O"/>
    <connection from="A2A3" to="A3left3" fromLane="1" toLane="1" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_8_0" tl="A4" linkIndex="8" dir="r" state="O"/>
    <connection from="A3A4" to="A4top0" fromLane="0" toLane="0" via=":A4_9_0" tl="A4" linkIndex="9" dir="s" state="O"/>
    <connection from="A3A4" to="A4top0" fromLane="1" toLane="1" via=":A4_9_1" tl="A4" linkIndex="10" dir="s" state="O"/>
    <connection from="A3A4" to="A4left4" fromLane="1" toLane="1" via=":A4_11_0" tl="A4" linkIndex="11" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A4A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_12_0" tl="B4" linkIndex="12" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_13_0" tl="B4" linkIndex="13" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_1" tl="B4" linkIndex="14" dir="s" state="o"/>
    <connection from="A4B4" to="B4top1" fromLane="1" toLane="1" via=":B4_15_0" tl="B4" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_5_1" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_7_0" tl="A3" linkIndex="7" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="r" state="O"/>
    <connection from="B3B4" to="B4top1" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="s" state="O"/>
    <connection from="B3B4" to="B4top1" fromLane="1" toLane="1" via=":B4_9_1" tl="B4" linkIndex="10" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_4_0" tl="A4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="0" toLane="0" via=":A4_5_0" tl="A4" linkIndex="5" dir="s" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="1" toLane="1" via=":A4_5_1" tl="A4" linkIndex="6" dir="s" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_7_0" tl="A4" linkIndex="7" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_13_0" tl="C4" linkIndex="13" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_1" tl="C4" linkIndex="14" dir="s" state="o"/>
    <connection from="B4C4" to="C4top2" fromLane="1" toLane="1" via=":C4_15_0" tl="C4" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_12_0" tl="D0" linkIndex="12" dir="r" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_13_0" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_13_1" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="r" state="O"/>
    <connection from="C3C4" to="C4top2" fromLane="0" toLane="0" via=":C4_9_0" tl="C4" linkIndex="9" dir="s" state="O"/>
    <connection from="C3C4" to="C4top2" fromLane="1" toLane="1" via=":C4_9_1" tl="C4" linkIndex="10" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="C4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_1" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_12_0" tl="D4" linkIndex="12" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_13_0" tl="D4" linkIndex="13" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_1" tl="D4" linkIndex="14" dir="s" state="o"/>
    <connection from="C4D4" to="D4top3" fromLane="1" toLane="1" via=":D4_15_0" tl="D4" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_12_0" tl="E0" linkIndex="12" dir="r" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="0" toLane="0" via=":E0_13_0" tl="E0" linkIndex="13" dir="s" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="1" toLane="1" via=":E0_13_1" tl="E0" linkIndex="14" dir="s" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_15_0" tl="E0" linkIndex="15" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="0" toLane="0" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="1" toLane="1" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" tl="E2" linkIndex="12" dir="r" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="0" toLane="0" via=":E2_13_0" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="1" toLane="1" via=":E2_13_1" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="r" state="O"/>
    <connection from="D3D4" to="D4top3" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="s" state="O"/>
    <connection from="D3D4" to="D4top3" fromLane="1" toLane="1" via=":D4_9_1" tl="D4" linkIndex="10" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" tl="E3" linkIndex="12" dir="r" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="0" toLane="0" via=":E3_13_0" tl="E3" linkIndex="13" dir="s" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="1" toLane="1" via=":E3_13_1" tl="E3" linkIndex="14" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_15_0" tl="E3" linkIndex="15" dir="l" state="o"/>
    <connection from="D4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_12_0" tl="E4" linkIndex="12" dir="r" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_13_0" tl="E4" linkIndex="13" dir="s" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_13_1" tl="E4" linkIndex="14" dir="s" state="o"/>
    <connection from="D4E4" to="E4top4" fromLane="1" toLane="1" via=":E4_15_0" tl="E4" linkIndex="15" dir="l" state="o"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="E0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="E0E1" to="E1right1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="E1E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E0" to="E0right0" fromLane="1" toLane="1" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E2" to="E2right2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_1" tl="E2" linkIndex="10" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1" to="E1right1" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E3" to="E3right3" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="r" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_9_0" tl="E3" linkIndex="9" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_1" tl="E3" linkIndex="10" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2" to="E2right2" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E4" to="E4right4" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="O"/>
    <connection from="E3E4" to="E4top4" fromLane="0" toLane="0" via=":E4_9_0" tl="E4" linkIndex="9" dir="s" state="O"/>
    <connection from="E3E4" to="E4top4" fromLane="1" toLane="1" via=":E4_9_1" tl="E4" linkIndex="10" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="E4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_1" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_7_0" tl="D4" linkIndex="7" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E3" to="E3right3" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0E0" fromLane="0" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_1" tl="D0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom4E0" to="E0right0" fromLane="0" toLane="0" via=":E0_8_0" tl="E0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom4E0" to="E0E1" fromLane="0" toLane="0" via=":E0_9_0" tl="E0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom4E0" to="E0E1" fromLane="1" toLane="1" via=":E0_9_1" tl="E0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom4E0" to="E0D0" fromLane="1" toLane="1" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_12_0" tl="A3" linkIndex="12" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_13_0" tl="A3" linkIndex="13" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_13_1" tl="A3" linkIndex="14" dir="s" state="o"/>
    <connection from="left3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_15_0" tl="A3" linkIndex="15" dir="l" state="o"/>
    <connection from="left4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_12_0" tl="A4" linkIndex="12" dir="r" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="0" toLane="0" via=":A4_13_0" tl="A4" linkIndex="13" dir="s" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_13_1" tl="A4" linkIndex="14" dir="s" state="o"/>
    <connection from="left4A4" to="A4top0" fromLane="1" toLane="1" via=":A4_15_0" tl="A4" linkIndex="15" dir="l" state="o"/>
    <connection from="right0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_5_1" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_7_0" tl="E0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="right2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="right3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="s" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_1" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="right3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_7_0" tl="E3" linkIndex="7" dir="l" state="o"/>
    <connection from="right4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="s" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_1" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="right4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_0" tl="E4" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A4" to="A4left4" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A4" to="A4A3" fromLane="0" toLane="0" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A4" to="A4A3" fromLane="1" toLane="1" via=":A4_1_1" tl="A4" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A4" to="A4B4" fromLane="1" toLane="1" via=":A4_3_0" tl="A4" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="top2C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="top3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="top4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="top4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="1" via=":A0_18_0" dir="l" state="m"/>
    <connection from=":A0_18" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="1" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="1" via=":A2_18_0" dir="l" state="m"/>
    <connection from=":A2_18" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="1" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="1" via=":A3_16_0" dir="l" state="m"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A2" fromLane="0" toLane="1" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3left3" fromLane="0" toLane="1" via=":A3_18_0" dir="l" state="m"/>
    <connection from=":A3_18" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_15" to="A3A4" fromLane="0" toLane="1" via=":A3_19_0" dir="l" state="m"/>
    <connection from=":A3_19" to="A3A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="1" via=":A4_16_0" dir="l" state="m"/>
    <connection from=":A4_16" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_4" to="A4top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_5" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_5" to="A4left4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_7" to="A4A3" fromLane="0" toLane="1" via=":A4_17_0" dir="l" state="m"/>
    <connection from=":A4_17" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_9" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_9" to="A4top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_11" to="A4left4" fromLane="0" toLane="1" via=":A4_18_0" dir="l" state="m"/>
    <connection from=":A4_18" to="A4left4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_12" to="A4A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_13" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_13" to="A4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_15" to="A4top0" fromLane="0" toLane="1" via=":A4_19_0" dir="l" state="m"/>
    <connection from=":A4_19" to="A4top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_18_0" dir="l" state="m"/>
    <connection from=":B0_18" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_9" to="B4top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="1" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_15" to="B4top1" fromLane="0" toLane="1" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_18_0" dir="l" state="m"/>
    <connection from=":C0_18" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="1" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_9" to="C4top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="1" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_15" to="C4top2" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_18_0" dir="l" state="m"/>
    <connection from=":D0_18" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_18_0" dir="l" state="m"/>
    <connection from=":D3_18" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_16_0" dir="l" state="m"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="1" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_9" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_9" to="D4top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="1" via=":D4_18_0" dir="l" state="m"/>
    <connection from=":D4_18" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_15" to="D4top3" fromLane="0" toLane="1" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_16_0" dir="l" state="m"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_7" to="E0bottom4" fromLane="0" toLane="1" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_8" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="1" via=":E0_18_0" dir="l" state="m"/>
    <connection from=":E0_18" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="1" via=":E0_19_0" dir="l" state="m"/>
    <connection from=":E0_19" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_18_0" dir="l" state="m"/>
    <connection from=":E1_18" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_18_0" dir="l" state="m"/>
    <connection from=":E2_18" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3right3" fromLane="0" toLane="1" via=":E3_16_0" dir="l" state="m"/>
    <connection from=":E3_16" to="E3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="1" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_8" to="E3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" via=":E3_18_0" dir="l" state="m"/>
    <connection from=":E3_18" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_13" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_13" to="E3right3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="1" via=":E3_19_0" dir="l" state="m"/>
    <connection from=":E3_19" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4right4" fromLane="0" toLane="1" via=":E4_16_0" dir="l" state="m"/>
    <connection from=":E4_16" to="E4right4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="1" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_8" to="E4right4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_9" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_9" to="E4top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="1" via=":E4_18_0" dir="l" state="m"/>
    <connection from=":E4_18" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_13" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_13" to="E4right4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_15" to="E4top4" fromLane="0" toLane="1" via=":E4_19_0" dir="l" state="m"/>
    <connection from=":E4_19" to="E4top4" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
