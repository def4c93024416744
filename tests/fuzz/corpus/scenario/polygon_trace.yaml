# Fuzz seed: the less common branches (polygon zones, slalom to the right, a delay trace,
# outages, mode speeds, every end condition). Paths resolve in the fuzz work directory.
name: fuzz_seed
seed: 7
sumo:
  net: ../sumo_net/paper_track/paper_track.net.xml
  step_s: 0.01
  warmup_s: 5
  options: ["--no-warnings", "--time-to-teleport", "-1"]
ego:
  vehicle: ../vehicle/params/small_fwd_car.yaml
  route: {edges: [t_start, t_AB], lane: 1}
  start_m: 2.5
  end_m: 140
  reference: {spacing_m: 0.1, smoothing_m: 0}
speed_kmh: 30
mode_speed_kmh: {nodelay: 35, delayed: 10, smith: 25, srpt: 30}
sections:
  - {id: S1, kind: straight, start_m: 0, end_m: 60, mu_cons: 1.5}
  - id: S2
    kind: slalom
    start_m: 60
    end_m: 130
    maneuver: {type: slalom, begin_m: 2, amplitude_m: -0.8, wavelength_m: 20, cycles: 2}
road: {mu: 0.8}
friction:
  - {mu: 0.1, polygon: [[0, 0], [10, 0], [10, 10], [0, 10]], blend_m: 0}
wind:
  - {speed_kmh: 0, polygon: [[-5, -5], [5, -5], [0, 5]]}
network:
  uplink: {model: trace, file: ../tests/fuzz/corpus/delay_trace/header.csv, at_end: stop}
  downlink: {model: gev, xi: -0.2, mu_ms: 150, sigma_ms: 20}
  frame_rate_hz: 60
  command_rate_hz: 20
  outages:
    - {direction: uplink, from_s: 1, to_s: 1.5}
    - {direction: downlink, from_s: 2, to_s: 2.001}
operator: {stanley_k: 1.2}
srpt: {horizon_s: 2.0, pose_timeout_s: 0.5}
end: {left_road_m: 2.0, stop_on_collision: true, max_time_s: 60}
