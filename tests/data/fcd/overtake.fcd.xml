<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 00:26:52 by Eclipse SUMO sumo Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="straight_two_lane.net.xml"/>
        <route-files value="overtake.rou.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <fcd-output value="overtake.fcd.xml"/>
        <fcd-output.attributes value="x,y,angle,speed,pos,lane,posLat,acceleration"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="10"/>
        <step-length value="0.1"/>
    </time>

    <processing>
        <lanechange.duration value="3"/>
        <default.speeddev value="0"/>
    </processing>

    <report>
        <no-step-log value="true"/>
    </report>

    <random_number>
        <seed value="42"/>
    </random_number>

</configuration>
-->

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="ego" x="10.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="10.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="100.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="100.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.100">
        <vehicle id="ego" x="12.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="12.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="101.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="101.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.200">
        <vehicle id="ego" x="15.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="15.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="103.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="103.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.300">
        <vehicle id="ego" x="17.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="17.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="104.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="104.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.400">
        <vehicle id="ego" x="20.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="20.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="106.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="106.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.500">
        <vehicle id="ego" x="22.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="22.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="107.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="107.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.600">
        <vehicle id="ego" x="25.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="25.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="109.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="109.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.700">
        <vehicle id="ego" x="27.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="27.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="110.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="110.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.800">
        <vehicle id="ego" x="30.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="30.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="112.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="112.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="0.900">
        <vehicle id="ego" x="32.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="32.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="113.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="113.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="ego" x="35.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="35.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="115.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="115.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.100">
        <vehicle id="ego" x="37.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="37.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="116.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="116.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.200">
        <vehicle id="ego" x="40.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="40.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="118.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="118.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.300">
        <vehicle id="ego" x="42.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="42.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="119.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="119.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.400">
        <vehicle id="ego" x="45.000000" y="-5.250000" angle="90.000000" speed="25.000000" pos="45.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="121.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="121.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.500">
        <vehicle id="ego" x="47.500000" y="-5.250000" angle="90.000000" speed="25.000000" pos="47.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="leader" x="122.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="122.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.600">
        <vehicle id="ego" x="49.985446" y="-5.250000" angle="90.000000" speed="24.854462" pos="49.985446" lane="A0B0_0" acceleration="-1.455385" posLat="0.000000"/>
        <vehicle id="leader" x="124.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="124.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.700">
        <vehicle id="ego" x="52.455658" y="-5.250000" angle="90.000000" speed="24.702118" pos="52.455658" lane="A0B0_0" acceleration="-1.523437" posLat="0.000000"/>
        <vehicle id="leader" x="125.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="125.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.800">
        <vehicle id="ego" x="54.910710" y="-5.250000" angle="90.000000" speed="24.550522" pos="54.910710" lane="A0B0_0" acceleration="-1.515956" posLat="0.000000"/>
        <vehicle id="leader" x="127.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="127.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="1.900">
        <vehicle id="ego" x="57.350840" y="-5.250000" angle="90.000000" speed="24.401295" pos="57.350840" lane="A0B0_0" acceleration="-1.492269" posLat="0.000000"/>
        <vehicle id="leader" x="128.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="128.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="ego" x="59.776207" y="-5.250000" angle="90.000000" speed="24.253676" pos="59.776207" lane="A0B0_0" acceleration="-1.476190" posLat="0.000000"/>
        <vehicle id="leader" x="130.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="130.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="390.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="10.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.100">
        <vehicle id="ego" x="62.186887" y="-5.250000" angle="90.000000" speed="24.106792" pos="62.186887" lane="A0B0_0" acceleration="-1.468837" posLat="0.000000"/>
        <vehicle id="leader" x="131.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="131.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="388.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="11.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.200">
        <vehicle id="ego" x="64.583111" y="-5.250000" angle="90.000000" speed="23.962240" pos="64.583111" lane="A0B0_0" acceleration="-1.445523" posLat="0.000000"/>
        <vehicle id="leader" x="133.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="133.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="387.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="13.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.300">
        <vehicle id="ego" x="66.965060" y="-5.250000" angle="90.000000" speed="23.819498" pos="66.965060" lane="A0B0_0" acceleration="-1.427419" posLat="0.000000"/>
        <vehicle id="leader" x="134.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="134.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="385.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="14.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.400">
        <vehicle id="ego" x="69.332785" y="-5.250000" angle="90.000000" speed="23.677248" pos="69.332785" lane="A0B0_0" acceleration="-1.422500" posLat="0.000000"/>
        <vehicle id="leader" x="136.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="136.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="384.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="16.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.500">
        <vehicle id="ego" x="71.686515" y="-5.250000" angle="90.000000" speed="23.537293" pos="71.686515" lane="A0B0_0" acceleration="-1.399556" posLat="0.000000"/>
        <vehicle id="leader" x="137.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="137.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="382.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="17.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.600">
        <vehicle id="ego" x="74.026473" y="-5.250000" angle="90.000000" speed="23.399588" pos="74.026473" lane="A0B0_0" acceleration="-1.377049" posLat="0.000000"/>
        <vehicle id="leader" x="139.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="139.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="381.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="19.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.700">
        <vehicle id="ego" x="76.352662" y="-5.250000" angle="90.000000" speed="23.261890" pos="76.352662" lane="A0B0_0" acceleration="-1.376982" posLat="0.000000"/>
        <vehicle id="leader" x="140.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="140.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="379.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="20.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.800">
        <vehicle id="ego" x="78.665307" y="-5.250000" angle="90.000000" speed="23.126449" pos="78.665307" lane="A0B0_0" acceleration="-1.354408" posLat="0.000000"/>
        <vehicle id="leader" x="142.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="142.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="378.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="22.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="2.900">
        <vehicle id="ego" x="80.964630" y="-5.250000" angle="90.000000" speed="22.993228" pos="80.964630" lane="A0B0_0" acceleration="-1.332205" posLat="0.000000"/>
        <vehicle id="leader" x="143.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="143.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="376.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="23.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="ego" x="83.250703" y="-5.250000" angle="90.000000" speed="22.860728" pos="83.250703" lane="A0B0_0" acceleration="-1.325000" posLat="0.000000"/>
        <vehicle id="leader" x="145.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="145.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="375.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="25.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.100">
        <vehicle id="ego" x="85.523674" y="-5.250000" angle="90.000000" speed="22.729716" pos="85.523674" lane="A0B0_0" acceleration="-1.310121" posLat="0.000000"/>
        <vehicle id="leader" x="146.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="146.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="373.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="26.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.200">
        <vehicle id="ego" x="87.783763" y="-5.250000" angle="90.000000" speed="22.600888" pos="87.783763" lane="A0B0_0" acceleration="-1.288286" posLat="0.000000"/>
        <vehicle id="leader" x="148.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="148.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="372.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="28.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.300">
        <vehicle id="ego" x="90.031140" y="-5.250000" angle="90.000000" speed="22.473769" pos="90.031140" lane="A0B0_0" acceleration="-1.271186" posLat="0.000000"/>
        <vehicle id="leader" x="149.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="149.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="370.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="29.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.400">
        <vehicle id="ego" x="92.265850" y="-5.250000" angle="90.000000" speed="22.347095" pos="92.265850" lane="A0B0_0" acceleration="-1.266741" posLat="0.000000"/>
        <vehicle id="leader" x="151.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="151.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="369.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="31.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.500">
        <vehicle id="ego" x="94.488106" y="-5.250000" angle="90.000000" speed="22.222568" pos="94.488106" lane="A0B0_0" acceleration="-1.245270" posLat="0.000000"/>
        <vehicle id="leader" x="152.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="152.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="367.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="32.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.600">
        <vehicle id="ego" x="96.698121" y="-5.250000" angle="90.000000" speed="22.100151" pos="96.698121" lane="A0B0_0" acceleration="-1.224164" posLat="0.000000"/>
        <vehicle id="leader" x="154.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="154.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="366.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="34.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.700">
        <vehicle id="ego" x="98.895981" y="-5.250000" angle="90.000000" speed="21.978600" pos="98.895981" lane="A0B0_0" acceleration="-1.215517" posLat="0.000000"/>
        <vehicle id="leader" x="155.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="155.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="364.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="35.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.800">
        <vehicle id="ego" x="101.081809" y="-5.250000" angle="90.000000" speed="21.858279" pos="101.081809" lane="A0B0_0" acceleration="-1.203207" posLat="0.000000"/>
        <vehicle id="leader" x="157.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="157.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="363.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="37.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="3.900">
        <vehicle id="ego" x="103.255813" y="-5.250000" angle="90.000000" speed="21.740033" pos="103.255813" lane="A0B0_0" acceleration="-1.182462" posLat="0.000000"/>
        <vehicle id="leader" x="158.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="158.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="361.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="38.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="ego" x="105.418195" y="-5.250000" angle="90.000000" speed="21.623825" pos="105.418195" lane="A0B0_0" acceleration="-1.162075" posLat="0.000000"/>
        <vehicle id="leader" x="160.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="160.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="360.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="40.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.100">
        <vehicle id="ego" x="107.568999" y="-5.250000" angle="90.000000" speed="21.508036" pos="107.568999" lane="A0B0_0" acceleration="-1.157895" posLat="0.000000"/>
        <vehicle id="leader" x="161.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="161.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="358.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="41.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.200">
        <vehicle id="ego" x="109.708385" y="-5.250000" angle="90.000000" speed="21.393860" pos="109.708385" lane="A0B0_0" acceleration="-1.141761" posLat="0.000000"/>
        <vehicle id="leader" x="163.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="163.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="357.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="43.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.300">
        <vehicle id="ego" x="111.836553" y="-5.250000" angle="90.000000" speed="21.281687" pos="111.836553" lane="A0B0_0" acceleration="-1.121730" posLat="0.000000"/>
        <vehicle id="leader" x="164.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="164.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="355.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="44.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.400">
        <vehicle id="ego" x="113.953702" y="-5.250000" angle="90.000000" speed="21.171482" pos="113.953702" lane="A0B0_0" acceleration="-1.102050" posLat="0.000000"/>
        <vehicle id="leader" x="166.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="166.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="354.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="46.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.500">
        <vehicle id="ego" x="116.059868" y="-5.250000" angle="90.000000" speed="21.061660" pos="116.059868" lane="A0B0_0" acceleration="-1.098214" posLat="0.000000"/>
        <vehicle id="leader" x="167.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="167.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="352.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="47.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.600">
        <vehicle id="ego" x="118.155209" y="-5.250000" angle="90.000000" speed="20.953416" pos="118.155209" lane="A0B0_0" acceleration="-1.082439" posLat="0.000000"/>
        <vehicle id="leader" x="169.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="169.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="351.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="49.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.700">
        <vehicle id="ego" x="120.239920" y="-5.250000" angle="90.000000" speed="20.847105" pos="120.239920" lane="A0B0_0" acceleration="-1.063110" posLat="0.000000"/>
        <vehicle id="leader" x="170.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="170.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="349.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="50.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.800">
        <vehicle id="ego" x="122.314189" y="-5.250000" angle="90.000000" speed="20.742693" pos="122.314189" lane="A0B0_0" acceleration="-1.044126" posLat="0.000000"/>
        <vehicle id="leader" x="172.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="172.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="348.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="52.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="4.900">
        <vehicle id="ego" x="124.378095" y="-5.250000" angle="90.000000" speed="20.639057" pos="124.378095" lane="A0B0_0" acceleration="-1.036364" posLat="0.000000"/>
        <vehicle id="leader" x="173.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="173.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="346.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="53.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="ego" x="126.431748" y="-5.250000" angle="90.000000" speed="20.536528" pos="126.431748" lane="A0B0_0" acceleration="-1.025283" posLat="0.000000"/>
        <vehicle id="leader" x="175.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="175.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="345.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="55.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.100">
        <vehicle id="ego" x="128.475334" y="-5.250000" angle="90.000000" speed="20.435864" pos="128.475334" lane="A0B0_0" acceleration="-1.006641" posLat="0.000000"/>
        <vehicle id="leader" x="176.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="176.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="343.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="56.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.200">
        <vehicle id="ego" x="130.509037" y="-5.250000" angle="90.000000" speed="20.337030" pos="130.509037" lane="A0B0_0" acceleration="-0.988339" posLat="0.000000"/>
        <vehicle id="leader" x="178.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="178.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="342.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="58.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.300">
        <vehicle id="ego" x="132.533018" y="-5.250000" angle="90.000000" speed="20.239808" pos="132.533018" lane="A0B0_0" acceleration="-0.972222" posLat="0.000000"/>
        <vehicle id="leader" x="179.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="179.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="340.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="59.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.400">
        <vehicle id="ego" x="134.547295" y="-5.250000" angle="90.000000" speed="20.142774" pos="134.547295" lane="A0B0_0" acceleration="-0.970335" posLat="0.000000"/>
        <vehicle id="leader" x="181.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="181.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="339.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="61.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.500">
        <vehicle id="ego" x="136.552049" y="-5.250000" angle="90.000000" speed="20.047538" pos="136.552049" lane="A0B0_0" acceleration="-0.952366" posLat="0.000000"/>
        <vehicle id="leader" x="182.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="182.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="337.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="62.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.600">
        <vehicle id="ego" x="138.547456" y="-5.133333" angle="89.333333" speed="19.954065" pos="138.547456" lane="A0B0_0" acceleration="-0.934729" posLat="0.116667"/>
        <vehicle id="leader" x="184.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="184.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="336.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="64.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.700">
        <vehicle id="ego" x="140.533688" y="-5.016667" angle="88.666667" speed="19.862323" pos="140.533688" lane="A0B0_0" acceleration="-0.917419" posLat="0.233333"/>
        <vehicle id="leader" x="185.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="185.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="334.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="65.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.800">
        <vehicle id="ego" x="142.510864" y="-4.900000" angle="88.000000" speed="19.771757" pos="142.510864" lane="A0B0_0" acceleration="-0.905660" posLat="0.350000"/>
        <vehicle id="leader" x="187.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="187.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="333.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="67.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="5.900">
        <vehicle id="ego" x="144.479036" y="-4.783333" angle="87.333333" speed="19.681724" pos="144.479036" lane="A0B0_0" acceleration="-0.900332" posLat="0.466667"/>
        <vehicle id="leader" x="188.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="188.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="331.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="68.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="ego" x="146.438375" y="-4.666667" angle="86.666667" speed="19.593389" pos="146.438375" lane="A0B0_0" acceleration="-0.883344" posLat="0.583333"/>
        <vehicle id="leader" x="190.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="190.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="330.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="70.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.100">
        <vehicle id="ego" x="148.389047" y="-4.550000" angle="86.000000" speed="19.506722" pos="148.389047" lane="A0B0_0" acceleration="-0.866677" posLat="0.700000"/>
        <vehicle id="leader" x="191.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="191.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="328.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="71.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.200">
        <vehicle id="ego" x="150.331216" y="-4.433333" angle="85.333333" speed="19.421689" pos="150.331216" lane="A0B0_0" acceleration="-0.850325" posLat="0.816667"/>
        <vehicle id="leader" x="193.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="193.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="327.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="73.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.300">
        <vehicle id="ego" x="152.265020" y="-4.316667" angle="84.666667" speed="19.338035" pos="152.265020" lane="A0B0_0" acceleration="-0.836538" posLat="0.933333"/>
        <vehicle id="leader" x="194.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="194.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="325.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="74.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.400">
        <vehicle id="ego" x="154.190481" y="-4.200000" angle="84.000000" speed="19.254612" pos="154.190481" lane="A0B0_0" acceleration="-0.834238" posLat="1.050000"/>
        <vehicle id="leader" x="196.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="196.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="324.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="76.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.500">
        <vehicle id="ego" x="156.107760" y="-4.083333" angle="83.333333" speed="19.172792" pos="156.107760" lane="A0B0_0" acceleration="-0.818195" posLat="1.166667"/>
        <vehicle id="leader" x="197.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="197.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="322.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="77.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.600">
        <vehicle id="ego" x="158.017015" y="-3.966667" angle="82.666667" speed="19.092546" pos="158.017015" lane="A0B0_0" acceleration="-0.802460" posLat="1.283333"/>
        <vehicle id="leader" x="199.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="199.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="321.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="79.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.700">
        <vehicle id="ego" x="159.918399" y="-3.850000" angle="82.000000" speed="19.013843" pos="159.918399" lane="A0B0_0" acceleration="-0.787028" posLat="1.400000"/>
        <vehicle id="leader" x="200.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="200.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="319.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="80.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.800">
        <vehicle id="ego" x="161.812064" y="-3.733333" angle="81.333333" speed="18.936654" pos="161.812064" lane="A0B0_0" acceleration="-0.771893" posLat="1.516667"/>
        <vehicle id="leader" x="202.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="202.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="318.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="82.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="6.900">
        <vehicle id="ego" x="163.698083" y="-3.616667" angle="80.666667" speed="18.860183" pos="163.698083" lane="A0B0_0" acceleration="-0.764706" posLat="1.633333"/>
        <vehicle id="leader" x="203.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="203.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="316.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="83.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="ego" x="165.576532" y="-3.500000" angle="80.000000" speed="18.784494" pos="165.576532" lane="A0B0_0" acceleration="-0.756899" posLat="1.750000"/>
        <vehicle id="leader" x="205.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="205.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="315.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="85.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.100">
        <vehicle id="ego" x="167.447561" y="-3.383333" angle="80.666667" speed="18.710288" pos="167.447561" lane="A0B0_1" acceleration="-0.742058" posLat="-1.633333"/>
        <vehicle id="leader" x="206.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="206.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="313.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="86.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.200">
        <vehicle id="ego" x="169.311315" y="-3.266667" angle="81.333333" speed="18.637537" pos="169.311315" lane="A0B0_1" acceleration="-0.727507" posLat="-1.516667"/>
        <vehicle id="leader" x="208.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="208.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="312.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="88.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.300">
        <vehicle id="ego" x="171.167936" y="-3.150000" angle="82.000000" speed="18.566213" pos="171.167936" lane="A0B0_1" acceleration="-0.713243" posLat="-1.400000"/>
        <vehicle id="leader" x="209.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="209.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="310.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="89.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.400">
        <vehicle id="ego" x="173.017565" y="-3.033333" angle="82.666667" speed="18.496287" pos="173.017565" lane="A0B0_1" acceleration="-0.699257" posLat="-1.283333"/>
        <vehicle id="leader" x="211.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="211.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="309.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="91.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.500">
        <vehicle id="ego" x="174.860293" y="-2.916667" angle="83.333333" speed="18.427287" pos="174.860293" lane="A0B0_1" acceleration="-0.690000" posLat="-1.166667"/>
        <vehicle id="leader" x="212.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="212.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="307.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="92.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.600">
        <vehicle id="ego" x="176.696167" y="-2.800000" angle="84.000000" speed="18.358741" pos="176.696167" lane="A0B0_1" acceleration="-0.685457" posLat="-1.050000"/>
        <vehicle id="leader" x="214.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="214.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="306.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="94.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.700">
        <vehicle id="ego" x="178.525324" y="-2.683333" angle="84.666667" speed="18.291567" pos="178.525324" lane="A0B0_1" acceleration="-0.671748" posLat="-0.933333"/>
        <vehicle id="leader" x="215.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="215.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="304.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="95.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.800">
        <vehicle id="ego" x="180.380481" y="-2.566667" angle="85.333333" speed="18.551567" pos="180.380481" lane="A0B0_1" acceleration="2.600000" posLat="-0.816667"/>
        <vehicle id="leader" x="217.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="217.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="303.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="97.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="7.900">
        <vehicle id="ego" x="182.261637" y="-2.450000" angle="86.000000" speed="18.811567" pos="182.261637" lane="A0B0_1" acceleration="2.600000" posLat="-0.700000"/>
        <vehicle id="leader" x="218.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="218.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="301.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="98.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="ego" x="184.168794" y="-2.333333" angle="86.666667" speed="19.071567" pos="184.168794" lane="A0B0_1" acceleration="2.600000" posLat="-0.583333"/>
        <vehicle id="leader" x="220.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="220.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="300.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="100.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.100">
        <vehicle id="ego" x="186.101951" y="-2.216667" angle="87.333333" speed="19.331567" pos="186.101951" lane="A0B0_1" acceleration="2.600000" posLat="-0.466667"/>
        <vehicle id="leader" x="221.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="221.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="298.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="101.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.200">
        <vehicle id="ego" x="188.061107" y="-2.100000" angle="88.000000" speed="19.591567" pos="188.061107" lane="A0B0_1" acceleration="2.600000" posLat="-0.350000"/>
        <vehicle id="leader" x="223.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="223.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="297.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="103.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.300">
        <vehicle id="ego" x="190.046264" y="-1.983333" angle="88.666667" speed="19.851567" pos="190.046264" lane="A0B0_1" acceleration="2.600000" posLat="-0.233333"/>
        <vehicle id="leader" x="224.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="224.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="295.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="104.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.400">
        <vehicle id="ego" x="192.057421" y="-1.866667" angle="89.333333" speed="20.111567" pos="192.057421" lane="A0B0_1" acceleration="2.600000" posLat="-0.116667"/>
        <vehicle id="leader" x="226.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="226.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="294.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="106.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.500">
        <vehicle id="ego" x="194.094577" y="-1.750000" angle="90.000000" speed="20.371567" pos="194.094577" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="227.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="227.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="292.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="107.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.600">
        <vehicle id="ego" x="196.157734" y="-1.750000" angle="90.000000" speed="20.631567" pos="196.157734" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="229.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="229.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="291.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="109.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.700">
        <vehicle id="ego" x="198.246891" y="-1.750000" angle="90.000000" speed="20.891567" pos="198.246891" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="230.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="230.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="289.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="110.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.800">
        <vehicle id="ego" x="200.362047" y="-1.750000" angle="90.000000" speed="21.151567" pos="200.362047" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="232.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="232.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="288.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="112.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="8.900">
        <vehicle id="ego" x="202.503204" y="-1.750000" angle="90.000000" speed="21.411567" pos="202.503204" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="233.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="233.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="286.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="113.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="ego" x="204.670360" y="-1.750000" angle="90.000000" speed="21.671567" pos="204.670360" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="235.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="235.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="285.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="115.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.100">
        <vehicle id="ego" x="206.863517" y="-1.750000" angle="90.000000" speed="21.931567" pos="206.863517" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="236.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="236.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="283.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="116.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.200">
        <vehicle id="ego" x="209.082674" y="-1.750000" angle="90.000000" speed="22.191567" pos="209.082674" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="238.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="238.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="282.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="118.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.300">
        <vehicle id="ego" x="211.327830" y="-1.750000" angle="90.000000" speed="22.451567" pos="211.327830" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="239.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="239.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="280.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="119.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.400">
        <vehicle id="ego" x="213.598987" y="-1.750000" angle="90.000000" speed="22.711567" pos="213.598987" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="241.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="241.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="279.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="121.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.500">
        <vehicle id="ego" x="215.896144" y="-1.750000" angle="90.000000" speed="22.971567" pos="215.896144" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="242.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="242.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="277.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="122.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.600">
        <vehicle id="ego" x="218.219300" y="-1.750000" angle="90.000000" speed="23.231567" pos="218.219300" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="244.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="244.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="276.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="124.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.700">
        <vehicle id="ego" x="220.568457" y="-1.750000" angle="90.000000" speed="23.491567" pos="220.568457" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="245.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="245.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="274.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="125.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.800">
        <vehicle id="ego" x="222.943614" y="-1.750000" angle="90.000000" speed="23.751567" pos="222.943614" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="247.000000" y="-5.250000" angle="90.000000" speed="15.000000" pos="247.000000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="273.000000" y="1.750000" angle="270.000000" speed="15.000000" pos="127.000000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
    <timestep time="9.900">
        <vehicle id="ego" x="225.344770" y="-1.750000" angle="90.000000" speed="24.011567" pos="225.344770" lane="A0B0_1" acceleration="2.600000" posLat="0.000000"/>
        <vehicle id="leader" x="248.500000" y="-5.250000" angle="90.000000" speed="15.000000" pos="248.500000" lane="A0B0_0" acceleration="0.000000" posLat="0.000000"/>
        <vehicle id="oncoming" x="271.500000" y="1.750000" angle="270.000000" speed="15.000000" pos="128.500000" lane="B0A0_1" acceleration="0.000000" posLat="0.000000"/>
    </timestep>
</fcd-export>
