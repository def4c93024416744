# Connection loss on the paper track (issue 7): the paper's scenario (paper_track.yaml,
# sections A-F, same link model) with two scheduled outages of the 4G link in both
# directions. Outages are in simulation time; a packet sent inside the window is lost.
#   1. t = 6.0-9.0 s: 3 s in the first straight (all modes are between s = 25 and 55 m,
#      before section A at 75 m).
#   2. t = 20.0-23.5 s: 3.5 s in the left curve A (R25; nodelay/smith near s = 115 m, srpt
#      after its first safe stop near s = 95 m).
# Expected (docs/hardening.md): srpt keeps tracking the last reference pose, brakes to a
# controlled stop (safe_stop_decel_mps2 of the vehicle file) once no pose has arrived for
# srpt.pose_timeout_s, and drives on when poses return; smith and delayed hold their last
# steering command through the outage. tests/regression/connection_loss_test.cc checks it.
name: connection_loss
description: >
  The paper track (sections A-F, oncoming and crossing traffic) with two 4G outages in
  both directions: 3 s in the first straight, 3.5 s in the curve A.
seed: 1

sumo:
  net: ../sumo_net/paper_track/paper_track.net.xml
  demand: [../sumo_net/paper_track/paper_track.rou.xml]
  step_s: 0.02                  # [s] 50 Hz
  options: ["--no-warnings"]    # extra SUMO options (the bridge sets --collision.action warn itself)

ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route:
    edges: [t_start, t_AB, t_C, t_DE, t_F]
    lane: 0                     # right lane
  start_m: 5.0                  # [m] CG on lane 0 of t_start
  end_m: 710.0                  # [m] 24 m past F, before the end of the route (728.9 m)

speed_kmh: 20.0                 # V_ref (paper Section III)
mode_speed_kmh:
  delayed: 12.0                 # the paper drives the uncompensated mode at 12 km/h

sections:                       # ranges along the lane-0 centre line [m]
  - {id: A, name: cornering left R25, kind: cornering, start_m: 75.00, end_m: 144.27}
  - {id: B, name: cornering right R18, kind: cornering, start_m: 154.27, end_m: 212.54}
  - id: C
    name: double lane change
    kind: double_lane_change
    start_m: 242.54
    end_m: 327.54
    # 3.5 m shift over 16 m: needs L y''' V = 12.7 deg/s > 10 deg/s at 20 km/h. With 15 m
    # (15.5 deg/s) Stanley + rate saturation oscillates into the parked car even undelayed.
    maneuver: {type: double_lane_change, begin_m: 10.0, offset_m: 3.5, ramp_m: 16.0, hold_m: 25.0}
  - id: D
    name: low adhesion cornering R30
    kind: low_adhesion
    start_m: 382.54
    end_m: 459.66
    mu_cons: 0.25               # the operator's conservative friction on snow (paper)
  - {id: E, name: crosswind cornering R25, kind: crosswind, start_m: 469.66, end_m: 538.92}
  - id: F
    name: slalom
    kind: slalom
    start_m: 568.92
    end_m: 686.92
    # A (1 - cos) with A = 1.25 m, 30 m wavelength: needs L A (2 pi/30)^3 V = 11 deg/s; at
    # 28 m (13.6 deg/s) even the undelayed Stanley loop diverges under the rate limit.
    maneuver: {type: slalom, begin_m: 10.0, amplitude_m: 1.25, wavelength_m: 30.0, cycles: 3}

road: {mu: 1.0}                 # dry asphalt elsewhere
friction:
  - {mu: 0.3, start_m: 387.54, end_m: 449.66, half_width_m: 8.0, blend_m: 2.0}   # snow on D
wind:
  - {speed_kmh: 100.0, from_deg: 225.0, start_m: 474.66, end_m: 528.92, half_width_m: 15.0, blend_m: 5.0}

network:                        # paper Section II-A
  uplink: {model: constant, ms: 60}
  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}
  frame_rate_hz: 30
  command_rate_hz: 30
  outages:                      # [s] simulation time, packets sent inside are lost
    - {direction: both, from_s: 6.0, to_s: 9.0}     # straight before A
    - {direction: both, from_s: 20.0, to_s: 23.5}   # inside the left curve A

operator: {stanley_k: 0.7, longitudinal: cruise}   # the paper's operator: constant V_ref
srpt: {horizon_s: 1.0, pose_timeout_s: 1.0}
end: {left_road_m: 4.0, stop_on_collision: false}   # collisions are recorded, the run goes on
