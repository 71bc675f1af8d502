#pragma once
/// \file The "none" feedback: renders zero force on the stylus.
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::no_feedback {

/// Identity (plugin.json) and (empty) parameter table.
teleop::BlockInfo block_info();

/// Validates `values` (any key is unknown: throws ConfigError) and builds the block.
std::unique_ptr<teleop::Feedback> make_feedback(const ParamValues& values, const BlockContext& ctx);

/// Always renders zero force.
class NoFeedback final : public teleop::Feedback {
 public:
  /// Writes a zero force, not clamped.
  void step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept override;
};

}  // namespace teleop::no_feedback
