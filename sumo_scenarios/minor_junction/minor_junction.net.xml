<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 08:49:59 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="minor_junction.nod.xml"/>
        <edge-files value="minor_junction.edg.xml"/>
        <connection-files value="minor_junction.con.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="minor_junction.net.xml"/>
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

    <location netOffset="0.000000,0.000000" convBoundary="0.000000,-300.000000,900.000000,0.000000" origBoundary="0.000000,-300.000000,900.000000,0.000000" projParameter="!"/>

    <edge id=":j_0" function="internal">
        <lane id=":j_0_0" index="0" speed="6.616355" length="9.273327" width="3.500000" shape="401.750000,-7.500000 402.109375,-4.984375 403.187500,-3.187500 404.984375,-2.109375 407.500000,-1.750000"/>
    </edge>
    <edge id=":j_1" function="internal">
        <lane id=":j_1_0" index="0" speed="27.780000" length="11.500000" width="3.500000" shape="396.000000,-1.750000 407.500000,-1.750000"/>
    </edge>

    <edge id="main_in" from="w" to="j" priority="3">
        <lane id="main_in_0" index="0" speed="27.780000" length="396.000000" width="3.500000" shape="0.000000,-1.750000 396.000000,-1.750000"/>
    </edge>
    <edge id="main_out" from="j" to="e" priority="3">
        <lane id="main_out_0" index="0" speed="27.780000" length="492.500000" width="3.500000" shape="407.500000,-1.750000 900.000000,-1.750000"/>
    </edge>
    <edge id="side" from="s" to="j" priority="1">
        <lane id="side_0" index="0" speed="27.780000" length="292.500000" width="3.500000" shape="401.750000,-300.000000 401.750000,-7.500000"/>
    </edge>

    <junction id="e" type="dead_end" x="900.000000" y="0.000000" incLanes="main_out_0" intLanes="" shape="900.000000,-3.500000 900.000000,0.000000"/>
    <junction id="j" type="priority" x="400.000000" y="0.000000" incLanes="side_0 main_in_0" intLanes=":j_0_0 :j_1_0" shape="407.500000,0.000000 407.500000,-3.500000 405.277778,-3.944444 404.500000,-4.500000 403.944444,-5.277778 403.611111,-6.277778 403.500000,-7.500000 400.000000,-7.500000 399.555556,-5.277778 399.000000,-4.500000 398.222222,-3.944444 397.222222,-3.611111 396.000000,-3.500000 396.000000,0.000000">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="400.000000" y="-300.000000" incLanes="" intLanes="" shape="400.000000,-300.000000 403.500000,-300.000000"/>
    <junction id="w" type="dead_end" x="0.000000" y="0.000000" incLanes="" intLanes="" shape="0.000000,0.000000 0.000000,-3.500000"/>

    <connection from="main_in" to="main_out" fromLane="0" toLane="0" via=":j_1_0" dir="s" state="M"/>
    <connection from="side" to="main_out" fromLane="0" toLane="0" via=":j_0_0" dir="r" state="m"/>

    <connection from=":j_0" to="main_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j_1" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
