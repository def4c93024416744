# Urban teleoperation: a 5 x 5 signalised grid (120 m blocks, two lanes per direction) with
# 600 random background vehicles over 30 min (sumo_net/urban, docs/networks.md). The ego
# route turns right four times (C1, C0, B0, B2) and crosses B1 twice. The operator drives in
# the traffic (operator.longitudinal: traffic, the default): it follows leaders in its path,
# stops for red and for amber when it can stop comfortably, and yields on permissive greens
# (docs/operators.md). No signal pre-emption (sumo.signal_priority: false, the default);
# collisions are detected by teleopsim from footprints.
name: urban
description: Four right turns and straight crossings in a signalised grid with random traffic.
seed: 1

sumo:
  net: ../sumo_net/urban/urban.net.xml
  demand: [../sumo_net/urban/urban.rou.xml]
  step_s: 0.02
  warmup_s: 120.0               # fill the empty grid with traffic before the ego starts
  options: ["--no-warnings"]    # extra SUMO options (the bridge sets --collision.action warn itself)

ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route:
    edges: [left1A1, A1B1, B1C1, C1C0, C0B0, B0B1, B1B2, B2C2, C2D2, D2E2, E2right2]
    lane: 0                     # right turns leave from lane 0
  start_m: 5.0
  end_m: 1120.0                 # route centre line is 1140.5 m; SUMO's end-of-route margin

speed_kmh: 20.0
mode_speed_kmh:
  delayed: 12.0

sections:                       # ranges along the lane-0 centre line [m] (docs/networks.md:
                                # right turns on 21.9 m internal lanes at 281.6 (C1), 386.7 (C0),
                                # 491.9 (B0), 717.0 (B2); B1 crossed northbound at 597-634)
  - {id: T1, name: right turn at C1, kind: urban, start_m: 270.0, end_m: 320.0}
  - {id: T2, name: right turn at C0, kind: urban, start_m: 375.0, end_m: 425.0}
  - {id: T3, name: right turn at B0, kind: urban, start_m: 480.0, end_m: 530.0}
  - {id: X1, name: straight through B1, kind: straight, start_m: 590.0, end_m: 645.0}
  - {id: T4, name: right turn at B2, kind: urban, start_m: 705.0, end_m: 755.0}

network:
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: 1500}   # record collisions, keep driving; time for signals and queues
