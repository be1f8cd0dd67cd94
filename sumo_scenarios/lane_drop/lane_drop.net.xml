<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 06:39:19 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lane_drop.nod.xml"/>
        <edge-files value="lane_drop.edg.xml"/>
        <connection-files value="lane_drop.con.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="lane_drop.net.xml"/>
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

    <location netOffset="0.000000,0.000000" convBoundary="0.000000,0.000000,2000.000000,0.000000" origBoundary="0.000000,0.000000,2000.000000,0.000000" projParameter="!"/>

    <edge id=":drop_0" function="internal">
        <lane id=":drop_0_0" index="0" speed="27.780000" length="8.000000" width="3.500000" shape="996.000000,-5.250000 1004.000000,-5.250000"/>
        <lane id=":drop_0_1" index="1" speed="27.780000" length="8.000000" width="3.500000" shape="996.000000,-1.750000 1004.000000,-1.750000"/>
    </edge>

    <edge id="three_lanes" from="west" to="drop" priority="-1">
        <lane id="three_lanes_0" index="0" speed="27.780000" length="996.000000" width="3.500000" shape="0.000000,-8.750000 996.000000,-8.750000"/>
        <lane id="three_lanes_1" index="1" speed="27.780000" length="996.000000" width="3.500000" shape="0.000000,-5.250000 996.000000,-5.250000"/>
        <lane id="three_lanes_2" index="2" speed="27.780000" length="996.000000" width="3.500000" shape="0.000000,-1.750000 996.000000,-1.750000"/>
    </edge>
    <edge id="two_lanes" from="drop" to="east" priority="-1">
        <lane id="two_lanes_0" index="0" speed="27.780000" length="996.000000" width="3.500000" shape="1004.000000,-5.250000 2000.000000,-5.250000"/>
        <lane id="two_lanes_1" index="1" speed="27.780000" length="996.000000" width="3.500000" shape="1004.000000,-1.750000 2000.000000,-1.750000"/>
    </edge>

    <junction id="drop" type="priority" x="1000.000000" y="0.000000" incLanes="three_lanes_0 three_lanes_1 three_lanes_2" intLanes=":drop_0_0 :drop_0_1" shape="1004.000000,0.000000 1004.000000,-7.000000 1000.955690,-7.907407 999.044310,-9.592593 997.805388,-10.240741 996.000000,-10.500000 996.000000,0.000000">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east" type="dead_end" x="2000.000000" y="0.000000" incLanes="two_lanes_0 two_lanes_1" intLanes="" shape="2000.000000,-7.000000 2000.000000,0.000000"/>
    <junction id="west" type="dead_end" x="0.000000" y="0.000000" incLanes="" intLanes="" shape="0.000000,0.000000 0.000000,-10.500000"/>

    <connection from="three_lanes" to="two_lanes" fromLane="1" toLane="0" via=":drop_0_0" dir="s" state="M"/>
    <connection from="three_lanes" to="two_lanes" fromLane="2" toLane="1" via=":drop_0_1" dir="s" state="M"/>

    <connection from=":drop_0" to="two_lanes" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":drop_0" to="two_lanes" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
