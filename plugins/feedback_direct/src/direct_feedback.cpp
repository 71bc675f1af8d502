#include "teleop/direct_feedback/direct_feedback.h"

#include <cmath>

namespace teleop::direct_feedback {

BlockInfo block_info() {
  BlockInfo info;
  info.id = "direct";
  info.kind = BlockKind::kFeedback;
  info.version = "1.0.0";
  info.description =
      "The measured contact force itself, rotated into the device frame (no shaping; clamped "
      "only to the device and an optional limit).";
  info.params = {
      scalar_param("scale", "", 1.0, 0.0, 100.0,
                   "Scale from the measured tool force to the rendered stylus force."),
      scalar_param("force_limit", "N", 0.0, 0.0, 1e4,
                   "Largest rendered force magnitude; 0 means no limit besides the device's own."),
  };
  return info;
}

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  const ParamValues v = resolve_params("direct", block_info().params, values);
  DirectFeedback::Params p;
  p.scale = v.scalar("scale");
  p.force_limit = v.scalar("force_limit");
  return std::make_unique<DirectFeedback>(p);
}

DirectFeedback::DirectFeedback(const Params& p) : params_(p) {
  if (!(p.scale >= 0.0) || !std::isfinite(p.scale)) {
    throw ConfigError("direct: parameter 'scale' must be a finite value >= 0");
  }
  if (!(p.force_limit >= 0.0) || !std::isfinite(p.force_limit)) {
    throw ConfigError("direct: parameter 'force_limit' must be a finite value >= 0");
  }
}

void DirectFeedback::step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept {
  const Vec3 f = params_.scale * (in.R_rb_to_hb * (in.q_e.normalized() * in.force_ee));
  // force_limit 0 = none of its own: only the device's limit applies.
  const double own = params_.force_limit > 0.0 ? params_.force_limit : in.device_force_limit;
  clamp_feedback(f, own, in.device_force_limit, out);
}

}  // namespace teleop::direct_feedback
