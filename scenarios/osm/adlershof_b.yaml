# Written by `teleopsim scenario init` from $SUMO_HOME/tools/game/DRT/osm.net.xml.
# Route from SUMO's router: 38159999#2 -> 670062902#3, 31 edges, 1248.9 m along the reference, 2 signalised junctions.
# Lanes: the rightmost lane that allows passenger cars on each edge (route.lane: passenger);
# lanes per edge (start>end where the ego changes lanes along the edge):
#   1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 2 2 2 2 2 2 2 2 2 2 2 2 2
# 0 lane changes (a sequence of connected lanes exists).
# Reference (method tube, 0.5 m): max curvature 0.1402 1/m (radius 7.1 m) at 639 m, max curvature jump 0.0071 1/m per sample, max curvature rate 0.0287 1/m^2,
# max offset from the lane centre 0.49 m at 639 m.
name: adlershof_b
description: "38159999#2 to 670062902#3 on osm.net.xml"
seed: 1

sumo:
  net: $SUMO_HOME/tools/game/DRT/osm.net.xml
  demand:
    - adlershof_a.rou.xml
  step_s: 0.02
  warmup_s: 190   # measured: vehicles in the network stopped growing (peak 73)
  options: ["--no-warnings"]

ego:
  vehicle: ../../vehicle/params/small_fwd_car.yaml
  route:
    edges: ["38159999#2", "38159999#3", "38159999#4", "-142575704#11", "-142575704#9", "-142575704#7", "-142575704#5", "-142575704#4", "-142575704#3", "-142575704#2", "142575656#7", "142575656#8", "142575656#9", "142575656#10", "142575674#0", "142575674#1", "142575674#2", "142575674#3", "143308546#3", "143308546#5", "143308546#6", "143308546#7", "143308546#9", "143308546#10", "143308546#11", "143308546#12", "143308546#13", "143308546#14", "143308546#15", "670062902#2", "670062902#3"]
    lane: passenger
  start_m: 5.0
  end_m: 1233.9   # the reference is 1248.9 m long
  reference: {method: tube}

speed_kmh: 30.0

operator:   # slow for bends: lateral acceleration <= 2.5 m/s^2, steer rate the bend needs
  curve_lateral_accel_mps2: 2.5

sections:   # one per junction where the ego turns, meets a signal or yields; +-20 m
  - {id: J1, name: "right turn, yield (Richard-Willstätter-Straße -> Volmerstraße) at 1560223636", kind: cornering, start_m: 117.2, end_m: 166.3}
  - {id: J2, name: "left turn, yield (Volmerstraße -> Albert-Einstein-Straße) at 1560224207", kind: cornering, start_m: 485.9, end_m: 540.0}
  - {id: J3, name: "right turn, yield (Albert-Einstein-Straße -> Gottfried-Leibniz-Straße) at 1560224022", kind: cornering, start_m: 614.9, end_m: 663.6}
  - {id: J4, name: "left turn, signal (Gottfried-Leibniz-Straße -> Rudower Chaussee) at cluster_1704693650_18663...", kind: cornering, start_m: 760.0, end_m: 829.8}
  - {id: J5, name: "straight, signal (Rudower Chaussee) at 945141768; straight, yield (Rudower Chaussee) at 443598344; straight, yield (Rudower Chaussee) at 2697454308", kind: urban, start_m: 999.0, end_m: 1089.1}

network:   # the paper's link: 60 ms uplink, GEV(0.29, 200 ms, 9 ms) downlink
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

srpt: {cost_scaling: sum}   # in city stop-and-go acados' weighting failed 15-39 NMPC updates per run (docs/nmpc.md)

end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: 400}   # record collisions, keep driving; a finish needs ~150-300 s
