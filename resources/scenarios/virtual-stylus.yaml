# Write on the blackboard with the mouse: the Simbody UR5e-class arm of the blackboard demo, driven
# by the virtual stylus (no hardware). In the GUI's "Device" dock: press E (or the Engage button),
# drag in the pad to move in the board plane, roll the wheel down (or S / PageDown) to press on the
# board, up (W / PageUp) to lift. Disengage (E) to reposition the stylus without moving the robot.
# The force you would feel (virtual feedback, scenario C) is drawn as an arrow and a bar; it turns
# red near the device limit (3.3 N). Headless runs hold the stylus still at its start position.
name: "Virtual stylus at the blackboard"
description: "Drive the Simbody arm with the mouse pad (virtual stylus): virtual feedback with saturation."
duration: 600.0
rate_hz: 1000
seed: 1

device:
  plugin: virtual_stylus
  workspace: [0.16, 0.12, 0.12]   # box around the start (m): deeper than a Touch (0.07) so the
                                  # board (23 mm) and saturation are reachable without clutching
  max_speed: 0.15                 # a mouse jump becomes a ramp at 0.15 m/s (gentle touchdowns)
  smoothing: 0.02
  force_limit: 3.3
  normal_step: 0.002              # 2 mm per wheel notch / key press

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
#   teleop-console --headless --scenario virtual-stylus --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
