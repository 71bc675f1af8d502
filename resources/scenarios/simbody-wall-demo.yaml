# The ideal-wall demo's stylus recording on the Simbody arm: a UR5e-class robot with a chalk tool
# on a wrist F/T sensor presses on a blackboard in front of it, saturates at 12 N, writes a loop.
name: "Simbody blackboard demo"
description: "Replay stylus on the simulated UR5e-class arm writing on a blackboard (scenario C chain)."
duration: 30.0
rate_hz: 1000
seed: 1

device:
  plugin: replay
  file: ideal-wall-demo-stylus.csv

# Device frame: x right, y up, z out of the board toward the operator. The board faces the robot
# along -x of its base, so device x -> -y_b, device y -> +z_b, device z -> -x_b (columns below).
mapping:
  rotation: [[0, 0, -1], [-1, 0, 0], [0, 1, 0]]

filter:
  window: 50

controller:
  plugin: admittance
  mass: [2.0, 2.0, 2.0]
  damping: [80.0, 80.0, 80.0]
  stiffness: [500.0, 500.0, 500.0]
  tool: { mass: 0.3, com: [0, 0, -0.07] }
  saturation: { enabled: true, threshold: [12, 12, 12], env_stiffness: [2.0e4, 2.0e4, 2.0e4] }

feedback:
  plugin: virtual_spring_damper
  stiffness: [150, 150, 150]
  damping: [2, 2, 2]
  device_force_limit: 3.3

remote:
  plugin: simbody_arm
  board: { point: [0.59, -0.1333, 0.45], normal: [-1, 0, 0], stiffness: 2.0e4, damping: 30, friction: 0.35 }
  tool: { mass: 0.3, com: [0, 0, -0.07], length: 0.15 }
  sensor: { noise_std: 0.05, rate_hz: 1000 }

safety:
  force_limit: 150

metrics:
  axis: z

# The alignment gate (docs/gui.md): after every engage (a clutch release, a scenario switch) the
# robot follows only once the stylus is within align_tolerance of its registered orientation:
# the stylus at rest (identity in the device frame) holds the tool as the robot starts, as
#   teleop-console --headless --scenario simbody-wall-demo --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
