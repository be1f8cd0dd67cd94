<?xml version="1.0" encoding="UTF-8"?>
<!-- The ego (30 m/s) starts 118 m behind a 20 m/s truck on lane 0 and closes in at
     3-10 m/s (it slows to ~23 m/s for the curve): it reaches the truck inside the curve (arc length 300..1242 m of the
     middle lane), so the overtake happens on the curve. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_car" vClass="passenger" length="5.0" width="1.8" maxSpeed="36.0" speedFactor="1" speedDev="0" sigma="0"/>
    <vType id="truck" vClass="truck" length="12.0" width="2.5" maxSpeed="20.0" speedFactor="1" speedDev="0" sigma="0"/>
    <route id="through" edges="curve"/>
    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" departPos="20" departSpeed="30"/>
    <vehicle id="truck" type="truck" route="through" depart="0" departLane="0" departPos="150" departSpeed="20"/>
</routes>
