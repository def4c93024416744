<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic of the paper track (docs/networks.md). Deterministic: fixed-period
     flows, fixed lanes and speeds, no random attributes. The ego is NOT in this file: the
     co-simulation bridge adds it (src/sumo/bridge.h). -->
<routes>
    <vType id="bg_car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" maxSpeed="16.7"
           accel="2.6" decel="4.5" sigma="0" color="0.2,0.4,0.9"/>
    <vType id="parked_car" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.9"
           sigma="0" color="0.9,0.1,0.1"/>

    <route id="oncoming" edges="-t_F -t_DE -t_C -t_AB -t_start"/>
    <route id="obstacle_route" edges="t_C"/>
    <route id="cross_J1_LR" edges="J1_inL J1_outR"/>
    <route id="cross_J1_RL" edges="J1_inR J1_outL"/>
    <route id="cross_J2_LR" edges="J2_inL J2_outR"/>
    <route id="cross_J2_RL" edges="J2_inR J2_outL"/>
    <route id="cross_J3_LR" edges="J3_inL J3_outR"/>
    <route id="cross_J3_RL" edges="J3_inR J3_outL"/>
    <route id="cross_J4_LR" edges="J4_inL J4_outR"/>
    <route id="cross_J4_RL" edges="J4_inR J4_outL"/>

    <!-- Section C obstacle: parked in the ego's right lane (t_C lane 0), front bumper at lane
         position 48.8 m = 60 m after junction J2 (the lane starts 11.2 m after the node),
         i.e. in the middle of the double lane change's 25 m hold (docs/networks.md). -->
    <vehicle id="obstacle_C" type="parked_car" depart="0" departLane="0" departPos="48.8"
             departSpeed="0" route="obstacle_route">
        <stop lane="t_C_0" startPos="44.0" endPos="48.8" duration="100000"/>
    </vehicle>

    <!-- Oncoming traffic on both oncoming lanes (oncoming_*), and crossing traffic straight
         across the track at every junction in both directions (x_*); the side roads have stop
         signs (junction type priority_stop), so they wait for the ego. Sorted by begin time
         as SUMO requires. -->
    <flow id="oncoming_l0" type="bg_car" route="oncoming" begin="0" end="3600" period="24"
          departLane="0" departSpeed="max" departPos="base"/>
    <flow id="x_J1_LR" type="bg_car" route="cross_J1_LR" begin="0" end="3600" period="29" departSpeed="max"/>
    <flow id="x_J4_LR" type="bg_car" route="cross_J4_LR" begin="2" end="3600" period="35" departSpeed="max"/>
    <flow id="x_J2_LR" type="bg_car" route="cross_J2_LR" begin="3" end="3600" period="33" departSpeed="max"/>
    <flow id="x_J3_LR" type="bg_car" route="cross_J3_LR" begin="6" end="3600" period="31" departSpeed="max"/>
    <flow id="oncoming_l1" type="bg_car" route="oncoming" begin="9" end="3600" period="31"
          departLane="1" departSpeed="max" departPos="base"/>
    <flow id="x_J1_RL" type="bg_car" route="cross_J1_RL" begin="11" end="3600" period="37" departSpeed="max"/>
    <flow id="x_J4_RL" type="bg_car" route="cross_J4_RL" begin="14" end="3600" period="39" departSpeed="max"/>
    <flow id="x_J2_RL" type="bg_car" route="cross_J2_RL" begin="17" end="3600" period="41" departSpeed="max"/>
    <flow id="x_J3_RL" type="bg_car" route="cross_J3_RL" begin="21" end="3600" period="43" departSpeed="max"/>
</routes>
