#pragma once
/// \file The "measured_cosh" feedback (paper, Scenario A): the measured contact force mapped onto
/// the haptic device through a hyperbolic cosine.
///
///   f^Hb     = R_Rb^Hb R_Re^Rb f^Re          (f = measured reaction on the tool, so the stylus is
///                                             pushed back out of the surface)
///   f_bar^Hb = |R_Rb^Hb R_Re^Rb| f_bar^Re    (element-wise absolute value: per-axis maxima > 0)
///   k_j      = ln(4 + sqrt 15) / f_bar_j^Hb  (so cosh(k_j f_bar_j) = 4)
///   f_h,j    = sign(f_j) g(|f_j|)
///
/// with g chosen by `offset`:
///   "rescale" (default): g(a) = (cosh(k a) - 1) * 4/3  -> 0 at 0, 4 N at f_bar, C1 at zero;
///   "keep": the paper's literal g(a) = cosh(k a), applied only above `deadband` (0 below), so the
///           1 N offset of cosh(0) is not rendered in free space.
/// The result is scaled (direction kept) to min(device_force_limit, the device's own limit).
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::measured_cosh {

/// Identity (plugin.json) and parameters.
teleop::BlockInfo block_info();

/// Validates `values` (throws ConfigError naming the key) and builds the block.
std::unique_ptr<teleop::Feedback> make_feedback(const ParamValues& values, const BlockContext& ctx);

/// The measured-force cosh mapping; step() is allocation-free.
class MeasuredCoshFeedback final
    : public teleop::RetunableBlock<MeasuredCoshFeedback, teleop::Feedback> {
 public:
  /// Immutable parameters.
  struct Params {
    Vec3 max_expected_force = Vec3::Constant(12.0);  ///< f_bar^Re per end-effector axis (N), > 0
    double device_force_limit = 3.3;                 ///< output magnitude limit (N)
    bool keep_offset = false;                        ///< true: offset "keep"; false: "rescale"
    double deadband = 0.5;                           ///< contact deadband of "keep" (N)
  };
  /// Validates `p` (throws ConfigError naming the key).
  explicit MeasuredCoshFeedback(const Params& p);
  /// Maps the measured force to the device force.
  void step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept override;
  /// The per-axis mapping g with gain k (exposed for tests): sign(f) g(|f|).
  double map_axis(double f, double k) const noexcept;

 private:
  Params params_;
};

}  // namespace teleop::measured_cosh
