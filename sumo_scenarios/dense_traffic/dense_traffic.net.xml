<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 00:17:46 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="dense_traffic.nod.xml"/>
        <edge-files value="dense_traffic.edg.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="dense_traffic.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.500000" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.000000,0.000000" convBoundary="0.000000,0.000000,3000.000000,0.000000" origBoundary="0.000000,0.000000,3000.000000,0.000000" projParameter="!"/>

    <edge id="highway" from="west" to="east" priority="-1" spreadType="center">
        <lane id="highway_0" index="0" speed="33.330000" length="3000.000000" width="3.500000" shape="0.000000,-3.500000 3000.000000,-3.500000"/>
        <lane id="highway_1" index="1" speed="33.330000" length="3000.000000" width="3.500000" shape="0.000000,0.000000 3000.000000,0.000000"/>
        <lane id="highway_2" index="2" speed="33.330000" length="3000.000000" width="3.500000" shape="0.000000,3.500000 3000.000000,3.500000"/>
    </edge>

    <junction id="east" type="dead_end" x="3000.000000" y="0.000000" incLanes="highway_0 highway_1 highway_2" intLanes="" shape="3000.000000,-5.250000 3000.000000,5.250000"/>
    <junction id="west" type="dead_end" x="0.000000" y="0.000000" incLanes="" intLanes="" shape="0.000000,5.250000 0.000000,-5.250000"/>

</net>
