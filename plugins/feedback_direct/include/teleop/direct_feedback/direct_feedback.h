#pragma once
/// \file The "direct" feedback: the measured contact force itself, rotated into the device frame,
///   f^Hb = scale * R_Rb^Hb R_Re^Rb f^Re      (f = measured reaction on the tool),
/// so the stylus is pushed back out of the surface exactly as the tool is. No shaping and no
/// clamp of its own unless `force_limit` > 0; the device's own force_limit() is always honoured
/// (a device model without limits, e.g. simulated_operator in freehand mode, reports 1e9).
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::direct_feedback {

/// Identity (plugin.json) and parameters.
BlockInfo block_info();

/// Validates `values` (throws ConfigError naming the key) and builds the block.
std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext& ctx);

/// The direct force feedback; step() is allocation-free.
class DirectFeedback final : public RetunableBlock<DirectFeedback, Feedback> {
 public:
  /// Immutable parameters.
  struct Params {
    double scale = 1.0;        ///< force scaling from the tool to the stylus (>= 0)
    double force_limit = 0.0;  ///< output magnitude limit (N); 0 = none of its own
  };
  /// Validates `p` (throws ConfigError naming the key).
  explicit DirectFeedback(const Params& p);
  /// Rotates and scales the measured force; clamps it (direction kept) to the limits.
  void step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept override;

 private:
  Params params_;
};

}  // namespace teleop::direct_feedback
