<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 06:39:20 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ramp_meter.nod.xml"/>
        <edge-files value="ramp_meter.edg.xml"/>
        <connection-files value="ramp_meter.con.xml"/>
        <tllogic-files value="ramp_meter.tll.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="ramp_meter.net.xml"/>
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

    <location netOffset="0.000000,0.000000" convBoundary="0.000000,-82.765498,1700.000000,0.000000" origBoundary="0.000000,-82.765498,1700.000000,0.000000" projParameter="!"/>

    <edge id=":accel_end_0" function="internal">
        <lane id=":accel_end_0_0" index="0" speed="27.780000" length="8.000000" width="3.500000" shape="846.000000,-5.250000 854.000000,-5.250000"/>
        <lane id=":accel_end_0_1" index="1" speed="27.780000" length="8.000000" width="3.500000" shape="846.000000,-1.750000 854.000000,-1.750000"/>
    </edge>
    <edge id=":merge_0" function="internal">
        <lane id=":merge_0_0" index="0" speed="27.780000" length="3.000000" width="3.500000" shape="598.500000,-5.250000 601.500000,-5.250000"/>
        <lane id=":merge_0_1" index="1" speed="27.780000" length="3.000000" width="3.500000" shape="598.500000,-1.750000 601.500000,-1.750000"/>
    </edge>
    <edge id=":merge_2" function="internal">
        <lane id=":merge_2_0" index="0" speed="25.000000" length="3.000000" width="3.500000" shape="598.500000,-8.750000 601.500000,-8.750000"/>
    </edge>
    <edge id=":meter_0" function="internal">
        <lane id=":meter_0_0" index="0" speed="19.445000" length="0.100000" width="3.500000" shape="339.845711,-45.633012 339.845711,-45.633012"/>
    </edge>

    <edge id="accel" from="merge" to="accel_end" priority="-1">
        <lane id="accel_0" index="0" speed="27.780000" length="244.500000" width="3.500000" acceleration="1" shape="601.500000,-8.750000 846.000000,-8.750000"/>
        <lane id="accel_1" index="1" speed="27.780000" length="244.500000" width="3.500000" shape="601.500000,-5.250000 846.000000,-5.250000"/>
        <lane id="accel_2" index="2" speed="27.780000" length="244.500000" width="3.500000" shape="601.500000,-1.750000 846.000000,-1.750000"/>
    </edge>
    <edge id="motorway_in" from="west" to="merge" priority="-1">
        <lane id="motorway_in_0" index="0" speed="27.780000" length="598.500000" width="3.500000" shape="0.000000,-5.250000 598.500000,-5.250000"/>
        <lane id="motorway_in_1" index="1" speed="27.780000" length="598.500000" width="3.500000" shape="0.000000,-1.750000 598.500000,-1.750000"/>
    </edge>
    <edge id="motorway_out" from="accel_end" to="east" priority="-1">
        <lane id="motorway_out_0" index="0" speed="27.780000" length="846.000000" width="3.500000" shape="854.000000,-5.250000 1700.000000,-5.250000"/>
        <lane id="motorway_out_1" index="1" speed="27.780000" length="846.000000" width="3.500000" shape="854.000000,-1.750000 1700.000000,-1.750000"/>
    </edge>
    <edge id="ramp_in" from="ramp_start" to="meter" priority="-1" shape="194.503904,-82.765498 199.333533,-81.471403 204.163163,-80.177308 208.992792,-78.883213 213.822421,-77.589117 218.652050,-76.295022 223.481679,-75.000927 228.311308,-73.706832 233.140937,-72.412737 237.970566,-71.118641 242.800196,-69.824546 247.629825,-68.530451 252.459454,-67.236356 257.289083,-65.942260 262.118712,-64.648165 266.948341,-63.354070 271.777970,-62.059975 276.607600,-60.765880 281.437229,-59.471784 286.266858,-58.177689 291.096487,-56.883594 295.926116,-55.589499 300.755745,-54.295403 305.585374,-53.001308 310.415003,-51.707213 315.244633,-50.413118 320.074262,-49.119022 324.903891,-47.824927 329.733520,-46.530832 334.563149,-45.236737 339.392778,-43.942642">
        <lane id="ramp_in_0" index="0" speed="16.670000" length="150.000000" width="3.500000" shape="194.956837,-84.455868 199.786466,-83.161773 204.616096,-81.867678 209.445725,-80.573583 214.275354,-79.279487 219.104983,-77.985392 223.934612,-76.691297 228.764241,-75.397202 233.593870,-74.103107 238.423499,-72.809011 243.253129,-71.514916 248.082758,-70.220821 252.912387,-68.926726 257.742016,-67.632630 262.571645,-66.338535 267.401274,-65.044440 272.230903,-63.750345 277.060533,-62.456250 281.890162,-61.162154 286.719791,-59.868059 291.549420,-58.573964 296.379049,-57.279869 301.208678,-55.985773 306.038307,-54.691678 310.867936,-53.397583 315.697566,-52.103488 320.527195,-50.809392 325.356824,-49.515297 330.186453,-48.221202 335.016082,-46.927107 339.845711,-45.633012"/>
    </edge>
    <edge id="ramp_out" from="meter" to="merge" priority="-1" shape="339.392778,-43.942642 344.217300,-42.649915 349.041822,-41.357188 353.866343,-40.064462 358.690865,-38.771735 363.515387,-37.479008 368.339908,-36.186281 373.164430,-34.893555 377.988952,-33.600828 382.813473,-32.308101 387.637995,-31.015375 392.462679,-29.723255 397.288358,-28.434858 402.116030,-27.153946 406.946672,-25.884289 411.781239,-24.629663 416.620649,-23.393852 421.465774,-22.180651 426.317437,-20.993869 431.176395,-19.837329 436.043337,-18.714870 440.918870,-17.630348 445.803513,-16.587636 450.697686,-15.590626 455.601700,-14.643227 460.515752,-13.749369 465.439909,-12.912995 470.374015,-12.137476 475.317419,-11.423628 480.269352,-10.771560 485.229040,-10.181376 490.195712,-9.653166 495.168528,-9.186321 500.146466,-8.777634 505.128569,-8.423276 510.114009,-8.119403 515.102076,-7.862158 520.092167,-7.647672 525.083780,-7.472071 530.076504,-7.331471 535.070009,-7.221988 540.064039,-7.139733 545.058400,-7.080813 550.052953,-7.041337 555.047607,-7.017411 560.042304,-7.005143 565.037014,-7.000637 570.031726,-7.000000 575.026438,-7.000000 580.021151,-7.000000 585.015863,-7.000000 590.010575,-7.000000 595.005288,-7.000000 600.000000,-7.000000">
        <lane id="ramp_out_0" index="0" speed="22.220000" length="262.761101" width="3.500000" shape="339.845711,-45.633012 344.670233,-44.340285 349.494755,-43.047558 354.319276,-41.754832 359.143798,-40.462105 363.968320,-39.169378 368.792841,-37.876651 373.617363,-36.583925 378.441885,-35.291198 383.266406,-33.998471 388.090822,-32.705774 392.914748,-31.413857 397.738463,-30.125983 402.562852,-28.845942 407.388890,-27.577494 412.217528,-26.324405 417.049681,-25.090446 421.886218,-23.879394 426.727955,-22.695038 431.575645,-21.541177 436.429971,-20.421625 441.291535,-19.340208 446.160847,-18.300765 451.038324,-17.307153 455.924267,-16.363242 460.818870,-15.472918 465.722296,-14.640061 470.634937,-13.867915 475.556714,-13.157190 480.486982,-12.507975 485.424971,-11.920373 490.370035,-11.394462 495.321912,-10.929586 500.280143,-10.522521 505.243883,-10.169473 510.212310,-9.866640 515.184717,-9.610206 520.160505,-9.396337 525.139174,-9.221194 530.120315,-9.080923 535.103599,-8.971666 540.088771,-8.889558 545.075638,-8.830728 550.064060,-8.791302 555.053948,-8.767400 560.045243,-8.755141 565.037915,-8.750637 570.031838,-8.750000 575.026438,-8.750000 580.021151,-8.750000 585.015863,-8.750000 590.010575,-8.750000 595.005288,-8.750000 598.500000,-8.750000"/>
    </edge>

    <tlLogic id="meter" type="static" programID="0" offset="0">
        <phase duration="30" state="r"/>
        <phase duration="7"  state="G"/>
        <phase duration="3"  state="y"/>
    </tlLogic>

    <junction id="accel_end" type="priority" x="850.000000" y="0.000000" incLanes="accel_0 accel_1 accel_2" intLanes=":accel_end_0_0 :accel_end_0_1" shape="854.000000,0.000000 854.000000,-7.000000 850.955690,-7.907407 849.044310,-9.592593 847.805388,-10.240741 846.000000,-10.500000 846.000000,0.000000">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east" type="dead_end" x="1700.000000" y="0.000000" incLanes="motorway_out_0 motorway_out_1" intLanes="" shape="1700.000000,-7.000000 1700.000000,0.000000"/>
    <junction id="merge" type="priority" x="600.000000" y="0.000000" incLanes="motorway_in_0 motorway_in_1 ramp_out_0" intLanes=":merge_0_0 :merge_0_1 :merge_2_0" shape="601.500000,0.000000 601.500000,-10.500000 598.500000,-10.500000 598.500000,0.000000">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="meter" type="traffic_light" x="339.392778" y="-43.942642" incLanes="ramp_in_0" intLanes=":meter_0_0" shape="339.392778,-43.942642 340.298645,-47.323382 339.392778,-43.942642">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ramp_start" type="dead_end" x="194.503904" y="-82.765498" incLanes="" intLanes="" shape="194.503904,-82.765498 195.409771,-86.146238"/>
    <junction id="west" type="dead_end" x="0.000000" y="0.000000" incLanes="" intLanes="" shape="0.000000,0.000000 0.000000,-7.000000"/>

    <connection from="accel" to="motorway_out" fromLane="1" toLane="0" via=":accel_end_0_0" dir="s" state="M"/>
    <connection from="accel" to="motorway_out" fromLane="2" toLane="1" via=":accel_end_0_1" dir="s" state="M"/>
    <connection from="motorway_in" to="accel" fromLane="0" toLane="1" via=":merge_0_0" dir="s" state="M"/>
    <connection from="motorway_in" to="accel" fromLane="1" toLane="2" via=":merge_0_1" dir="s" state="M"/>
    <connection from="ramp_in" to="ramp_out" fromLane="0" toLane="0" via=":meter_0_0" tl="meter" linkIndex="0" dir="s" state="O"/>
    <connection from="ramp_out" to="accel" fromLane="0" toLane="0" via=":merge_2_0" dir="s" state="M"/>

    <connection from=":accel_end_0" to="motorway_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":accel_end_0" to="motorway_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":merge_0" to="accel" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":merge_0" to="accel" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":merge_2" to="accel" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":meter_0" to="ramp_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
