#include "teleop/estimated_bound/tracking_model.h"

#include <algorithm>
#include <cmath>

#include "require.h"
#include "teleop/core/param_fields.h"

namespace teleop::estimated_bound {

namespace {
constexpr double kPi = 3.14159265358979323846;
using Params = TrackingModel::Params;

ParamFields<Params> fields() {
  return {
      field("tracking.bandwidth", "Hz", &Params::bandwidth_hz, 0.0, 1e3,
            "Natural frequency of the arm's position servo in the prediction (0: ideal "
            "tracking; the Simbody arm's joint servo: 30 Hz)."),
      field("tracking.damping_ratio", "", &Params::damping_ratio, 0.05, 10.0,
            "Damping ratio of the arm's position servo (the Simbody arm's: 1)."),
      field("tracking.compliance", "m/N", &Params::compliance, 0.0, 1e-2,
            "Tip deflection behind the command per newton of contact force (1 / (apparent "
            "mass x bandwidth^2)); needs tracking.bandwidth > 0."),
  };
}
}  // namespace

ParamTable TrackingModel::param_table() { return teleop::param_table(fields()); }

TrackingModel::Params TrackingModel::params_from(const ParamValues& v) {
  return stored_params(fields(), v);
}

TrackingModel::TrackingModel(const Params& p) : params_(p), w_(2.0 * kPi * p.bandwidth_hz) {
  require(p.dt > 0.0 && std::isfinite(p.dt), "rate_hz", "must give a positive period");
  require(p.bandwidth_hz >= 0.0 && std::isfinite(p.bandwidth_hz), "tracking.bandwidth",
          "must be >= 0");
  // Semi-implicit Euler of the servo is stable for w dt (zeta + sqrt(zeta^2 + ...)) < 2; keep a
  // wide margin so the force feedback (which raises the frequency) stays resolved.
  require(w_ * p.dt * (p.damping_ratio + 1.0) < 1.0, "tracking.bandwidth",
          "is too high for the control rate");
  require(p.damping_ratio > 0.0, "tracking.damping_ratio", "must be positive");
  require(p.compliance >= 0.0 && std::isfinite(p.compliance), "tracking.compliance",
          "must be >= 0");
  require(p.compliance == 0.0 || p.bandwidth_hz > 0.0, "tracking.compliance",
          "needs tracking.bandwidth > 0 (an ideal servo has no compliance)");
}

void TrackingModel::advance(double s_c, double f, State& st) const noexcept {
  const double dt = params_.dt;
  if (w_ <= 0.0) {
    st.x_rate = (s_c - st.x) / dt;
    st.x = s_c;
    st.s_c = s_c;
    return;
  }
  const double s_c_rate = (s_c - st.s_c) / dt;
  const double target = s_c - params_.compliance * std::max(0.0, f);
  st.x_rate +=
      dt * (w_ * w_ * (target - st.x) + 2.0 * params_.damping_ratio * w_ * (s_c_rate - st.x_rate));
  st.x += dt * st.x_rate;
  st.s_c = s_c;
}

double TrackingModel::steady_state(double s_c, double f) const noexcept {
  return s_c - params_.compliance * std::max(0.0, f);
}

}  // namespace teleop::estimated_bound
