# Scenario C (virtualized feedback + reference saturation at 12 N) with a real 3D Systems Touch
# (or Touch X / Phantom) through OpenHaptics instead of the simulated operator: you write on the
# Simbody blackboard with the stylus. Needs the openhaptics plugin (built with -DOPENHAPTICS_ROOT;
# `teleop-console --list-plugins` says whether it is). Every other value is scenario C's
# (docs/experiment.md). Before the first run, go through the checklist in docs/devices.md
# ("First run on real hardware"); start with `--set feedback.plugin=none`.
# Press the stylus's first (dark grey) button once to engage, again to disengage; hold the second
# to reposition the stylus without moving the robot (clutch).
name: "Scenario C with a Touch (OpenHaptics)"
description: "Paper scenario C with a real 3D Systems Touch: virtualized feedback and reference saturation at 12 N."
duration: 120.0
rate_hz: 1000
seed: 1

device:
  plugin: openhaptics
  device_name: ""          # Touch Setup's device name; empty: the default device
  force_limit: 0           # N; 0: the device's HD_NOMINAL_MAX_FORCE (Touch: 3.3 N)
  engage_button: 1         # HD_DEVICE_BUTTON_1 toggles engagement
  clutch_button: 2         # HD_DEVICE_BUTTON_2 held: clutch (reposition)
  engage_mode: toggle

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
  damping: [200.0, 200.0, 141.0]     # K_D = 2 sqrt(K_P M_d)
  stiffness: [5000.0, 5000.0, 2500.0]  # K_P
  tool: { mass: 0.3, com: [0, 0, -0.07] }
  saturation: { enabled: true, threshold: [12, 12, 12], env_stiffness: [2.0e4, 2.0e4, 2.0e4] }

feedback:
  plugin: virtual_spring_damper
  stiffness: [25, 25, 25]            # K_h (docs/experiment.md)
  damping: [2, 2, 2]                 # D_h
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

# Alignment gate: off until you register your device. Hold the stylus in its home pose, run
# `teleop-console --headless --scenario touch-C --register-alignment` (or press "Register alignment
# here" in the Teleop dock and save the scenario), put the printed tool_rotation here and set
# align_tolerance (10 deg in the simulated scenarios): after every clutch the robot then follows
# only once the stylus is back within that angle of the tool.
teleop:
  align_tolerance: 0                 # deg; 0: gate off
