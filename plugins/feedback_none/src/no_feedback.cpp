#include "teleop/no_feedback/no_feedback.h"

namespace teleop::no_feedback {

BlockInfo block_info() {
  return {.id = "none",
          .kind = BlockKind::kFeedback,
          .version = "1.0.0",
          .description = "No force feedback: the stylus is left free."};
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
