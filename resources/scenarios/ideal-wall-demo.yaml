# Ideal-wall demo: the paper's control chain on the analytic plant. A recorded stylus approaches
# a stiff wall, presses, presses harder (the reference saturates at 12 N), slides a loop and lifts.
name: "Ideal wall demo"
description: "Replay stylus on a kinematic point robot against a planar wall (scenario C chain)."
duration: 30.0
rate_hz: 1000
seed: 1

device:
  plugin: replay
  file: ideal-wall-demo-stylus.csv

mapping:
  rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]   # R_Hb->Rb: device z up = robot z up

filter:
  window: 50

controller:
  plugin: admittance
  mass: [2.0, 2.0, 2.0]
  damping: [80.0, 80.0, 80.0]
  stiffness: [500.0, 500.0, 500.0]
  desired_force: [0, 0, 0]
  tool: { mass: 0.0, com: [0, 0, 0] }
  saturation: { enabled: true, threshold: [12, 12, 12], env_stiffness: [2.0e4, 2.0e4, 2.0e4] }

feedback:
  plugin: virtual_spring_damper
  stiffness: [150, 150, 150]
  damping: [2, 2, 2]
  device_force_limit: 3.3

remote:
  plugin: ideal_point
  initial_position: [0, 0, 0.02]
  wall: { point: [0, 0, 0], normal: [0, 0, 1], stiffness: 2.0e4, damping: 0, friction: 0.0 }

safety:
  force_limit: 150

metrics:
  human_mean_N: -7.25
  human_peak_N: -12.16
  axis: z

# The alignment gate (docs/gui.md): after every engage (a clutch release, a scenario switch) the
# robot follows only once the stylus is within align_tolerance of its registered orientation:
# the stylus at rest (identity in the device frame) holds the tool as the robot starts, as
#   teleop-console --headless --scenario ideal-wall-demo --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
