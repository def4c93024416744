# Closed-loop regression bounds (docs/regression.md). Written by tools/rebaseline; the
# numbers are measurements, do not edit them by hand: change the code or the scenario, then
# re-baseline deliberately and commit this file with the reason.
# Last re-baselined 2026-12-18 08:31 UTC at commit 348aeba.
margin:
  factor: 1.25
  offset_m: 0.01
  reason: >
    bound = measured x 1.25 + 0.01 m, rounded up to 1 mm. Runs are deterministic for a seed,
    so the margin is not for noise: it admits small, harmless changes (e.g. solver
    tolerance, plant refinements) while a 25 % loss of tracking, or 1 cm on a section that
    is tracked to a few cm, fails and asks for a deliberate re-baseline.
runs:
  - key: paper_nodelay
    scenario: scenarios/paper_track.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 3: nodelay (Stanley on the true state) completes every section, no collision.
    outcome: finished
    measured_rms_m: {A: 0.0455, B: 0.0564, C: 0.213, D: 0.0382, E: 0.1363, F: 0.0409, overall: 0.0918}
    max_rms_m: {A: 0.067, B: 0.081, C: 0.277, D: 0.058, E: 0.181, F: 0.062, overall: 0.125}
    min_speed_ratio: {A: 0.9986, B: 0.9974, C: 0.9951, D: 0.9991, E: 0.973, F: 0.9926}
  - key: paper_delayed
    scenario: scenarios/paper_track.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 4: delayed at the scenario's 12 km/h (the paper's speed for this mode)
      completes.
    outcome: finished
    measured_rms_m: {A: 0.0838, B: 0.1035, C: 0.0668, D: 0.0739, E: 0.1434, F: 0.0658, overall: 0.0738}
    max_rms_m: {A: 0.115, B: 0.14, C: 0.094, D: 0.103, E: 0.19, F: 0.093, overall: 0.103}
    min_speed_ratio: {A: 0.9993, B: 0.9981, C: 0.9965, D: 0.9995, E: 0.9497, F: 0.9954}
  - key: paper_delayed_20
    scenario: scenarios/paper_track.yaml
    mode: delayed
    speed_kmh: 20.0
    seed: 1
    check_rms: false
    reason: >
      issue 4: delayed at 20 km/h is unstable (paper); expected to leave the road, so no RMS
      bound, only the measurement.
    outcome: left_road
    measured_rms_m: {A: 0.0723, B: 0.1588, C: 1.1244, D: 0.0, E: 0.0, F: 0.0, overall: 0.375}
    min_speed_ratio: {A: 0.9965, B: 0.9907, C: 0.9926}
  - key: paper_smith
    scenario: scenarios/paper_track.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 4: smith completes all sections at 20 km/h under bounds.
    outcome: finished
    measured_rms_m: {A: 0.0521, B: 0.0639, C: 0.2774, D: 0.0438, E: 0.1739, F: 0.049, overall: 0.1171}
    max_rms_m: {A: 0.076, B: 0.09, C: 0.357, D: 0.065, E: 0.228, F: 0.072, overall: 0.157}
    min_speed_ratio: {A: 0.9986, B: 0.9975, C: 0.9947, D: 0.9991, E: 0.9734, F: 0.9926}
  - key: paper_smith_paper
    scenario: scenarios/paper_track.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    smith_form: paper
    check_rms: true
    reason: >
      issue 14: the Smith prediction in the paper's form (smith.form: paper, the change of
      P' added to the delayed state) completes all sections at 20 km/h under bounds, with
      more deviation than the default rigid-motion form (paper_smith) in E and F
      (docs/operators.md).
    outcome: finished
    measured_rms_m: {A: 0.0543, B: 0.0769, C: 0.2824, D: 0.0417, E: 0.2417, F: 0.1341, overall: 0.1449}
    max_rms_m: {A: 0.078, B: 0.107, C: 0.363, D: 0.063, E: 0.313, F: 0.178, overall: 0.192}
    min_speed_ratio: {A: 0.9986, B: 0.9975, C: 0.9946, D: 0.9991, E: 0.9735, F: 0.9926}
  - key: paper_srpt
    scenario: scenarios/paper_track.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 5: srpt completes every section under bounds (acados' cost convention, the
      default since issue 14).
    outcome: finished
    measured_rms_m: {A: 0.0195, B: 0.03, C: 0.0502, D: 0.0156, E: 0.0503, F: 0.0558, overall: 0.0349}
    max_rms_m: {A: 0.035, B: 0.048, C: 0.073, D: 0.03, E: 0.073, F: 0.08, overall: 0.054}
    min_speed_ratio: {A: 0.9992, B: 0.9989, C: 0.997, D: 1.0006, E: 0.9887, F: 1.0002}
  - key: paper_srpt_rti
    scenario: scenarios/paper_track.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    srpt_solver: rti
    check_rms: true
    reason: >
      docs/nmpc.md "Real-time iteration solver": srpt with the RTI solver (one Gauss-Newton
      SQP step per update) completes every section under bounds, per section within 1 mm of
      Ipopt's paper_srpt.
    outcome: finished
    measured_rms_m: {A: 0.0195, B: 0.03, C: 0.0501, D: 0.0156, E: 0.0502, F: 0.0558, overall: 0.0349}
    max_rms_m: {A: 0.035, B: 0.048, C: 0.073, D: 0.03, E: 0.073, F: 0.08, overall: 0.054}
    min_speed_ratio: {A: 0.9992, B: 0.9989, C: 0.9969, D: 1.0006, E: 0.9887, F: 1.0002}
  - key: paper_srpt_sum
    scenario: scenarios/paper_track.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    srpt_cost_scaling: sum
    check_rms: true
    reason: >
      docs/nmpc.md: srpt with the cost as printed (eq. cost0, stage terms summed; the
      default before issue 14 made acados' convention the default) completes every section
      under bounds.
    outcome: finished
    measured_rms_m: {A: 0.0399, B: 0.056, C: 0.077, D: 0.0326, E: 0.0941, F: 0.092, overall: 0.0596}
    max_rms_m: {A: 0.06, B: 0.08, C: 0.107, D: 0.051, E: 0.128, F: 0.125, overall: 0.085}
    min_speed_ratio: {A: 0.9993, B: 0.9991, C: 0.9997, D: 1.0007, E: 0.9898, F: 1.0005}
  - key: paper_srpt_acados_30
    scenario: scenarios/paper_track.yaml
    mode: srpt
    speed_kmh: 30.0
    seed: 1
    srpt_cost_scaling: acados
    check_rms: true
    reason: >
      issue 5 (slows down where the steer-rate limit binds): at 30 km/h srpt with acados'
      cost convention completes and trades speed for steering time in C and F.
    outcome: finished
    measured_rms_m: {A: 0.0495, B: 0.0638, C: 0.0731, D: 0.0449, E: 0.1183, F: 0.0957, overall: 0.066}
    max_rms_m: {A: 0.072, B: 0.09, C: 0.102, D: 0.067, E: 0.158, F: 0.13, overall: 0.093}
    min_speed_ratio: {A: 0.9981, B: 0.9964, C: 0.8898, D: 0.9989, E: 0.9926, F: 0.6973}
  - key: paper_smith_30
    scenario: scenarios/paper_track.yaml
    mode: smith
    speed_kmh: 30.0
    seed: 1
    check_rms: false
    reason: >
      smith at 30 km/h for comparison with srpt there; expected to leave the road in C, so
      no RMS bound, only the measurement.
    outcome: left_road
    measured_rms_m: {A: 0.0444, B: 0.17, C: 1.2921, D: 0.0, E: 0.0, F: 0.0, overall: 0.4511}
    min_speed_ratio: {A: 0.995, B: 0.9878, C: 0.9942}
  - key: paper_srpt_acados_h05
    scenario: scenarios/paper_track.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    srpt_cost_scaling: acados
    srpt_horizon_s: 0.5
    check_rms: true
    reason: >
      docs/nmpc.md (why srpt loses F): with a 0.5 s horizon and acados' cost convention srpt
      completes every section under bounds.
    outcome: finished
    measured_rms_m: {A: 0.0127, B: 0.0163, C: 0.0133, D: 0.0107, E: 0.0361, F: 0.0179, overall: 0.0159}
    max_rms_m: {A: 0.026, B: 0.031, C: 0.027, D: 0.024, E: 0.056, F: 0.033, overall: 0.03}
    min_speed_ratio: {A: 0.9986, B: 0.9975, C: 0.9852, D: 1.0003, E: 0.9868, F: 0.9996}
  - key: urban_nodelay
    scenario: scenarios/urban.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 3, 12: the urban scenario completes in nodelay with background traffic present,
      seed 1.
    outcome: finished
    measured_rms_m: {T1: 0.2085, T2: 0.2097, T3: 0.2032, X1: 0.0, T4: 0.288, overall: 0.0984}
    max_rms_m: {T1: 0.271, T2: 0.273, T3: 0.264, X1: 0.01, T4: 0.37, overall: 0.133}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9752}
  - key: urban_delayed
    scenario: scenarios/urban.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 1.
    outcome: finished
    measured_rms_m: {T1: 0.1403, T2: 0.1363, T3: 0.137, X1: 0.0, T4: 0.135, overall: 0.0581}
    max_rms_m: {T1: 0.186, T2: 0.181, T3: 0.182, X1: 0.01, T4: 0.179, overall: 0.083}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9883}
  - key: urban_smith
    scenario: scenarios/urban.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 1.
    outcome: finished
    measured_rms_m: {T1: 0.2264, T2: 0.2289, T3: 0.2193, X1: 0.0, T4: 0.2774, overall: 0.1023}
    max_rms_m: {T1: 0.293, T2: 0.297, T3: 0.285, X1: 0.01, T4: 0.357, overall: 0.138}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.972}
  - key: urban_srpt
    scenario: scenarios/urban.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 1.
    outcome: finished
    measured_rms_m: {T1: 0.0457, T2: 0.0458, T3: 0.0457, X1: 0.0, T4: 0.0496, overall: 0.0198}
    max_rms_m: {T1: 0.068, T2: 0.068, T3: 0.068, X1: 0.01, T4: 0.072, overall: 0.035}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9787}
  - key: urban_nodelay_s2
    scenario: scenarios/urban.yaml
    mode: nodelay
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 2.
    outcome: finished
    measured_rms_m: {T1: 0.2085, T2: 0.2097, T3: 0.2032, X1: 0.0, T4: 0.288, overall: 0.0984}
    max_rms_m: {T1: 0.271, T2: 0.273, T3: 0.264, X1: 0.01, T4: 0.37, overall: 0.133}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9752}
  - key: urban_delayed_s2
    scenario: scenarios/urban.yaml
    mode: delayed
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 2.
    outcome: finished
    measured_rms_m: {T1: 0.1387, T2: 0.1464, T3: 0.1353, X1: 0.0, T4: 0.1512, overall: 0.0606}
    max_rms_m: {T1: 0.184, T2: 0.193, T3: 0.18, X1: 0.01, T4: 0.199, overall: 0.086}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9857}
  - key: urban_smith_s2
    scenario: scenarios/urban.yaml
    mode: smith
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 2.
    outcome: finished
    measured_rms_m: {T1: 0.2377, T2: 0.2314, T3: 0.222, X1: 0.0, T4: 0.276, overall: 0.1038}
    max_rms_m: {T1: 0.308, T2: 0.3, T3: 0.288, X1: 0.01, T4: 0.355, overall: 0.14}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9719}
  - key: urban_srpt_s2
    scenario: scenarios/urban.yaml
    mode: srpt
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 2.
    outcome: finished
    measured_rms_m: {T1: 0.0457, T2: 0.0457, T3: 0.0457, X1: 0.0, T4: 0.0496, overall: 0.0198}
    max_rms_m: {T1: 0.068, T2: 0.068, T3: 0.068, X1: 0.01, T4: 0.072, overall: 0.035}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9793}
  - key: urban_nodelay_s3
    scenario: scenarios/urban.yaml
    mode: nodelay
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 3.
    outcome: finished
    measured_rms_m: {T1: 0.2085, T2: 0.2097, T3: 0.2032, X1: 0.0, T4: 0.288, overall: 0.0984}
    max_rms_m: {T1: 0.271, T2: 0.273, T3: 0.264, X1: 0.01, T4: 0.37, overall: 0.133}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9752}
  - key: urban_delayed_s3
    scenario: scenarios/urban.yaml
    mode: delayed
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 3.
    outcome: finished
    measured_rms_m: {T1: 0.1425, T2: 0.1357, T3: 0.1372, X1: 0.0, T4: 0.1407, overall: 0.0589}
    max_rms_m: {T1: 0.189, T2: 0.18, T3: 0.182, X1: 0.01, T4: 0.186, overall: 0.084}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9896}
  - key: urban_smith_s3
    scenario: scenarios/urban.yaml
    mode: smith
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 3.
    outcome: finished
    measured_rms_m: {T1: 0.2289, T2: 0.231, T3: 0.2288, X1: 0.0, T4: 0.2743, overall: 0.1033}
    max_rms_m: {T1: 0.297, T2: 0.299, T3: 0.296, X1: 0.01, T4: 0.353, overall: 0.14}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9722}
  - key: urban_srpt_s3
    scenario: scenarios/urban.yaml
    mode: srpt
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 3.
    outcome: finished
    measured_rms_m: {T1: 0.0456, T2: 0.0457, T3: 0.0457, X1: 0.0, T4: 0.0496, overall: 0.0198}
    max_rms_m: {T1: 0.067, T2: 0.068, T3: 0.068, X1: 0.01, T4: 0.072, overall: 0.035}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9788}
  - key: urban_nodelay_s4
    scenario: scenarios/urban.yaml
    mode: nodelay
    speed_kmh: null
    seed: 4
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 4.
    outcome: finished
    measured_rms_m: {T1: 0.2085, T2: 0.2097, T3: 0.2032, X1: 0.0, T4: 0.288, overall: 0.0984}
    max_rms_m: {T1: 0.271, T2: 0.273, T3: 0.264, X1: 0.01, T4: 0.37, overall: 0.133}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9752}
  - key: urban_delayed_s4
    scenario: scenarios/urban.yaml
    mode: delayed
    speed_kmh: null
    seed: 4
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 4.
    outcome: finished
    measured_rms_m: {T1: 0.1439, T2: 0.1375, T3: 0.1398, X1: 0.0, T4: 0.1392, overall: 0.0594}
    max_rms_m: {T1: 0.19, T2: 0.182, T3: 0.185, X1: 0.01, T4: 0.184, overall: 0.085}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9902}
  - key: urban_smith_s4
    scenario: scenarios/urban.yaml
    mode: smith
    speed_kmh: null
    seed: 4
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 4.
    outcome: finished
    measured_rms_m: {T1: 0.2394, T2: 0.2329, T3: 0.2189, X1: 0.0, T4: 0.2797, overall: 0.1043}
    max_rms_m: {T1: 0.31, T2: 0.302, T3: 0.284, X1: 0.01, T4: 0.36, overall: 0.141}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9721}
  - key: urban_srpt_s4
    scenario: scenarios/urban.yaml
    mode: srpt
    speed_kmh: null
    seed: 4
    check_rms: true
    reason: >
      issue 12: the urban grid driven in its traffic and signals (no pre-emption), seed 4.
    outcome: finished
    measured_rms_m: {T1: 0.0457, T2: 0.0457, T3: 0.0457, X1: 0.0, T4: 0.0496, overall: 0.0198}
    max_rms_m: {T1: 0.068, T2: 0.068, T3: 0.068, X1: 0.01, T4: 0.072, overall: 0.035}
    min_speed_ratio: {T1: 0.0, T2: 0.0, T3: 0.0, X1: 0.0, T4: 0.9788}
  - key: lead_brake_nodelay
    scenario: scenarios/lead_brake.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: a lead vehicle brakes at 6 m/s^2 to a stop (Euro NCAP CCRb scaled to 30
      km/h).
    outcome: finished
    measured_rms_m: {follow: 0.0, brake: 0.0, resume: 0.0, overall: 0.0}
    max_rms_m: {follow: 0.01, brake: 0.01, resume: 0.01, overall: 0.01}
    min_speed_ratio: {follow: 0.6428, brake: 0.0144, resume: 0.4073}
  - key: lead_brake_delayed
    scenario: scenarios/lead_brake.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: a lead vehicle brakes at 6 m/s^2 to a stop (Euro NCAP CCRb scaled to 30
      km/h).
    outcome: finished
    measured_rms_m: {follow: 0.0, brake: 0.0, resume: 0.0, overall: 0.0}
    max_rms_m: {follow: 0.01, brake: 0.01, resume: 0.01, overall: 0.01}
    min_speed_ratio: {follow: 0.5233, brake: 0.0, resume: 0.446}
  - key: lead_brake_smith
    scenario: scenarios/lead_brake.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: a lead vehicle brakes at 6 m/s^2 to a stop (Euro NCAP CCRb scaled to 30
      km/h).
    outcome: finished
    measured_rms_m: {follow: 0.0, brake: 0.0, resume: 0.0, overall: 0.0}
    max_rms_m: {follow: 0.01, brake: 0.01, resume: 0.01, overall: 0.01}
    min_speed_ratio: {follow: 0.489, brake: 0.0, resume: 0.4576}
  - key: lead_brake_srpt
    scenario: scenarios/lead_brake.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: a lead vehicle brakes at 6 m/s^2 to a stop (Euro NCAP CCRb scaled to 30
      km/h).
    outcome: finished
    measured_rms_m: {follow: 0.0, brake: 0.0, resume: 0.0, overall: 0.0}
    max_rms_m: {follow: 0.01, brake: 0.01, resume: 0.01, overall: 0.01}
    min_speed_ratio: {follow: 0.4243, brake: 0.0827, resume: 0.3515}
  - key: yield_nodelay
    scenario: scenarios/yield.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: straight across a priority road from the minor road; the operator yields.
    outcome: finished
    measured_rms_m: {approach: 0.0, junction: 0.0, overall: 0.0}
    max_rms_m: {approach: 0.01, junction: 0.01, overall: 0.01}
    min_speed_ratio: {approach: 0.0496, junction: 0.0}
  - key: yield_delayed
    scenario: scenarios/yield.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: straight across a priority road from the minor road; the operator yields.
    outcome: finished
    measured_rms_m: {approach: 0.0, junction: 0.0, overall: 0.0}
    max_rms_m: {approach: 0.01, junction: 0.01, overall: 0.01}
    min_speed_ratio: {approach: 0.0717, junction: 0.0}
  - key: yield_smith
    scenario: scenarios/yield.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: straight across a priority road from the minor road; the operator yields.
    outcome: finished
    measured_rms_m: {approach: 0.0, junction: 0.0, overall: 0.0}
    max_rms_m: {approach: 0.01, junction: 0.01, overall: 0.01}
    min_speed_ratio: {approach: 0.074, junction: 0.0}
  - key: yield_srpt
    scenario: scenarios/yield.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 12: straight across a priority road from the minor road; the operator yields.
    outcome: finished
    measured_rms_m: {approach: 0.0, junction: 0.0, overall: 0.0}
    max_rms_m: {approach: 0.01, junction: 0.01, overall: 0.01}
    min_speed_ratio: {approach: 0.0, junction: 0.08}
  - key: yield_cruise_nodelay
    scenario: scenarios/yield.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    longitudinal: cruise
    check_rms: true
    reason: >
      issue 12: the control of the yield runs: the cruise operator does not yield.
    outcome: finished
    measured_rms_m: {approach: 0.0, junction: 0.0, overall: 0.0}
    max_rms_m: {approach: 0.01, junction: 0.01, overall: 0.01}
    min_speed_ratio: {approach: 1.0, junction: 1.0}
  - key: paper_traffic_nodelay
    scenario: scenarios/paper_track.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    longitudinal: traffic
    check_rms: true
    reason: >
      issue 12: the paper track with the traffic operator: the parked car in C is no leader.
    outcome: finished
    measured_rms_m: {A: 0.0454, B: 0.0564, C: 0.2117, D: 0.0382, E: 0.1363, F: 0.0411, overall: 0.0914}
    max_rms_m: {A: 0.067, B: 0.081, C: 0.275, D: 0.058, E: 0.181, F: 0.062, overall: 0.125}
    min_speed_ratio: {A: 0.9987, B: 0.9969, C: 0.9948, D: 0.9989, E: 0.9725, F: 0.9931}
  - key: paper_traffic_srpt
    scenario: scenarios/paper_track.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    longitudinal: traffic
    check_rms: true
    reason: >
      issue 12: the paper track with the traffic operator: the parked car in C is no leader.
    outcome: finished
    measured_rms_m: {A: 0.0195, B: 0.03, C: 0.0501, D: 0.0156, E: 0.0502, F: 0.0558, overall: 0.0349}
    max_rms_m: {A: 0.035, B: 0.048, C: 0.073, D: 0.03, E: 0.073, F: 0.08, overall: 0.054}
    min_speed_ratio: {A: 0.9992, B: 0.9984, C: 0.9969, D: 0.9994, E: 0.9872, F: 0.9987}
  - key: lead_brake_srpt_paper_decel
    scenario: scenarios/lead_brake.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    srpt_decel_max_per_mu: 4.0
    check_rms: true
    reason: >
      issue 12 finding: with the paper's NMPC deceleration bound (-4 mu_cons = -3.6 m/s^2)
      srpt cannot stop behind the lead braking at 6 m/s^2.
    outcome: finished
    measured_rms_m: {follow: 0.0, brake: 0.0, resume: 0.0, overall: 0.0}
    max_rms_m: {follow: 0.01, brake: 0.01, resume: 0.01, overall: 0.01}
    min_speed_ratio: {follow: 0.4238, brake: 0.0063, resume: 0.4028}
  - key: city_adlershof_a_nodelay
    scenario: scenarios/osm/adlershof_a.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1961, J2: 0.2022, J3: 0.178, J4: 0.0952, J5: 0.1879, J6: 0.2233, overall: 0.0925}
    max_rms_m: {J1: 0.256, J2: 0.263, J3: 0.233, J4: 0.129, J5: 0.245, J6: 0.29, overall: 0.126}
    min_speed_ratio: {J1: 0.1566, J2: 0.1484, J3: 0.0, J4: 0.0, J5: 0.1643, J6: 0.0508}
  - key: city_adlershof_a_nodelay_s2
    scenario: scenarios/osm/adlershof_a.yaml
    mode: nodelay
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.196, J2: 0.2023, J3: 0.178, J4: 0.094, J5: 0.1879, J6: 0.2233, overall: 0.096}
    max_rms_m: {J1: 0.255, J2: 0.263, J3: 0.233, J4: 0.128, J5: 0.245, J6: 0.29, overall: 0.13}
    min_speed_ratio: {J1: 0.1584, J2: 0.1492, J3: 0.0, J4: 0.0, J5: 0.1643, J6: 0.0482}
  - key: city_adlershof_a_nodelay_s3
    scenario: scenarios/osm/adlershof_a.yaml
    mode: nodelay
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1961, J2: 0.2021, J3: 0.178, J4: 0.0952, J5: 0.1879, J6: 0.2233, overall: 0.0924}
    max_rms_m: {J1: 0.256, J2: 0.263, J3: 0.233, J4: 0.129, J5: 0.245, J6: 0.29, overall: 0.126}
    min_speed_ratio: {J1: 0.1566, J2: 0.1484, J3: 0.0, J4: 0.0, J5: 0.1643, J6: 0.0483}
  - key: city_adlershof_a_smith
    scenario: scenarios/osm/adlershof_a.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1912, J2: 0.1972, J3: 0.1719, J4: 0.0965, J5: 0.183, J6: 0.2189, overall: 0.0911}
    max_rms_m: {J1: 0.249, J2: 0.257, J3: 0.225, J4: 0.131, J5: 0.239, J6: 0.284, overall: 0.124}
    min_speed_ratio: {J1: 0.1474, J2: 0.1404, J3: 0.0, J4: 0.0, J5: 0.1641, J6: 0.0661}
  - key: city_adlershof_a_smith_s2
    scenario: scenarios/osm/adlershof_a.yaml
    mode: smith
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1908, J2: 0.1971, J3: 0.1746, J4: 0.0977, J5: 0.1828, J6: 0.2226, overall: 0.0953}
    max_rms_m: {J1: 0.249, J2: 0.257, J3: 0.229, J4: 0.133, J5: 0.239, J6: 0.289, overall: 0.13}
    min_speed_ratio: {J1: 0.1471, J2: 0.1418, J3: 0.0, J4: 0.0, J5: 0.1609, J6: 0.0671}
  - key: city_adlershof_a_smith_s3
    scenario: scenarios/osm/adlershof_a.yaml
    mode: smith
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1912, J2: 0.1962, J3: 0.1722, J4: 0.0967, J5: 0.183, J6: 0.2186, overall: 0.091}
    max_rms_m: {J1: 0.249, J2: 0.256, J3: 0.226, J4: 0.131, J5: 0.239, J6: 0.284, overall: 0.124}
    min_speed_ratio: {J1: 0.1483, J2: 0.1426, J3: 0.0, J4: 0.0, J5: 0.1638, J6: 0.0681}
  - key: city_adlershof_a_srpt
    scenario: scenarios/osm/adlershof_a.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.0647, J2: 0.0871, J3: 0.0395, J4: 0.0329, J5: 0.0634, J6: 0.6218, overall: 0.1489}
    max_rms_m: {J1: 0.091, J2: 0.119, J3: 0.06, J4: 0.052, J5: 0.09, J6: 0.788, overall: 0.197}
    min_speed_ratio: {J1: 0.1089, J2: 0.1285, J3: 0.0, J4: 0.0, J5: 0.1098, J6: 0.0206}
  - key: city_adlershof_a_srpt_s2
    scenario: scenarios/osm/adlershof_a.yaml
    mode: srpt
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.0641, J2: 0.0957, J3: 0.0318, J4: 0.0327, J5: 0.0588, J6: 0.6123, overall: 0.152}
    max_rms_m: {J1: 0.091, J2: 0.13, J3: 0.05, J4: 0.051, J5: 0.084, J6: 0.776, overall: 0.2}
    min_speed_ratio: {J1: 0.1174, J2: 0.1206, J3: 0.0, J4: 0.0, J5: 0.11, J6: 0.0203}
  - key: city_adlershof_a_srpt_s3
    scenario: scenarios/osm/adlershof_a.yaml
    mode: srpt
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: DRT district (Berlin-Adlershof OSM import), 1.23 km, 2 signals, a lane
      change; written by scenario init; 30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.0611, J2: 0.0887, J3: 0.0321, J4: 0.0327, J5: 0.0618, J6: 0.5863, overall: 0.1427}
    max_rms_m: {J1: 0.087, J2: 0.121, J3: 0.051, J4: 0.051, J5: 0.088, J6: 0.743, overall: 0.189}
    min_speed_ratio: {J1: 0.1103, J2: 0.1283, J3: 0.0, J4: 0.0, J5: 0.1096, J6: 0.0203}
  - key: city_adlershof_a_srpt_rti_s3
    scenario: scenarios/osm/adlershof_a.yaml
    mode: srpt
    speed_kmh: null
    seed: 3
    srpt_solver: rti
    check_rms: true
    reason: >
      issue 16: srpt with the RTI solver in the DRT district, seed 3: 2 913 updates below
      the low-speed threshold, so many restarts from standstill (cold solves), one at the
      steer limit where the cold Gauss-Newton SQP circles the optimum (docs/nmpc.md).
    outcome: finished
    measured_rms_m: {J1: 0.0611, J2: 0.0887, J3: 0.0305, J4: 0.0327, J5: 0.062, J6: 0.5976, overall: 0.1453}
    max_rms_m: {J1: 0.087, J2: 0.121, J3: 0.049, J4: 0.051, J5: 0.088, J6: 0.757, overall: 0.192}
    min_speed_ratio: {J1: 0.1103, J2: 0.1283, J3: 0.0, J4: 0.0, J5: 0.1096, J6: 0.0205}
  - key: city_adlershof_a_delayed
    scenario: scenarios/osm/adlershof_a.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: delayed at the scenario's 30 km/h, as measured.
    outcome: finished
    measured_rms_m: {J1: 0.188, J2: 0.1931, J3: 0.0806, J4: 0.111, J5: 0.1785, J6: 0.2178, overall: 0.0904}
    max_rms_m: {J1: 0.245, J2: 0.252, J3: 0.111, J4: 0.149, J5: 0.234, J6: 0.283, overall: 0.123}
    min_speed_ratio: {J1: 0.1447, J2: 0.1354, J3: 0.0, J4: 0.0001, J5: 0.1283, J6: 0.0005}
  - key: city_adlershof_b_nodelay
    scenario: scenarios/osm/adlershof_b.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1895, J2: 0.162, J3: 0.1985, J4: 0.0961, J5: 0.0027, overall: 0.0684}
    max_rms_m: {J1: 0.247, J2: 0.213, J3: 0.259, J4: 0.131, J5: 0.014, overall: 0.096}
    min_speed_ratio: {J1: 0.15, J2: 0.2259, J3: 0.1402, J4: 0.0, J5: 0.0}
  - key: city_adlershof_b_nodelay_s2
    scenario: scenarios/osm/adlershof_b.yaml
    mode: nodelay
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1895, J2: 0.162, J3: 0.1985, J4: 0.0961, J5: 0.0027, overall: 0.0684}
    max_rms_m: {J1: 0.247, J2: 0.213, J3: 0.259, J4: 0.131, J5: 0.014, overall: 0.096}
    min_speed_ratio: {J1: 0.15, J2: 0.2259, J3: 0.1402, J4: 0.0, J5: 0.0}
  - key: city_adlershof_b_nodelay_s3
    scenario: scenarios/osm/adlershof_b.yaml
    mode: nodelay
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1895, J2: 0.162, J3: 0.1985, J4: 0.0955, J5: 0.0022, overall: 0.0684}
    max_rms_m: {J1: 0.247, J2: 0.213, J3: 0.259, J4: 0.13, J5: 0.013, overall: 0.096}
    min_speed_ratio: {J1: 0.15, J2: 0.2259, J3: 0.1402, J4: 0.0, J5: 0.0671}
  - key: city_adlershof_b_smith
    scenario: scenarios/osm/adlershof_b.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1847, J2: 0.158, J3: 0.1932, J4: 0.0947, J5: 0.0023, overall: 0.0667}
    max_rms_m: {J1: 0.241, J2: 0.208, J3: 0.252, J4: 0.129, J5: 0.013, overall: 0.094}
    min_speed_ratio: {J1: 0.1507, J2: 0.2228, J3: 0.1371, J4: 0.0002, J5: 0.0}
  - key: city_adlershof_b_smith_s2
    scenario: scenarios/osm/adlershof_b.yaml
    mode: smith
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1846, J2: 0.158, J3: 0.1934, J4: 0.0944, J5: 0.0023, overall: 0.0667}
    max_rms_m: {J1: 0.241, J2: 0.208, J3: 0.252, J4: 0.128, J5: 0.013, overall: 0.094}
    min_speed_ratio: {J1: 0.15, J2: 0.2199, J3: 0.1387, J4: 0.0, J5: 0.0}
  - key: city_adlershof_b_smith_s3
    scenario: scenarios/osm/adlershof_b.yaml
    mode: smith
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.1847, J2: 0.1578, J3: 0.1932, J4: 0.0934, J5: 0.0019, overall: 0.0666}
    max_rms_m: {J1: 0.241, J2: 0.208, J3: 0.252, J4: 0.127, J5: 0.013, overall: 0.094}
    min_speed_ratio: {J1: 0.152, J2: 0.2136, J3: 0.1364, J4: 0.0, J5: 0.6895}
  - key: city_adlershof_b_srpt
    scenario: scenarios/osm/adlershof_b.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.0617, J2: 0.0331, J3: 0.1117, J4: 0.0199, J5: 0.0283, overall: 0.0287}
    max_rms_m: {J1: 0.088, J2: 0.052, J3: 0.15, J4: 0.035, J5: 0.046, overall: 0.046}
    min_speed_ratio: {J1: 0.0895, J2: 0.0949, J3: 0.0841, J4: 0.0188, J5: 0.0}
  - key: city_adlershof_b_srpt_s2
    scenario: scenarios/osm/adlershof_b.yaml
    mode: srpt
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.0604, J2: 0.0333, J3: 0.1093, J4: 0.0219, J5: 0.0283, overall: 0.0283}
    max_rms_m: {J1: 0.086, J2: 0.052, J3: 0.147, J4: 0.038, J5: 0.046, overall: 0.046}
    min_speed_ratio: {J1: 0.0894, J2: 0.0977, J3: 0.084, J4: 0.0, J5: 0.0}
  - key: city_adlershof_b_srpt_s3
    scenario: scenarios/osm/adlershof_b.yaml
    mode: srpt
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: DRT district, 1.25 km, 2 signals, no lane change; written by scenario init;
      30 km/h with the curve speed.
    outcome: finished
    measured_rms_m: {J1: 0.0605, J2: 0.0331, J3: 0.1228, J4: 0.0221, J5: 0.0275, overall: 0.0303}
    max_rms_m: {J1: 0.086, J2: 0.052, J3: 0.164, J4: 0.038, J5: 0.045, overall: 0.048}
    min_speed_ratio: {J1: 0.0895, J2: 0.0962, J3: 0.0848, J4: 0.0, J5: 0.0718}
  - key: city_adlershof_b_delayed
    scenario: scenarios/osm/adlershof_b.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: delayed at the scenario's 30 km/h, as measured.
    outcome: finished
    measured_rms_m: {J1: 0.1807, J2: 0.1545, J3: 0.1891, J4: 0.0867, J5: 0.1009, overall: 0.0747}
    max_rms_m: {J1: 0.236, J2: 0.204, J3: 0.247, J4: 0.119, J5: 0.137, overall: 0.104}
    min_speed_ratio: {J1: 0.1147, J2: 0.1927, J3: 0.1045, J4: 0.0, J5: 0.0}
  - key: city_a10kw_nodelay
    scenario: scenarios/osm/a10kw.yaml
    mode: nodelay
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.1253, J2: 0.0684, J3: 0.2238, overall: 0.0631}
    max_rms_m: {J1: 0.167, J2: 0.096, J3: 0.29, overall: 0.089}
    min_speed_ratio: {J1: 0.3494, J2: 0.0, J3: 0.1302}
  - key: city_a10kw_nodelay_s2
    scenario: scenarios/osm/a10kw.yaml
    mode: nodelay
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.1253, J2: 0.0684, J3: 0.2237, overall: 0.0631}
    max_rms_m: {J1: 0.167, J2: 0.096, J3: 0.29, overall: 0.089}
    min_speed_ratio: {J1: 0.3494, J2: 0.0, J3: 0.1302}
  - key: city_a10kw_nodelay_s3
    scenario: scenarios/osm/a10kw.yaml
    mode: nodelay
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.1253, J2: 0.0684, J3: 0.2238, overall: 0.0631}
    max_rms_m: {J1: 0.167, J2: 0.096, J3: 0.29, overall: 0.089}
    min_speed_ratio: {J1: 0.3494, J2: 0.0, J3: 0.1302}
  - key: city_a10kw_smith
    scenario: scenarios/osm/a10kw.yaml
    mode: smith
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.1315, J2: 0.0713, J3: 0.2181, overall: 0.0697}
    max_rms_m: {J1: 0.175, J2: 0.1, J3: 0.283, overall: 0.098}
    min_speed_ratio: {J1: 0.3378, J2: 0.0, J3: 0.1221}
  - key: city_a10kw_smith_s2
    scenario: scenarios/osm/a10kw.yaml
    mode: smith
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.1312, J2: 0.0713, J3: 0.2181, overall: 0.0696}
    max_rms_m: {J1: 0.174, J2: 0.1, J3: 0.283, overall: 0.097}
    min_speed_ratio: {J1: 0.3399, J2: 0.0, J3: 0.1225}
  - key: city_a10kw_smith_s3
    scenario: scenarios/osm/a10kw.yaml
    mode: smith
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.1317, J2: 0.0716, J3: 0.2178, overall: 0.0684}
    max_rms_m: {J1: 0.175, J2: 0.1, J3: 0.283, overall: 0.096}
    min_speed_ratio: {J1: 0.3351, J2: 0.0, J3: 0.1224}
  - key: city_a10kw_srpt
    scenario: scenarios/osm/a10kw.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.0327, J2: 0.0296, J3: 0.0867, overall: 0.0441}
    max_rms_m: {J1: 0.051, J2: 0.047, J3: 0.119, overall: 0.066}
    min_speed_ratio: {J1: 0.2769, J2: 0.0, J3: 0.1152}
  - key: city_a10kw_srpt_rti
    scenario: scenarios/osm/a10kw.yaml
    mode: srpt
    speed_kmh: null
    seed: 1
    srpt_solver: rti
    check_rms: true
    reason: >
      issue 16: srpt with the RTI solver on the A10KW motorway junction: restarts from
      standstill behind the signals, one of which jammed the interior point's first cold QP
      at the warm step rule (docs/nmpc.md).
    outcome: finished
    measured_rms_m: {J1: 0.0327, J2: 0.0296, J3: 0.0874, overall: 0.0443}
    max_rms_m: {J1: 0.051, J2: 0.047, J3: 0.12, overall: 0.066}
    min_speed_ratio: {J1: 0.2769, J2: 0.0, J3: 0.1156}
  - key: city_a10kw_srpt_s2
    scenario: scenarios/osm/a10kw.yaml
    mode: srpt
    speed_kmh: null
    seed: 2
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.0327, J2: 0.0296, J3: 0.0892, overall: 0.0444}
    max_rms_m: {J1: 0.051, J2: 0.047, J3: 0.122, overall: 0.066}
    min_speed_ratio: {J1: 0.276, J2: 0.0, J3: 0.1155}
  - key: city_a10kw_srpt_s3
    scenario: scenarios/osm/a10kw.yaml
    mode: srpt
    speed_kmh: null
    seed: 3
    check_rms: true
    reason: >
      issue 13: the A10KW motorway junction (OSM import, randomTrips demand), 0.94 km, 2
      signals (the game's programs as a fixed-time cycle), 2 lane changes, a 5 m corner the
      reference takes in a 1.0 m tube; written by scenario init; 30 km/h with the curve
      speed.
    outcome: finished
    measured_rms_m: {J1: 0.0327, J2: 0.0293, J3: 0.0948, overall: 0.043}
    max_rms_m: {J1: 0.051, J2: 0.047, J3: 0.129, overall: 0.064}
    min_speed_ratio: {J1: 0.2766, J2: 0.0, J3: 0.1153}
  - key: city_a10kw_delayed
    scenario: scenarios/osm/a10kw.yaml
    mode: delayed
    speed_kmh: null
    seed: 1
    check_rms: false
    reason: >
      issue 13: delayed at the scenario's 30 km/h, as measured: it finishes (with the curve
      speed and the unwind cap it takes the bends slowly), 0.58 m RMS overall, and runs the
      second signal's red once (its amber decision comes 260 ms late); not bounded.
    outcome: finished
    measured_rms_m: {J1: 1.5045, J2: 0.0895, J3: 0.2153, overall: 0.5629}
    min_speed_ratio: {J1: 0.0002, J2: 0.6169, J3: 0.1142}
