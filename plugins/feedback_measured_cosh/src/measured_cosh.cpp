#include "teleop/measured_cosh/measured_cosh.h"

#include <algorithm>
#include <cmath>

namespace teleop::measured_cosh {

namespace {
// ln(4 + sqrt(15)) = acosh(4): cosh of it is exactly 4.
const double kLn4 = std::log(4.0 + std::sqrt(15.0));
// cosh(50) ~ 2.6e21 stays finite; the clamp scales it down anyway.
constexpr double kMaxArgument = 50.0;
}  // namespace

BlockInfo block_info() {
  BlockInfo info;
  info.id = "measured_cosh";
  info.kind = BlockKind::kFeedback;
  info.version = "1.0.0";
  info.description = "Measured contact force rendered through a hyperbolic-cosine mapping.";
  info.params = {
      vec3_param("max_expected_force", "N", Vec3::Constant(12.0), 1e-3, 1e4,
                 "Maximum expected contact force per end-effector axis (rendered as 4 N)."),
      scalar_param("device_force_limit", "N", 3.3, 0.0, 100.0,
                   "Peak rendered force; the output magnitude is scaled down to it."),
      string_param("offset", "rescale", {"rescale", "keep"},
                   "cosh(0) = 1 handling: rescale to 0 at zero force, or keep above the deadband."),
      scalar_param("deadband", "N", 0.5, 0.0, 1e3,
                   "With offset 'keep': forces below this magnitude render nothing."),
  };
  return info;
}

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  const ParamValues v = resolve_params("measured_cosh", block_info().params, values);
  MeasuredCoshFeedback::Params p;
  p.max_expected_force = v.vec3("max_expected_force");
  p.device_force_limit = v.scalar("device_force_limit");
  p.keep_offset = v.text("offset") == "keep";
  p.deadband = v.scalar("deadband");
  return std::make_unique<MeasuredCoshFeedback>(p);
}

MeasuredCoshFeedback::MeasuredCoshFeedback(const Params& p) : params_(p) {
  if (!(p.max_expected_force.minCoeff() > 0.0) || !all_finite(p.max_expected_force)) {
    throw ConfigError("measured_cosh: parameter 'max_expected_force' must be positive");
  }
  if (!(p.device_force_limit >= 0.0)) {
    throw ConfigError("measured_cosh: parameter 'device_force_limit' must be >= 0");
  }
  if (!(p.deadband >= 0.0)) throw ConfigError("measured_cosh: parameter 'deadband' must be >= 0");
}

double MeasuredCoshFeedback::map_axis(double f, double k) const noexcept {
  const double a = std::abs(f);
  const double c = std::cosh(std::min(k * a, kMaxArgument));
  double g = 0.0;
  if (params_.keep_offset) {
    g = a > params_.deadband ? c : 0.0;
  } else {
    g = (c - 1.0) * (4.0 / 3.0);
  }
  return f < 0.0 ? -g : g;
}

void MeasuredCoshFeedback::step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept {
  const Mat3 m = in.R_rb_to_hb * in.q_e.normalized().toRotationMatrix();
  const Vec3 f = m * in.force_ee;
  const Vec3 f_max = m.cwiseAbs() * params_.max_expected_force;
  Vec3 rendered;
  for (int j = 0; j < 3; ++j) rendered[j] = map_axis(f[j], kLn4 / f_max[j]);
  clamp_feedback(rendered, params_.device_force_limit, in.device_force_limit, out);
}

}  // namespace teleop::measured_cosh
