<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane 0 is a shoulder closed to all traffic, so the drivable lanes are 1..3:
     the controller must read permissions instead of assuming lane 0 is drivable. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="highway" from="west" to="east" numLanes="4" speed="33.33" spreadType="center">
        <lane index="0" width="3.0" disallow="all"/>
        <lane index="1" width="3.5"/>
        <lane index="2" width="3.5"/>
        <lane index="3" width="3.5"/>
    </edge>
</edges>
