# Yielding at an unsignalised crossing (sumo_net/yield, docs/networks.md, section 4): the ego
# comes up the minor road (SC, 30 km/h) and goes straight across the major road (50 km/h) to
# CN. Junction C is a netconvert `priority` junction: the ego's link SC -> CN has no priority
# (SUMO state m, hasPrio false), the major road's straight links have it (M, hasPrio true).
# The major road carries steady fixed-period flows: eastbound (WC CE, the near lane)
# 500 veh/h, westbound (EC CW, the far lane) 450 veh/h, all straight through at 50 km/h;
# nothing else on the minor road. The ego has to wait for a gap in both lanes. The major-road
# drivers keep their right of way even against an ego already in the junction (their vType's
# jmIgnoreJunctionFoeProb = 1, sumo_net/yield/yield.rou.xml), so not yielding is a collision.
# Major-road arrivals are Poisson (sumo_net/yield/yield.rou.xml), so the gaps differ from
# seed to seed; an ego that yields waits at the stop line for a gap of the critical headway
# (operator.critical_gap_s, 6.5 s) in both directions. The same run with the cruise operator
# (operator.longitudinal: cruise: no yielding) is the control (docs/operators.md).
# Along the ego's lane-0 centre line: the stop line (end of SC) at s = 288.8 m, the junction
# internal lane 288.8 - 311.2 m, the major road's carriageway 296.8 - 303.2 m (the eastbound
# lane's centre at 298.4 m, the westbound lane's at 301.6 m), CN from 311.2 m to 600.0 m.
name: yield
description: Straight across a priority road from the minor road, through steady major-road flows.
seed: 1

sumo:
  net: ../sumo_net/yield/yield.net.xml
  demand: [../sumo_net/yield/yield.rou.xml]
  step_s: 0.02
  warmup_s: 60.0                # the 600 m major routes are full after 600 / 13.89 = 43 s
  options: ["--no-warnings"]

ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route:
    edges: [SC, CN]
    lane: 0
  start_m: 5.0
  end_m: 580.0                  # route centre line is 600.0 m; SUMO's end-of-route margin

speed_kmh: 30.0

sections:                       # ranges of the ego's CG along the lane-0 centre line [m]
  - {id: approach, name: approach on the minor road, kind: urban, start_m: 200.0, end_m: 285.0}
  - {id: junction, name: crossing the major road, kind: urban, start_m: 285.0, end_m: 330.0}

network:
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

end: {left_road_m: 4.0, stop_on_collision: false}   # record collisions, keep driving
