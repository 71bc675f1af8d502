# Delay study (docs/network.md, "Time-domain passivity"): scenario B over a 100 ms round trip with
# 10% packet loss, with a stiff virtual coupling (K_h 300 N/m, no D_h) and a lightly damped hand
# (4 N s/m) -- the configuration in which the delayed loop goes active. This file has passivity
# off; delay-stiff-passivity-po_pc.yaml is the same run with passivity po_pc. Compare both in
# one report:
#   teleop-console --headless --batch --out results/delay --trials 5 \
#     --scenarios delay-stiff-passivity-off,delay-stiff-passivity-po_pc
# Everything else is scenario B's (docs/experiment.md).
name: "Delay study, passivity off"
description: "Scenario B over 50 ms + 50 ms with 10% loss, stiff coupling (K_h 300, D_h 0), lightly damped hand; passivity off."
duration: 30.0
rate_hz: 1000
seed: 1

device:
  plugin: simulated_operator
  mode: device
  text: ACG
  start: [-0.045, -0.015, 0.025]     # stylus 25 mm towards the operator: room to press into z
  population: { hand_damping: [4, 4, 4] }  # a lightly damped hand (the population: 7-18 N s/m)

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
  plugin: virtual_spring_damper
  stiffness: [300, 300, 300]         # K_h: a stiff coupling (B has 25 N/m)
  damping: [0, 0, 0]                 # D_h: none (B has 2 N s/m)
  device_force_limit: 3.3

remote:
  plugin: simbody_arm
  # The chalk starts 5 mm in front of the board (the arm's start pose puts the tip at x = 0.567).
  board: { point: [0.572, -0.1333, 0.45], normal: [-1, 0, 0], stiffness: 2.0e4, damping: 30, friction: 0.35 }
  tool: { mass: 0.3, com: [0, 0, -0.07], length: 0.15 }
  sensor: { noise_std: 0.05, rate_hz: 1000 }

transport:
  plugin: local
  delay_ms: 50                       # each way: 100 ms round trip
  loss: 0.1                          # i.i.d., each way

passivity:
  mode: off
  power_scale: 8.33                  # K_P / K_h on the board normal: 2500 / 300 (tdpa only)

safety:
  force_limit: 150                   # protective stop (paper: the robot stops, the chalk breaks)

metrics:
  human_mean_N: -7.25
  human_peak_N: -12.16
  axis: z

# The alignment gate (docs/gui.md): after every engage (a clutch release, a scenario switch) the
# robot follows only once the stylus is within align_tolerance of its registered orientation:
# the stylus at rest (identity in the device frame) holds the tool as the robot starts, as
#   teleop-console --headless --scenario delay-stiff-passivity-off --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
