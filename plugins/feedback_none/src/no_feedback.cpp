#include "teleop/no_feedback/no_feedback.h"

namespace teleop::no_feedback {

BlockInfo block_info() {
  BlockInfo info;
  info.id = "none";
  info.kind = BlockKind::kFeedback;
  info.version = "1.0.0";
  info.description = "No force feedback: the stylus is left free.";
  return info;
}

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  resolve_params("none", block_info().params, values);
  return std::make_unique<NoFeedback>();
}

void NoFeedback::step(const FeedbackInputs&, FeedbackOutputs& out) noexcept {
  out.force_device.setZero();
  out.clamped = false;
}

}  // namespace teleop::no_feedback
