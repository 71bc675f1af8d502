# Freehand reference (paper, Experiments): the simulated operator writes "ACG" directly on a
# force-sensed board. No robot, no haptic device: the pen is the operator's hand, and the board
# force is what they feel. The paper's human figures are mean -7.25 N, peak -12.16 N (EE z).
#
# Composed from ordinary plugins, no engine special case (docs/operator.md, "Freehand through the
# engine"):
#  - device simulated_operator, mode freehand: no device model (no force clamp, encoder, end stops
#    or apparent mass); the operator aims for press.target_force;
#  - filter window 1: nothing between the hand and the chalk;
#  - controller passthrough: the "tool" is exactly where the hand is (p_c = p_d = p_h);
#  - remote ideal_point: the board, a spring-damper plane 10 mm below the start point, contact
#    stiffness and damping as run_freehand()'s FreehandBoard. The tool points down into it (the
#    default initial_rpy), so pressing reads negative along the EE z axis;
#  - feedback direct: the hand feels the measured reaction itself, unclamped.
name: "Freehand ACG"
description: "Simulated operator writing ACG on a force-sensed board (the human reference)."
duration: 18.0
rate_hz: 1000
seed: 1

device:
  plugin: simulated_operator
  mode: freehand
  text: ACG

mapping:
  rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]   # device z (towards the operator) = board normal

filter:
  window: 1

controller:
  plugin: passthrough

feedback:
  plugin: direct

remote:
  plugin: ideal_point
  initial_position: [0, 0, 0.01]                # board gap 10 mm
  wall: { point: [0, 0, 0], normal: [0, 0, 1], stiffness: 5.0e4, damping: 40, friction: 0.0 }

contact:                                        # "in contact" above 0.2 N, as run_freehand()
  contact_threshold: 0.2
  release_threshold: 0.2

safety:
  force_limit: 150

metrics:
  human_mean_N: -7.25
  human_peak_N: -12.16
  axis: z

# The alignment gate (docs/gui.md): after every engage (a clutch release, a scenario switch) the
# robot follows only once the stylus is within align_tolerance of its registered orientation:
# the stylus at rest (identity in the device frame) holds the tool as the robot starts, as
#   teleop-console --headless --scenario freehand --register-alignment
# prints it.
teleop:
  align_tolerance: 10                # deg
  tool_rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
