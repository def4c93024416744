# Written by `teleopsim scenario init` from $SUMO_HOME/tools/game/DRT/osm.net.xml.
# Route from SUMO's router: 38507369#0 -> 143308521#2, 23 edges, 1230.3 m along the reference, 2 signalised junctions.
# Lanes: the rightmost lane that allows passenger cars on each edge (route.lane: passenger);
# lanes per edge (start>end where the ego changes lanes along the edge):
#   1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 2 2>1 1 1 1 1 1 1
# 1 lane change (the reference blends between the lane centres over 30 m per lane, mid-edge).
# Reference (method tube, 0.5 m): max curvature 0.1435 1/m (radius 7.0 m) at 1169 m, max curvature jump 0.0163 1/m per sample, max curvature rate 0.0783 1/m^2,
# max offset from the lane centre 0.50 m at 1169 m.
name: adlershof_a
description: "38507369#0 to 143308521#2 on osm.net.xml"
seed: 1

sumo:
  net: $SUMO_HOME/tools/game/DRT/osm.net.xml
  demand:
    - adlershof_a.rou.xml
  # demand generated: randomTrips.py --seed 42 -b 0 -e 900 -p 1.50 --fringe-factor 10 --min-distance 300 --vehicle-class passenger --validate
  step_s: 0.02
  warmup_s: 190   # measured: vehicles in the network stopped growing (peak 73)
  options: ["--no-warnings"]

ego:
  vehicle: ../../vehicle/params/small_fwd_car.yaml
  route:
    edges: ["38507369#0", "38507369#3", "147859763#7", "147859763#8", "147859763#9", "172014854#0", "172014854#1", "172014854#2", "-190083608#0", "-320741893", "320741895#0", "-190083618#2", "-24214694#5", "-24214694#4", "-24214694#3", "143308590#0", "143308532#0", "143308532#2", "-143308562#4", "-143308562#2", "-143308562#1", "-143308562#0", "143308521#2"]
    lane: passenger
  start_m: 5.0
  end_m: 1215.3   # the reference is 1230.3 m long
  reference: {method: tube}

speed_kmh: 30.0

operator:   # slow for bends: lateral acceleration <= 2.5 m/s^2, steer rate the bend needs
  curve_lateral_accel_mps2: 2.5

sections:   # one per junction where the ego turns, meets a signal or yields; +-20 m
  - {id: J1, name: "right turn, yield (Rutherfordstraße -> Albert-Einstein-Straße) at cluster_1311767417_15602...", kind: cornering, start_m: 62.4, end_m: 111.2}
  - {id: J2, name: "right turn, yield (Albert-Einstein-Straße -> Ernst-Ruska-Ufer) at 1560223382", kind: cornering, start_m: 264.0, end_m: 312.9}
  - {id: J3, name: "right turn, signal (Ernst-Ruska-Ufer -> Wegedornstraße) at cluster_1560223404_23357...", kind: cornering, start_m: 420.8, end_m: 469.8}
  - {id: J4, name: "left turn, signal (Wegedornstraße -> Rudower Chaussee) at cluster_1560223815_15602...", kind: cornering, start_m: 662.6, end_m: 729.9}
  - {id: J5, name: "right turn, yield (Rudower Chaussee -> Schwarzschildstraße) at cluster_1560223745_15682...", kind: cornering, start_m: 856.3, end_m: 907.1}
  - {id: J6, name: "right turn, yield (Schwarzschildstraße -> Johann-Hittorf-Straße) at 664166095", kind: cornering, start_m: 1144.6, end_m: 1193.7}

network:   # the paper's link: 60 ms uplink, GEV(0.29, 200 ms, 9 ms) downlink
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

srpt: {cost_scaling: sum}   # in city stop-and-go acados' weighting failed 15-39 NMPC updates per run (docs/nmpc.md)

end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: 400}   # record collisions, keep driving; a finish needs ~150-300 s
