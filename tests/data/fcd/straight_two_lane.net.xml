<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 00:26:51 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.x-number value="2"/>
        <grid.y-number value="1"/>
        <grid.x-length value="400"/>
    </grid_network>

    <output>
        <output-file value="straight_two_lane.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="30"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,0.00" origBoundary="0.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="30.00" length="400.00" width="3.50" shape="0.00,-5.25 400.00,-5.25"/>
        <lane id="A0B0_1" index="1" speed="30.00" length="400.00" width="3.50" shape="0.00,-1.75 400.00,-1.75"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="30.00" length="400.00" width="3.50" shape="400.00,5.25 0.00,5.25"/>
        <lane id="B0A0_1" index="1" speed="30.00" length="400.00" width="3.50" shape="400.00,1.75 0.00,1.75"/>
    </edge>

    <junction id="A0" type="dead_end" x="0.00" y="0.00" incLanes="B0A0_0 B0A0_1" intLanes="" shape="0.00,0.00 0.00,7.00 0.00,0.00"/>
    <junction id="B0" type="dead_end" x="400.00" y="0.00" incLanes="A0B0_0 A0B0_1" intLanes="" shape="400.00,0.00 400.00,-7.00 400.00,0.00"/>

</net>
