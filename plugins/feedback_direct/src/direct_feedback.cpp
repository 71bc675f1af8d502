#include "teleop/direct_feedback/direct_feedback.h"

#include "block_identity.h"
#include "teleop/core/param_fields.h"

namespace teleop::direct_feedback {

namespace {
using Params = DirectFeedback::Params;

ParamFields<Params> fields() {
  return {
      live(field("scale", "", &Params::scale, 0.0, 100.0,
                 "Scale from the measured tool force to the rendered stylus force.")),
      live(field("force_limit", "N", &Params::force_limit, 0.0, 1e4,
                 "Largest rendered force magnitude; 0 means no limit besides the device's own.")),
  };
}
}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  return std::make_unique<DirectFeedback>(read_params(kBlockId, fields(), values));
}

DirectFeedback::DirectFeedback(const Params& p) : params_(p) {
  check_params(kBlockId, fields(), p);
}

void DirectFeedback::step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept {
  const Vec3 f = params_.scale * (in.R_rb_to_hb * (in.q_e.normalized() * in.force_ee));
  // force_limit 0 = none of its own: only the device's limit applies.
  const double own = params_.force_limit > 0.0 ? params_.force_limit : in.device_force_limit;
  clamp_feedback(f, own, in.device_force_limit, out);
}

}  // namespace teleop::direct_feedback
