#include "teleop/admittance/reference_saturation.h"

#include <algorithm>
#include <cmath>

#include "teleop/core/param_fields.h"

namespace teleop::admittance {

namespace {
using Params = ReferenceSaturation::Params;

ParamFields<Params> fields() {
  return {
      field("saturation.enabled", &Params::enabled,
            "Saturate the motion reference when the contact force exceeds the threshold."),
      field("saturation.threshold", "N", &Params::threshold, 1e-3, 1e4,
            "Activation threshold f_th per robot base axis."),
      field("saturation.env_stiffness", "N/m", &Params::env_stiffness, 1.0, 1e9,
            "Estimated environment stiffness K_e per robot base axis."),
      field("saturation.release_fraction", "", &Params::release_fraction, 0.0, 1.0,
            "An axis may release once its force is below this fraction of f_th."),
      field("saturation.release_hold", "s", &Params::release_hold_s, 0.0, 10.0,
            "Time the release condition must hold before the axis releases."),
  };
}
}  // namespace

ParamTable ReferenceSaturation::param_table() { return teleop::param_table(fields()); }

ReferenceSaturation::Params ReferenceSaturation::params_from(const ParamValues& values,
                                                             const Vec3& kp, double dt) {
  Params p;
  store_params(fields(), values, p);
  p.admittance_stiffness = kp;
  p.dt = dt;
  return p;
}

ReferenceSaturation::ReferenceSaturation(const Params& p) : params_(p) {
  if (!(p.dt > 0.0)) throw ConfigError("admittance: the sample period must be positive");
  check_params("admittance", fields(), p);
  // K_eq = K_P K_e / (K_P + K_e) needs K_P > 0 on every axis the saturation may latch.
  if (p.enabled && !(p.admittance_stiffness.minCoeff() > 0.0)) {
    throw ConfigError(
        "admittance: parameter 'stiffness' must be positive on every axis when "
        "saturation.enabled is true (K_eq = K_P K_e / (K_P + K_e) would be 0)");
  }
  hold_ticks_ = std::max(1L, std::lround(p.release_hold_s / p.dt));
}

void ReferenceSaturation::reset() noexcept { axes_ = {}; }

void ReferenceSaturation::step(const Inputs& in, Outputs& out) noexcept {
  out.activations = 0;
  // K_P seen along the base axes (see the header): |R| diag(K_P).
  const Vec3 kp_base = in.R_e_to_b.cwiseAbs() * params_.admittance_stiffness;
  for (int j = 0; j < 3; ++j) {
    Axis& ax = axes_[static_cast<size_t>(j)];
    const double f = in.force_base[j];
    const double th = params_.threshold[j];
    const bool force_ok = std::isfinite(f);
    if (!ax.latched && params_.enabled && force_ok && std::abs(f) > th) {
      const double kp = kp_base[j];
      const double ke = params_.env_stiffness[j];
      const double k_eq = kp * ke / (kp + ke);
      ax.latched = true;
      ax.into = f > 0.0 ? -1.0 : 1.0;
      ax.limit = in.p_c_last[j] + ax.into * th / k_eq;
      ax.quiet_ticks = 0;
      ++out.activations;
    }
    double p_d = in.p_h[j];
    if (ax.latched) {
      if (ax.into * (in.p_h[j] - ax.limit) > 0.0) {
        p_d = ax.limit;  // p_h is beyond the limit: hold the reference on it
        ax.quiet_ticks = 0;
      } else if (force_ok && std::abs(f) < params_.release_fraction * th) {
        if (++ax.quiet_ticks >= hold_ticks_) ax.latched = false;
      } else {
        ax.quiet_ticks = 0;
      }
    }
    out.p_d[j] = p_d;
    out.limit[j] = ax.limit;
    out.saturated[static_cast<size_t>(j)] = ax.latched;
  }
}

}  // namespace teleop::admittance
