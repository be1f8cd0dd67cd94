<?xml version="1.0" encoding="UTF-8"?>
<!-- The ego alone on lane 0, for commanded lane changes. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_car" vClass="passenger" length="5.0" width="1.8" maxSpeed="36.0" speedFactor="1" speedDev="0" sigma="0"/>
    <route id="through" edges="road"/>
    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" departPos="20" departSpeed="25"/>
</routes>
