<?xml version="1.0" encoding="UTF-8"?>
<!-- Three 3.5 m lanes, all drivable: lane centres at y = -3.5, 0, +3.5. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="road" from="west" to="east" numLanes="3" speed="33.33" width="3.5" spreadType="center"/>
</edges>
