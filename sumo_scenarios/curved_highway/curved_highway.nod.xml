<?xml version="1.0" encoding="UTF-8"?>
<!-- 300 m east, a 90 degree left curve of radius 600 m, 300 m north. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="south_west" x="0.0" y="0.0" type="priority"/>
    <node id="north_east" x="900.0" y="900.0" type="priority"/>
</nodes>
