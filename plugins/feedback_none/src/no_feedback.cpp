#include "teleop/no_feedback/no_feedback.h"

#include "block_identity.h"

namespace teleop::no_feedback {

BlockInfo block_info() { return declared_block_info(); }

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  resolve_params("none", block_info().params, values);
  return std::make_unique<NoFeedback>();
}

void NoFeedback::step(const FeedbackInputs&, FeedbackOutputs& out) noexcept {
  out.force_device.setZero();
  out.clamped = false;
}

}  // namespace teleop::no_feedback
