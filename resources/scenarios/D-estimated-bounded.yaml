# Scenario D (issue #20, beyond the paper): scenario C's operator, device, mapping, admittance
# and remote, with C's reference saturation replaced by an online estimate of the board and a
# predictive force bound, and C's feedback by one the operator feels the bound with:
#  - controller estimated_bound: recursive least squares with forgetting on the F/T and
#    commanded-position streams gives the board's stiffness and (tilted-plane) rest position with
#    a confidence; a reference governor keeps the predicted contact force below bound.force in
#    every contact state (a held-reference forward prediction of admittance, arm servo and
#    board), slows the reference near the estimated surface, and falls back to the stiffest
#    plausible board while the estimate is not confident;
#  - feedback bounded_wall: C's virtualized spring-damper; while the bound holds the robot, a
#    virtual wall renders the operator's excess beyond it, within the device's 3.3 N; an energy
#    tank keeps the haptic port passive (logged as tank_J).
# Every value shared with A, B and C is C's (docs/experiment.md); D's own values and why are in
# docs/experiment.md, "Scenario D".
name: "Scenario D: estimated environment, predictive force bound, felt wall"
description: "Beyond the paper: online board estimate, predictive bound on the contact force in every contact state, a virtual wall at the bound and an energy tank."
duration: 30.0
rate_hz: 1000
seed: 1

device:
  plugin: simulated_operator
  mode: device
  text: ACG
  start: [-0.045, -0.015, 0.025]     # as A, B, C

mapping:
  rotation: [[0, 0, -1], [-1, 0, 0], [0, 1, 0]]

filter:
  window: 50

controller:
  plugin: estimated_bound
  mass: [2.0, 2.0, 2.0]              # M_d, K_D, K_P: C's
  damping: [400.0, 400.0, 99.0]
  stiffness: [20000.0, 20000.0, 2500.0]
  tool: { mass: 0.3, com: [0, 0, -0.07] }
  # The board: C's prior K_e as the prior mean, a wide prior (the robustness cases are 3x softer
  # and 3x stiffer), memory of 500 contact samples (0.5 s).
  estimator: { stiffness_prior: 2.0e4, stiffness_prior_std: 2.0e4, stiffness_min: 2.0e3,
               stiffness_max: 2.0e5, forgetting: 0.998, noise_std: 0.5, contact_force: 1.0 }
  # The bound: C's f_th; the prediction keeps 2 N below it; in contact it starts from the
  # measured force (low-passed over 20 ms) where that is above the estimate's and above 5 N
  # (the F/T's inertial part reaches 5.3 N, 99.9th percentile, operators 101-120); the damping
  # along the tool axis rises to 300 N s/m near and in contact (variable admittance, passive:
  # only the damping varies).
  bound: { force: 12.0, margin: 2.0, approach_speed: 0.02, approach_time: 0.05,
           unknown_speed: 0.05, retract_speed: 0.02, contact_damping: 300,
           damping_distance: 0.002, anchor_time: 0.02, anchor_force: 5.0 }
  # The arm's tracking of p_c along the tool axis: the Simbody arm's joint servo (30 Hz,
  # critically damped, velocity feed-forward) and its compliance under the contact force,
  # 9.5e-6 m/N (1.05e5 N/m), calibrated from p_ee vs p_c on operators 101-120, not 1-20
  # (docs/experiment.md, "Scenario D").
  tracking: { bandwidth: 30, damping_ratio: 1.0, compliance: 9.5e-6 }

feedback:
  plugin: bounded_wall
  stiffness: [25, 25, 25]            # K_h, D_h: C's
  damping: [2, 2, 2]
  wall: { stiffness: 1000, damping: 5 }
  device_force_limit: 3.3
  tank: { enabled: true, initial: 0.05, capacity: 0.5 }

remote:
  plugin: simbody_arm
  board: { point: [0.572, -0.1333, 0.45], normal: [-1, 0, 0], stiffness: 2.0e4, damping: 30, friction: 0.35 }
  tool: { mass: 0.3, com: [0, 0, -0.07], length: 0.15 }
  sensor: { noise_std: 0.05, rate_hz: 1000 }

safety:
  force_limit: 150

metrics:
  human_mean_N: -7.25
  human_peak_N: -12.16
  axis: z

# The alignment gate (docs/gui.md): after every engage (a clutch release, a scenario switch) the
# robot follows only once the stylus is within align_tolerance of its registered orientation:
# the stylus at rest (identity in the device frame) holds the tool as the robot starts, as
#   teleop-console --headless --scenario D-estimated-bounded --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
