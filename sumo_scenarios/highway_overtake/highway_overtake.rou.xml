<?xml version="1.0" encoding="UTF-8"?>
<!-- The ego starts 100 m behind a 20 m/s truck on the rightmost drivable lane (1).
     speedFactor 1, speedDev 0 and sigma 0 make every run identical. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_car" vClass="passenger" length="5.0" width="1.8" maxSpeed="36.0" speedFactor="1" speedDev="0" sigma="0"/>
    <vType id="car" vClass="passenger" length="5.0" width="1.8" maxSpeed="30.0" speedFactor="1" speedDev="0" sigma="0"/>
    <vType id="truck" vClass="truck" length="12.0" width="2.5" maxSpeed="20.0" speedFactor="1" speedDev="0" sigma="0"/>
    <route id="through" edges="highway"/>
    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="1" departPos="20" departSpeed="30"/>
    <vehicle id="truck" type="truck" route="through" depart="0" departLane="1" departPos="132" departSpeed="20"/>
    <vehicle id="car_middle" type="car" route="through" depart="0" departLane="2" departPos="900" departSpeed="30"/>
    <vehicle id="car_left" type="car" route="through" depart="0" departLane="3" departPos="1500" departSpeed="30"/>
</routes>
