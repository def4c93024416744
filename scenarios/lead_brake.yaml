# Lead-vehicle braking on a straight urban road (sumo_net/straight, docs/networks.md, section 3).
#
# Source: Euro NCAP AEB Car-to-Car test protocol, "CCRb" (car-to-car rear, braking): ego and
# lead both at 50 km/h, the lead 12 m or 40 m ahead, the lead braking at 2 or 6 m/s^2 to a
# standstill. At 50 km/h (13.89 m/s) those gaps are time headways of 0.86 s and 2.88 s.
# Scaled here to urban teleoperation speed: the lead at 30 km/h (8.33 m/s); the operator wants
# 40 km/h (V_ref), so it closes up and follows the lead at the IDM's equilibrium gap for
# 30 km/h (about 18 m, a 2.2 s headway: between the two CCRb ones; docs/operators.md). At
# t = 25 s the lead brakes at the protocol's harder 6 m/s^2 to a standstill (1.39 s, 5.8 m),
# stands until t = 30 s and then drives on (release), back to 30 km/h with its vType's
# 2.6 m/s^2: the ego has to stop behind it and start again.
# The lead is the route-file vehicle `lead` (sumo_net/straight/straight.rou.xml): it departs
# at t = 0 in the ego's lane, front bumper at 28.8 m, at 8.333 m/s, and its vType's maxSpeed
# (8.333 m/s) caps it at the test speed. No warm-up, so it is ahead of the ego from the first
# step. A light oncoming flow (200 veh/h) uses the other lane.
# At the brake (t = 25 s) the lead's front bumper is at about s = 237 m; it stops with its
# front at about 243 m. The ego (CG, front bumper 2.3 m ahead) follows about 18 m behind.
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
    - {vehicle: lead, at_s: 25.0, action: brake, decel_mps2: 6.0, to_speed_mps: 0.0}
    - {vehicle: lead, at_s: 30.0, action: release}

ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route:
    edges: [s_east]
    lane: 0
  start_m: 5.0                  # CG; front bumper at 7.3 m, 17.0 m behind the lead's rear
  end_m: 600.0                  # the lane is 1000 m long

speed_kmh: 40.0

sections:                       # ranges of the ego's CG along the lane centre line [m]
  - {id: follow, name: closing up and following the lead at 30 km/h, kind: straight, start_m: 20.0, end_m: 190.0}
  - {id: brake, name: lead brakes at 6 m/s^2 and stands, kind: straight, start_m: 190.0, end_m: 250.0}
  - {id: resume, name: lead drives on, kind: straight, start_m: 250.0, end_m: 590.0}

# The paper's NMPC brakes at most 4 mu_cons = 3.6 m/s^2 (a_min = -4 mu): too little to stop
# behind a lead braking at 6 m/s^2 after the operator's dead time (measured: srpt runs into
# it at about 0.9 m/s, docs/operators.md). Here the NMPC may brake to the tyres' limit, as the
# operator's own brake pedal may in the other modes.
srpt: {decel_max_per_mu: 8.0}

network:
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}

end: {left_road_m: 4.0, stop_on_collision: false}   # record collisions, keep driving
