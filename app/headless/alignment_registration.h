#pragma once
/// \file `--register-alignment`: registers the stylus to the tool for the alignment gate.
#include <cstdio>

namespace teleop {
class Session;
}

namespace teleop::app {

/// Runs the first tick of `session` and prints, as a `teleop:` YAML section on `out`, the
/// tool_rotation under which the device's first stylus orientation is aligned with the robot's
/// initial orientation (TeleopModes::registered_tool_rotation), with the gate's angle under the
/// scenario's current tool_rotation. Hold the stylus in its home pose while it runs.
void print_alignment_registration(Session& session, std::FILE* out);

}  // namespace teleop::app
