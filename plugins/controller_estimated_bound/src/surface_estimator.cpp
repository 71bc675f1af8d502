#include "teleop/estimated_bound/surface_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "require.h"
#include "teleop/core/param_fields.h"

namespace teleop::estimated_bound {

namespace {
// The fit works in millimetres (k in N/mm): theta's entries are then all O(10) and the normal
// matrix is well conditioned.
constexpr double kUnit = 1e-3;
using Params = SurfaceEstimator::Params;

ParamFields<Params> fields() {
  return {
      field("estimator.forgetting", "", &Params::forgetting, 0.9, 1.0,
            "Forgetting factor of the least-squares fit per contact sample (memory "
            "1 / (1 - lambda) samples)."),
      field("estimator.stiffness_prior", "N/m", &Params::stiffness_prior, 1.0, 1e8,
            "Prior mean of the environment stiffness K_e."),
      field("estimator.stiffness_prior_std", "N/m", &Params::stiffness_prior_std, 1.0, 1e8,
            "Prior standard deviation of K_e."),
      field("estimator.slope_prior_std", "", &Params::slope_prior_std, 1e-6, 10.0,
            "Prior standard deviation of the surface slope (tan of its tilt)."),
      field("estimator.offset_prior_std", "m", &Params::offset_prior_std, 1e-6, 1.0,
            "Prior standard deviation of the rest position around the first contact's "
            "guess."),
      field("estimator.noise_std", "N", &Params::noise_std, 1e-6, 100.0,
            "Force model error per sample (sensor noise, friction, dynamics)."),
      field("estimator.contact_force", "N", &Params::contact_force, 0.0, 1e3,
            "Samples pressing harder than this update the fit."),
      field("estimator.confidence_std", "m", &Params::confidence_std, 1e-7, 1.0,
            "Rest-position standard deviation at which the confidence is 0.5."),
      field("estimator.stiffness_min", "N/m", &Params::stiffness_min, 1.0, 1e8,
            "Softest plausible environment (the estimate is clamped to it)."),
      field("estimator.stiffness_max", "N/m", &Params::stiffness_max, 1.0, 1e9,
            "Stiffest plausible environment (the estimate is clamped to it; the "
            "conservative fallback assumes it)."),
  };
}
}  // namespace

ParamTable SurfaceEstimator::param_table() { return teleop::param_table(fields()); }

SurfaceEstimator::Params SurfaceEstimator::params_from(const ParamValues& v) {
  return stored_params(fields(), v);
}

SurfaceEstimator::SurfaceEstimator(const Params& p) : params_(p) {
  require(p.forgetting > 0.0 && p.forgetting <= 1.0, "estimator.forgetting", "must be in (0, 1]");
  require(p.stiffness_prior > 0.0 && std::isfinite(p.stiffness_prior), "estimator.stiffness_prior",
          "must be positive");
  require(p.stiffness_prior_std > 0.0, "estimator.stiffness_prior_std", "must be positive");
  require(p.slope_prior_std > 0.0, "estimator.slope_prior_std", "must be positive");
  require(p.offset_prior_std > 0.0, "estimator.offset_prior_std", "must be positive");
  require(p.noise_std > 0.0, "estimator.noise_std", "must be positive");
  require(p.contact_force >= 0.0, "estimator.contact_force", "must be >= 0");
  require(p.confidence_std > 0.0, "estimator.confidence_std", "must be positive");
  require(p.stiffness_min > 0.0 && p.stiffness_min <= p.stiffness_max, "estimator.stiffness_min",
          "must be positive and <= estimator.stiffness_max");
  require(p.stiffness_prior >= p.stiffness_min && p.stiffness_prior <= p.stiffness_max,
          "estimator.stiffness_prior", "must lie in [estimator.stiffness_min, stiffness_max]");
  const double k = p.stiffness_prior * kUnit;  // N/mm
  const double sk = p.stiffness_prior_std * kUnit;
  const double sg = k * p.slope_prior_std;
  const double sc = k * p.offset_prior_std / kUnit;
  prior_info_diag_ << 1.0 / (sk * sk), 1.0 / (sg * sg), 1.0 / (sg * sg), 1.0 / (sc * sc);
  reset();
}

void SurfaceEstimator::reset() noexcept {
  a_.setZero();
  b_.setZero();
  theta0_.setZero();
  theta_.setZero();
  cov_ = prior_info_diag_.cwiseInverse().asDiagonal();
  has_surface_ = false;
  samples_ = 0;
}

void SurfaceEstimator::update(const Sample& x) noexcept {
  if (!(x.f_n > params_.contact_force) || !std::isfinite(x.f_n) || !std::isfinite(x.s) ||
      !std::isfinite(x.u) || !std::isfinite(x.w)) {
    return;
  }
  if (!has_surface_) {  // the first contact fixes the origin and centres the prior on it
    has_surface_ = true;
    s_ref_ = x.s;
    u_ref_ = x.u;
    w_ref_ = x.w;
    const double k = params_.stiffness_prior * kUnit;
    theta0_ << k, 0.0, 0.0, -x.f_n;  // c0 = -f / k: the rest position is behind the tip
  }
  Vec4 phi;
  phi << (x.s - s_ref_) / kUnit, -(x.u - u_ref_) / kUnit, -(x.w - w_ref_) / kUnit, -1.0;
  const double lambda = params_.forgetting;
  a_ = lambda * a_ + phi * phi.transpose();
  b_ = lambda * b_ + phi * x.f_n;
  ++samples_;
  solve();
}

void SurfaceEstimator::contradict(double s, double u, double w) noexcept {
  if (!has_surface_ || !std::isfinite(s) || !std::isfinite(u) || !std::isfinite(w)) return;
  Vec4 phi;
  phi << (s - s_ref_) / kUnit, -(u - u_ref_) / kUnit, -(w - w_ref_) / kUnit, -1.0;
  a_ = params_.forgetting * a_ + phi * phi.transpose();
  b_ = params_.forgetting * b_;  // f_n = 0
  ++samples_;
  solve();
}

void SurfaceEstimator::solve() noexcept {
  const double inv_var = 1.0 / (params_.noise_std * params_.noise_std);
  Mat4 info = a_ * inv_var;
  info.diagonal() += prior_info_diag_;
  const Vec4 rhs = prior_info_diag_.cwiseProduct(theta0_) + b_ * inv_var;
  const Eigen::LDLT<Mat4> ldlt(info);
  theta_ = ldlt.solve(rhs);
  cov_ = ldlt.solve(Mat4::Identity());
}

SurfaceEstimator::Estimate SurfaceEstimator::at(double u, double w) const noexcept {
  Estimate e;
  e.has_surface = has_surface_;
  e.stiffness = params_.stiffness_prior;
  if (!has_surface_) return e;
  const double kmin = params_.stiffness_min * kUnit;
  const double kmax = params_.stiffness_max * kUnit;
  const double k = std::clamp(theta_[0], kmin, kmax);
  const double ur = (u - u_ref_) / kUnit;
  const double wr = (w - w_ref_) / kUnit;
  const double s0 = (theta_[1] * ur + theta_[2] * wr + theta_[3]) / k;  // mm from s_ref
  Vec4 grad;
  grad << -s0 / k, ur / k, wr / k, 1.0 / k;
  const double var = std::max(0.0, grad.dot(cov_ * grad));
  e.stiffness = k / kUnit;
  e.stiffness_std = std::sqrt(std::max(0.0, cov_(0, 0))) / kUnit;
  e.rest = s_ref_ + s0 * kUnit;
  e.rest_std = std::sqrt(var) * kUnit;
  const double r = e.rest_std / params_.confidence_std;
  e.confidence = 1.0 / (1.0 + r * r);
  if (!std::isfinite(e.rest) || !std::isfinite(e.rest_std)) {  // never expected; stay safe
    e.rest = s_ref_;
    e.rest_std = 1.0;
    e.confidence = 0.0;
  }
  return e;
}

}  // namespace teleop::estimated_bound
