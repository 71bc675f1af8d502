# Scenario C (virtualized feedback + reference saturation at 12 N) with a real Force Dimension
# omega.x / delta.x / sigma.x (or a Novint Falcon through the Force Dimension SDK) instead of the
# simulated operator. Needs the dhd plugin (built with -DFORCEDIMENSION_ROOT; `teleop-console
# --list-plugins` says whether it is). The adapter turns DHD's frame into the console's device
# frame, so the mapping is scenario C's. Every other value is scenario C's, including the 3.3 N
# cap on the rendered force (the Touch's peak, docs/experiment.md): raise
# feedback.device_force_limit only after the checklist in docs/devices.md ("First run on real
# hardware"); start with `--set feedback.plugin=none`.
# Press the device's first button (the centre button of a Falcon) once to engage, again to
# disengage.
name: "Scenario C with a Force Dimension device (DHD)"
description: "Paper scenario C with a real Force Dimension device or Novint Falcon: virtualized feedback and reference saturation at 12 N."
duration: 120.0
rate_hz: 1000
seed: 1

device:
  plugin: dhd
  device_index: -1         # the first device found
  calibration: require     # refuse an uncalibrated device; `auto` lets DRD calibrate it (it moves!)
  force_limit: 0           # N; 0: the device's own limit (dhdGetMaxForce, else its datasheet's)
  engage_button: 0         # toggles engagement
  clutch_button: -1        # none (a Falcon has four buttons: e.g. 1 to clutch)
  engage_mode: toggle
  servo_rate: 1000         # Hz, the adapter's servo thread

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
# `teleop-console --headless --scenario dhd-C --register-alignment` (or press "Register alignment
# here" in the Teleop dock and save the scenario), put the printed tool_rotation here and set
# align_tolerance (10 deg in the simulated scenarios): after every clutch the robot then follows
# only once the stylus is back within that angle of the tool.
teleop:
  align_tolerance: 0                 # deg; 0: gate off
