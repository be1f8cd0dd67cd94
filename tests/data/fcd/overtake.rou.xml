<routes>
    <!-- sigma 0: no random dawdling, so speeds are repeatable. -->
    <vType id="fast" length="4.5" width="1.8" maxSpeed="25" sigma="0" speedFactor="1"/>
    <vType id="slow" length="4.5" width="1.8" maxSpeed="15" sigma="0" speedFactor="1"/>
    <vehicle id="ego" type="fast" depart="0" departLane="0" departPos="10" departSpeed="25">
        <route edges="A0B0"/>
    </vehicle>
    <vehicle id="leader" type="slow" depart="0" departLane="0" departPos="100" departSpeed="15">
        <route edges="A0B0"/>
    </vehicle>
    <vehicle id="oncoming" type="slow" depart="2" departLane="1" departPos="10" departSpeed="15">
        <route edges="B0A0"/>
    </vehicle>
</routes>
