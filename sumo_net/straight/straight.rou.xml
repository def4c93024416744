<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic of the straight road (docs/networks.md, section 3), hand-written, deterministic
     (sigma 0, speedFactor 1 with speedDev 0, fixed departures). The ego is NOT in this file: the bridge adds
     it (src/sumo/bridge.h).
     - lead: the braking target of scenarios/lead_brake.yaml. It departs at t = 0 in the
       eastbound lane with its front bumper at 28.8 m, i.e. its rear 17.0 m ahead of the ego's
       front bumper when the ego starts at s = 5 m (CG; front bumper 2.3 m ahead, 7.3 m), at
       30 km/h; its vType's maxSpeed (8.333 m/s = 30 km/h) caps it at the test speed. The
       scenario's sumo.scripted_events brake it.
     - oncoming: a light westbound flow (200 veh/h) in the other lane, never in the ego's. -->
<routes>
    <vType id="lead_car" vClass="passenger" length="4.5" width="1.8" minGap="2.5"
           maxSpeed="8.333" speedFactor="1" speedDev="0" accel="2.6" decel="4.5" emergencyDecel="9"
           sigma="0" color="0.9,0.1,0.1"/>
    <vType id="bg_car" vClass="passenger" length="4.5" width="1.8" minGap="2.5"
           maxSpeed="13.89" speedFactor="1" speedDev="0" accel="2.6" decel="4.5" sigma="0"
           color="0.2,0.4,0.9"/>

    <route id="eastbound" edges="s_east"/>
    <route id="westbound" edges="s_west"/>

    <vehicle id="lead" type="lead_car" route="eastbound" depart="0" departLane="0"
             departPos="28.8" departSpeed="8.333"/>

    <flow id="oncoming" type="bg_car" route="westbound" begin="0" end="3600" period="18"
          departLane="0" departPos="base" departSpeed="max"/>
</routes>
