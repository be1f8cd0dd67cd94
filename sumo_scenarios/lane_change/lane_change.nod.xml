<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight 2 km road running east along y = 0 (edge centre line). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="west" x="0.0" y="0.0" type="priority"/>
    <node id="east" x="2000.0" y="0.0" type="priority"/>
</nodes>
