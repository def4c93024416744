# A real SUMO scenario: SUMO's own OSM import of Berlin-Adlershof and its .sumocfg, as SUMO
# ships them ($SUMO_HOME/tools/game/DRT.sumocfg: net, demand rides and DRT stops). teleopsim
# reads the .sumocfg (docs/networks.md, "Real SUMO scenarios"): its <input> files are loaded,
# its <processing> option tls.all-off (every signal off: junctions run on right of way) is
# carried over, <time>, <report>, <output> and <gui_only> are not. Background traffic comes
# from sumo_net/drt_osm/drt_osm.rou.xml, added to the .sumocfg's route files. SUMO's warnings
# on this net (an actuated signal without detectors, 'off' states that do not exist) go to
# OUT/sumo.log, counted in metrics.json's sumo_warnings, never to the terminal.
# The ego drives 1 km east to west on lane 1 (lane 0 is the sidewalk) of a four-lane road.
name: drt_osm
description: SUMO's shipped Adlershof OSM network through its .sumocfg, signals off, light traffic.
seed: 1

sumo:
  config: $SUMO_HOME/tools/game/DRT.sumocfg
  demand: [../sumo_net/drt_osm/drt_osm.rou.xml]
  step_s: 0.02
  warmup_s: 60.0                # the flows reach the far end of the route

ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route:
    edges: ["318210389#0", "670062912#0", "670062912#1", "81639675#1", "670062909#1", "670062908#1",
            "670062907#1", "670062907#2", "670062907#3", "670062907#4", "670062907#5", "670062907#6",
            "143308546#3", "143308546#5", "143308546#6", "143308546#7", "143308546#9", "143308546#10",
            "143308546#11", "143308546#12", "143308546#13", "143308546#14", "143308546#15",
            "670062902#2", "670062902#3", "143308532#0", "143308532#2"]
    lane: 1
  start_m: 5.0

speed_kmh: 30.0
mode_speed_kmh:
  delayed: 20.0

sections:                       # ranges along the lane-1 centre line (1273.6 m) [m]
  - {id: B1, name: bend at 610 m (R 55 m), kind: cornering, start_m: 570.0, end_m: 650.0}
  - {id: B2, name: bends at 890-940 m, kind: cornering, start_m: 870.0, end_m: 970.0}

network:
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: 600}
