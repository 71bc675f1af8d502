#pragma once
/// \file The "passthrough" controller: no admittance, no saturation. The commanded pose is the
/// operator's filtered pose, p_c = p_d = p_h and q_c = q_h, so the remote tool tip follows the
/// hand exactly (freehand writing: the remote is the operator's own pen on a force-sensed board).
/// The force outputs are what the admittance controller reports, so feedback strategies and
/// metrics see the same signals: force_ee = the sensor force minus the tool weight (the reaction
/// of the environment on the tool, R_e), force_base = R_Re^Rb force_ee. The admittance error and
/// its rate are zero, no axis is ever saturated.
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::passthrough {

/// Identity (plugin.json) and parameters; the parameters are the tool-gravity compensation's
/// (tool.mass, tool.com, gravity).
BlockInfo block_info();

/// Validates `values` (unknown keys, ranges; throws ConfigError naming the key) and builds the
/// controller.
std::unique_ptr<Controller> make_controller(const ParamValues& values, const BlockContext& ctx);

}  // namespace teleop::passthrough
