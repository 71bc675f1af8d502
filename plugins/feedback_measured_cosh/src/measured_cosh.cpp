#include "teleop/measured_cosh/measured_cosh.h"

#include <algorithm>
#include <cmath>

#include "block_identity.h"
#include "teleop/core/param_fields.h"

namespace teleop::measured_cosh {

namespace {
// ln(4 + sqrt(15)) = acosh(4): cosh of it is exactly 4.
const double kLn4 = std::log(4.0 + std::sqrt(15.0));
// cosh(50) ~ 2.6e21 stays finite; the clamp scales it down anyway.
constexpr double kMaxArgument = 50.0;
}  // namespace

namespace {
using Params = MeasuredCoshFeedback::Params;

ParamFields<Params> fields() {
  return {
      live(field("max_expected_force", "N", &Params::max_expected_force, 1e-3, 1e4,
                 "Maximum expected contact force per end-effector axis (rendered as 4 N).")),
      live(field("device_force_limit", "N", &Params::device_force_limit, 0.0, 100.0,
                 "Peak rendered force; the output magnitude is scaled down to it.")),
      choice_field("offset", &Params::keep_offset, {{"rescale", false}, {"keep", true}},
                   "cosh(0) = 1 handling: rescale to 0 at zero force, or keep above the deadband."),
      live(field("deadband", "N", &Params::deadband, 0.0, 1e3,
                 "With offset 'keep': forces below this magnitude render nothing.")),
  };
}
}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  return std::make_unique<MeasuredCoshFeedback>(read_params(kBlockId, fields(), values));
}

MeasuredCoshFeedback::MeasuredCoshFeedback(const Params& p) : params_(p) {
  check_params(kBlockId, fields(), p);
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
