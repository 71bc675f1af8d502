#pragma once
/// \file `remote_ideal_point`: the analytic plant for tests. A kinematic point robot whose tool
/// tip reaches the commanded pose exactly, against a planar wall:
///  - normal force  F_n = max(0, k d + c d'), d = penetration depth along the wall normal;
///  - friction      F_t = -mu F_n tanh(|v_t| / v_eps) v_t / |v_t| (regularised Coulomb);
///  - wrist sensor  (end-effector frame) = R^T (F_contact + m g) + bias + N(0, noise_std^2),
///    torque = com x (m R^T g) (the tip is the sensor origin, so contact adds no torque).
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::ideal_point {

/// Identity (plugin.json) and parameters of the ideal point robot.
BlockInfo block_info();
/// Builds the plant; validates parameters (throws ConfigError).
std::unique_ptr<Remote> make_remote(const ParamValues& values, const BlockContext& ctx);

}  // namespace teleop::ideal_point
