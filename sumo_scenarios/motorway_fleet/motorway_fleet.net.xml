<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 08:43:55 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="motorway_fleet.nod.xml"/>
        <edge-files value="motorway_fleet.edg.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="motorway_fleet.net.xml"/>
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

    <location netOffset="0.000000,0.000000" convBoundary="0.000000,0.000000,5000.000000,0.000000" origBoundary="0.000000,0.000000,5000.000000,0.000000" projParameter="!"/>

    <edge id=":middle_0" function="internal">
        <lane id=":middle_0_0" index="0" speed="33.330000" length="0.100000" width="3.500000" shape="2500.000000,-8.750000 2500.000000,-8.750000"/>
        <lane id=":middle_0_1" index="1" speed="33.330000" length="0.100000" width="3.500000" shape="2500.000000,-5.250000 2500.000000,-5.250000"/>
        <lane id=":middle_0_2" index="2" speed="33.330000" length="0.100000" width="3.500000" shape="2500.000000,-1.750000 2500.000000,-1.750000"/>
    </edge>

    <edge id="motorway_east" from="middle" to="east" priority="-1">
        <lane id="motorway_east_0" index="0" speed="33.330000" length="2500.000000" width="3.500000" shape="2500.000000,-8.750000 5000.000000,-8.750000"/>
        <lane id="motorway_east_1" index="1" speed="33.330000" length="2500.000000" width="3.500000" shape="2500.000000,-5.250000 5000.000000,-5.250000"/>
        <lane id="motorway_east_2" index="2" speed="33.330000" length="2500.000000" width="3.500000" shape="2500.000000,-1.750000 5000.000000,-1.750000"/>
    </edge>
    <edge id="motorway_west" from="west" to="middle" priority="-1">
        <lane id="motorway_west_0" index="0" speed="33.330000" length="2500.000000" width="3.500000" shape="0.000000,-8.750000 2500.000000,-8.750000"/>
        <lane id="motorway_west_1" index="1" speed="33.330000" length="2500.000000" width="3.500000" shape="0.000000,-5.250000 2500.000000,-5.250000"/>
        <lane id="motorway_west_2" index="2" speed="33.330000" length="2500.000000" width="3.500000" shape="0.000000,-1.750000 2500.000000,-1.750000"/>
    </edge>

    <junction id="east" type="dead_end" x="5000.000000" y="0.000000" incLanes="motorway_east_0 motorway_east_1 motorway_east_2" intLanes="" shape="5000.000000,-10.500000 5000.000000,0.000000"/>
    <junction id="middle" type="priority" x="2500.000000" y="0.000000" incLanes="motorway_west_0 motorway_west_1 motorway_west_2" intLanes=":middle_0_0 :middle_0_1 :middle_0_2" shape="2500.000000,0.000000 2500.000000,-10.500000 2500.000000,0.000000">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="west" type="dead_end" x="0.000000" y="0.000000" incLanes="" intLanes="" shape="0.000000,0.000000 0.000000,-10.500000"/>

    <connection from="motorway_west" to="motorway_east" fromLane="0" toLane="0" via=":middle_0_0" dir="s" state="M"/>
    <connection from="motorway_west" to="motorway_east" fromLane="1" toLane="1" via=":middle_0_1" dir="s" state="M"/>
    <connection from="motorway_west" to="motorway_east" fromLane="2" toLane="2" via=":middle_0_2" dir="s" state="M"/>

    <connection from=":middle_0" to="motorway_east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":middle_0" to="motorway_east" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":middle_0" to="motorway_east" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
