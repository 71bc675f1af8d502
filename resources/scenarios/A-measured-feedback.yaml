# Scenario A: measured-force feedback. The paper's blackboard experiment: the simulated operator writes "ACG" on the
# Touch-class device model; the UR5e-class Simbody arm writes with chalk on the blackboard.
# A, B and C share every value except the feedback plugin and saturation.enabled; each value and
# its reason is in docs/experiment.md.
name: "Scenario A: measured-force feedback"
description: "Paper scenario A: the F/T force through the cosh mapping, no reference saturation."
duration: 30.0
rate_hz: 1000
seed: 1

device:
  plugin: simulated_operator
  mode: device
  text: ACG
  start: [-0.045, -0.015, 0.025]     # stylus 25 mm towards the operator: room to press into z

# Device frame: x right, y up, z out of the board toward the operator. The board faces the robot
# along -x of its base, so device x -> -y_b, device y -> +z_b, device z -> -x_b (columns below).
mapping:
  rotation: [[0, 0, -1], [-1, 0, 0], [0, 1, 0]]

filter:
  window: 50                         # 50 ms moving average (tremor 8-12 Hz)

controller:
  plugin: admittance
  # Per end-effector axis; EE z is the board normal. Stiff in the board plane (the chalk follows
  # the letters despite friction), compliant along the normal; critically damped.
  mass: [2.0, 2.0, 2.0]              # M_d
  damping: [400.0, 400.0, 99.0]      # K_D: zeta 1 in the plane, 0.7 along the normal
  stiffness: [20000.0, 20000.0, 2500.0]  # K_P
  tool: { mass: 0.3, com: [0, 0, -0.07] }
  saturation: { enabled: false, threshold: [12, 12, 12], env_stiffness: [2.0e4, 2.0e4, 2.0e4] }

feedback:
  plugin: measured_cosh
  max_expected_force: [12, 12, 12]   # paper: 12 N per EE axis is rendered as 4 N
  device_force_limit: 3.3

remote:
  plugin: simbody_arm
  # The chalk starts 5 mm in front of the board (the arm's start pose puts the tip at x = 0.567).
  board: { point: [0.572, -0.1333, 0.45], normal: [-1, 0, 0], stiffness: 2.0e4, damping: 30, friction: 0.35 }
  tool: { mass: 0.3, com: [0, 0, -0.07], length: 0.15 }
  sensor: { noise_std: 0.05, rate_hz: 1000 }

safety:
  force_limit: 150                   # protective stop (paper: the robot stops, the chalk breaks)

metrics:
  human_mean_N: -7.25
  human_peak_N: -12.16
  axis: z

# The alignment gate (docs/gui.md): after every engage (a clutch release, a scenario switch) the
# robot follows only once the stylus is within align_tolerance of its registered orientation:
# the stylus at rest (identity in the device frame) holds the tool as the robot starts, as
#   teleop-console --headless --scenario A-measured-feedback --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
