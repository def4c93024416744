# Written by `teleopsim scenario init` from $SUMO_HOME/tools/game/A10KW/osm.net.xml.
# Route from SUMO's router: 5067107#1 -> -24498410#1, 11 edges, 943.3 m along the reference, 2 signalised junctions.
# Lanes: the rightmost lane that allows passenger cars on each edge (route.lane: passenger);
# lanes per edge (start>end where the ego changes lanes along the edge):
#   0 0 0 0 0 0 0 1>2 1>0 0 0
# 2 lane changes (the reference blends between the lane centres over 30 m per lane, mid-edge).
# Reference (method tube, 1.00 m): max curvature 0.1402 1/m (radius 7.1 m) at 855 m, max curvature jump 0.0084 1/m per sample, max curvature rate 0.0341 1/m^2,
# max offset from the lane centre 1.00 m at 855 m.
# The tube is widened to 1.00 m: in a 0.50 m tube the reference turned tighter than the car's turning circle allows.
name: a10kw
description: "5067107#1 to -24498410#1 on osm.net.xml"
seed: 1

sumo:
  net: $SUMO_HOME/tools/game/A10KW/osm.net.xml
  demand:
    - a10kw.rou.xml
  additional:
    - a10kw_signals.add.xml
  # demand generated: randomTrips.py --seed 42 -b 0 -e 900 -p 2.00 --fringe-factor 10 --min-distance 300 --vehicle-class passenger --validate
  step_s: 0.02
  warmup_s: 250   # measured: vehicles in the network stopped growing (peak 27)
  options: ["--no-warnings"]

ego:
  vehicle: ../../vehicle/params/small_fwd_car.yaml
  route:
    edges: ["5067107#1", "5067107#2", "5067107#3", "5067107#4", "5067107#5", "253109043", "4935288", "240042194#0", "308396219", "256366921#0", "-24498410#1"]
    lane: passenger
  start_m: 5.0
  end_m: 928.3   # the reference is 943.3 m long
  reference: {method: tube, tube_m: 1.00}

speed_kmh: 30.0

operator:   # slow for bends: lateral acceleration <= 2.5 m/s^2, steer rate the bend needs
  curve_lateral_accel_mps2: 2.5

sections:   # one per junction where the ego turns, meets a signal or yields; +-20 m
  - {id: J1, name: "right turn (Gewerbepark -> Chausseestraße) at 52678996", kind: cornering, start_m: 180.7, end_m: 225.4}
  - {id: J2, name: "left turn, signal (Chausseestraße -> ?) at cluster_1643085231_21432...", kind: cornering, start_m: 411.3, end_m: 475.8}
  - {id: J3, name: "right turn, signal at cluster_21432412_32500298", kind: cornering, start_m: 832.8, end_m: 877.0}

network:   # the paper's link: 60 ms uplink, GEV(0.29, 200 ms, 9 ms) downlink
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

srpt: {cost_scaling: sum}   # in city stop-and-go acados' weighting failed 15-39 NMPC updates per run (docs/nmpc.md)

end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: 640}   # record collisions, keep driving; time for signals and queues
