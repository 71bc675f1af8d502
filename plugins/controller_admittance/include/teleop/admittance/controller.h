#pragma once
/// \file The "admittance" controller: tool gravity compensation -> reference saturation ->
/// admittance filter, as in the paper's "Robot interaction control". Sign conventions:
///  - the F/T sensor measures the reaction of the environment on the tool (sensor = R_e frame);
///  - f_e (exerted force) = - compensated measured force; the filter solves
///    M_d e'' + K_D e' + K_P e = f_e - f_d with e = p_d - p_c in R_e;
///  - p_c^Rb = p_d^Rb - R_Re^Rb e (the paper's p_c^Rb = p_d^Rb + R p_c^Re with p_c^Re = -e),
///    so pressing on a surface moves p_c back out of it by |f| / K_P at steady state;
///  - q_c = q_h (the paper's q_c = q_d).
/// See docs/controllers.md for the full description and the parameter table.
#include <memory>

#include "teleop/admittance/admittance_filter.h"
#include "teleop/admittance/gravity_compensation.h"
#include "teleop/admittance/held_inputs.h"
#include "teleop/admittance/reference_saturation.h"
#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::admittance {

/// Identity (plugin.json) and parameter table.
teleop::BlockInfo block_info();

/// Validates `values` against block_info().params (unknown keys, ranges, cross-checks; throws
/// ConfigError naming the key) and builds an AdmittanceController. Missing keys take defaults.
std::unique_ptr<teleop::Controller> make_controller(const ParamValues& values,
                                                    const BlockContext& ctx);

/// The composed controller; step() is allocation-free.
class AdmittanceController final
    : public teleop::RetunableBlock<AdmittanceController, teleop::Controller> {
 public:
  /// Builds the three blocks from fully resolved, validated values.
  AdmittanceController(const ParamValues& resolved, const BlockContext& ctx);

  /// e = e' = 0, p_d = p_c = current.p, q_c = current.q, saturation released.
  void reset(const Pose& current) noexcept override;
  /// One control tick. Non-finite inputs are replaced by the last finite ones.
  void step(const ControllerInputs& in, ControllerOutputs& out) noexcept override;
  /// Live retune: takes the filter state, the saturation latches, p_c and the held inputs of
  /// `previous`; the gains and everything derived from them stay this block's own.
  void copy_state(const AdmittanceController& previous) noexcept;

  /// The admittance filter (for tests and diagnostics).
  const AdmittanceFilter& filter() const noexcept { return filter_; }
  /// The reference saturation (for tests and diagnostics).
  const ReferenceSaturation& saturation() const noexcept { return saturation_; }

 private:
  ToolGravityCompensation gravity_;
  AdmittanceFilter filter_;
  ReferenceSaturation saturation_;
  // State (preallocated, fixed size).
  Vec3 p_c_ = Vec3::Zero();
  HeldInputs held_;
};

}  // namespace teleop::admittance
