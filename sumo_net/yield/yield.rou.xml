<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic of the unsignalised crossing (docs/networks.md, section 4), hand-written:
     random (Poisson) arrivals at fixed mean rates, drawn from SUMO's seed option (the scenario's
     seed), sigma 0, speedFactor 1 with speedDev 0. The ego is NOT in this file:
     the bridge adds it (src/sumo/bridge.h) on the minor road, route SC CN.
     Major road, straight through C, at 50 km/h:
       major_eb (WC CE, eastbound, the lane nearer the ego's stop line): 500 veh/h
         (probability 0.1389 per second);
       major_wb (EC CW, westbound, the far lane): 450 veh/h (probability 0.125 per second).
     Poisson arrivals give the gap distribution a priority road has (exponential headways),
     some too short to cross, some long; fixed periods (7.2 s and 8 s) left no gap of the
     6.5 s critical headway in both directions at once, and the ego waited forever.
     Nothing on the minor road but the ego.
     jmIgnoreJunctionFoeProb = 1: the major-road drivers do not brake for a vehicle that has
     already entered the junction from the minor road. Without it SUMO's major vehicles
     emergency-brake (9 m/s^2) for an ego that crosses without yielding and stop short of it,
     so the ego's failure to yield would not show as a collision (measured: major_eb.8 stopped
     3.5 m short of an ego that ignored it). With it, not yielding is a collision, as not
     braking is in scenarios/lead_brake.yaml. -->
<routes>
    <vType id="bg_car" vClass="passenger" length="4.5" width="1.8" minGap="2.5"
           maxSpeed="13.89" speedFactor="1" speedDev="0" accel="2.6" decel="4.5" sigma="0" jmIgnoreJunctionFoeProb="1"
           color="0.2,0.4,0.9"/>

    <route id="eastbound" edges="WC CE"/>
    <route id="westbound" edges="EC CW"/>

    <flow id="major_eb" type="bg_car" route="eastbound" begin="0" end="3600" probability="0.1389"
          departLane="0" departPos="base" departSpeed="max"/>
    <flow id="major_wb" type="bg_car" route="westbound" begin="0" end="3600" probability="0.125"
          departLane="0" departPos="base" departSpeed="max"/>
</routes>
