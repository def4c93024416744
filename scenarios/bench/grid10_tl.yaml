# Benchmark scenario, not part of the regression suite: issue 13's speed target (nodelay >= 20x
# real time with >= 1,000 vehicles in the network; docs/networks.md, "With a thousand vehicles").
# Generate the net and traffic first (untracked, 3 MB): tools/gen-grid-bench; then
#   taskset -c 0 teleopsim bench run --scenario scenarios/bench/grid10_tl.yaml --mode nodelay --no-render
# and read real_time_factor_loop, traffic and large_network_target in the JSON.
# SUMO steps at 0.1 s (not the co-simulation's 0.02 s) and background drivers act every 1 s
# (--default.action-step-length 1.0); both are what make the target (docs/networks.md).
# Written by `teleopsim scenario init` from grid10_tl.net.xml.
# Route from SUMO's router: B2C2 -> F5F6, 8 edges, 1577.6 m along the reference, 7 signalised junctions.
# Lanes: the rightmost lane that allows passenger cars on each edge (route.lane: passenger);
# lanes per edge (start>end where the ego changes lanes along the edge):
#   1 1 1 1 1 1 1 1
# 0 lane changes (a sequence of connected lanes exists).
# Reference (method tube, 0.50 m): max curvature 0.1126 1/m (radius 8.9 m) at 789 m, max curvature jump 0.0031 1/m per sample, max curvature rate 0.0123 1/m^2,
# max offset from the lane centre 0.22 m at 789 m.
name: grid10_tl
description: "B2C2 to F5F6 on grid10_tl.net.xml"
seed: 1

sumo:
  net: grid10_tl.net.xml
  demand:
    - grid10_tl.rou.xml
  # demand generated: randomTrips.py --seed 42 -b 0 -e 3600 -p 0.25 --fringe-factor 10 --min-distance 300 --vehicle-class passenger --validate
  step_s: 0.1
  warmup_s: 600   # at 0.1 s steps the count settles by ~600 s (1,020-1,070 in 600-750 s); init measured 410 s at 1 s steps
  options: ["--no-warnings", "--default.action-step-length", "1.0"]

ego:
  vehicle: ../../vehicle/params/small_fwd_car.yaml
  route:
    edges: [B2C2, C2D2, D2E2, E2F2, F2F3, F3F4, F4F5, F5F6]
    lane: passenger
  start_m: 5.0
  end_m: 1562.6   # the reference is 1577.6 m long
  reference: {method: tube}

speed_kmh: 30.0

operator:   # slow for bends: lateral acceleration <= 2.5 m/s^2, steer rate the bend needs
  curve_lateral_accel_mps2: 2.5

sections:   # one per junction where the ego turns, meets a signal or yields; +-20 m
  - {id: J1, name: "straight, signal at C2", kind: urban, start_m: 159.2, end_m: 220.0}
  - {id: J2, name: "straight, signal at D2", kind: urban, start_m: 359.2, end_m: 420.0}
  - {id: J3, name: "straight, signal at E2", kind: urban, start_m: 559.2, end_m: 620.0}
  - {id: J4, name: "left turn, signal at F2", kind: cornering, start_m: 759.2, end_m: 818.4}
  - {id: J5, name: "straight, signal at F3", kind: urban, start_m: 957.6, end_m: 1018.4}
  - {id: J6, name: "straight, signal at F4", kind: urban, start_m: 1157.6, end_m: 1218.4}
  - {id: J7, name: "straight, signal at F5", kind: urban, start_m: 1357.6, end_m: 1418.4}

network:   # the paper's link: 60 ms uplink, GEV(0.29, 200 ms, 9 ms) downlink
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

srpt: {cost_scaling: sum}   # in city stop-and-go acados' weighting failed 15-39 NMPC updates per run (docs/nmpc.md)

end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: 150}   # record collisions, keep driving; 150 s of loop as in the docs' table
