# Lead-vehicle braking on a straight urban road (sumo_net/straight, docs/networks.md, section 3).
#
# Source: Euro NCAP AEB Car-to-Car test protocol, "CCRb" (car-to-car rear, braking): ego and
# lead both at 50 km/h, the lead 12 m or 40 m ahead, the lead braking at 2 or 6 m/s^2 to a
# standstill. At 50 km/h (13.89 m/s) those gaps are time headways of 0.86 s and 2.88 s.
# Scaled here to urban teleoperation speed: both at 30 km/h (8.33 m/s), the lead's rear
# 17.0 m ahead of the ego's front bumper (a 2.0 s headway, between the two CCRb ones; at
# 30 km/h those would be 7.2 m and 24 m), the lead braking at the protocol's harder 6 m/s^2
# to a standstill (1.39 s, 5.8 m). It stands 3.6 s and then drives on (release), back to
# 30 km/h with its vType's 2.6 m/s^2.
# The lead is the route-file vehicle `lead` (sumo_net/straight/straight.rou.xml): it departs
# at t = 0 in the ego's lane, front bumper at 28.8 m, at 8.333 m/s, and its vType's maxSpeed
# (8.333 m/s) caps it at the test speed. No warm-up, so it is ahead of the ego from the first
# step. A light oncoming flow (200 veh/h) uses the other lane.
# At the brake (t = 20 s) the lead's front bumper is at about s = 195.6 m, the ego's CG (at
# 30 km/h since t = 0) at 171.7 m; the lead stops with its front at about 201.4 m (rear
# 196.9 m). An ego that does not brake hits it 2.7 s after the brake, at about 30 km/h.
name: lead_brake
description: CCRb-style lead-vehicle braking (6 m/s^2 to a stop) scaled to 30 km/h, straight urban road.
seed: 1

sumo:
  net: ../sumo_net/straight/straight.net.xml
  demand: [../sumo_net/straight/straight.rou.xml]
  step_s: 0.02
  warmup_s: 0.0                 # the lead departs at t = 0, ahead of the ego
  options: ["--no-warnings"]
  scripted_events:              # at_s on the run clock (scenarios/README.md)
    - {vehicle: lead, at_s: 20.0, action: brake, decel_mps2: 6.0, to_speed_mps: 0.0}
    - {vehicle: lead, at_s: 25.0, action: release}

ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route:
    edges: [s_east]
    lane: 0
  start_m: 5.0                  # CG; front bumper at 7.3 m, 17.0 m behind the lead's rear
  end_m: 600.0                  # the lane is 1000 m long

speed_kmh: 30.0

sections:                       # ranges of the ego's CG along the lane centre line [m]
  - {id: follow, name: following the lead at 30 km/h, kind: straight, start_m: 20.0, end_m: 160.0}
  - {id: brake, name: lead brakes at 6 m/s^2 and stands, kind: straight, start_m: 160.0, end_m: 230.0}
  - {id: resume, name: lead drives on, kind: straight, start_m: 230.0, end_m: 590.0}

network:
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

end: {left_road_m: 4.0, stop_on_collision: false}   # record collisions, keep driving
