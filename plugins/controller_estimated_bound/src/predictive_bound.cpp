#include "teleop/estimated_bound/predictive_bound.h"

#include <algorithm>
#include <cmath>

#include "require.h"
#include "teleop/core/param_fields.h"

namespace teleop::estimated_bound {

namespace {
constexpr int kBisections = 10;
using Params = PredictiveBound::Params;

ParamFields<Params> fields() {
  return {
      field("bound.force", "N", &Params::force, 0.1, 1e4,
            "Bound on the contact force along the tool axis, transitions included."),
      field("bound.margin", "N", &Params::margin, 0.0, 1e3,
            "The predicted peak must stay this far below bound.force."),
      field("bound.horizon", "s", &Params::horizon_s, 0.01, 2.0,
            "Prediction horizon of the held-reference test."),
      field("bound.approach_speed", "m/s", &Params::approach_speed, 1e-4, 10.0,
            "Reference speed into the surface at the estimated surface."),
      field("bound.approach_time", "s", &Params::approach_time, 1e-3, 10.0,
            "Away from it the reference may go faster by distance / approach_time."),
      field("bound.unknown_speed", "m/s", &Params::unknown_speed, 1e-4, 10.0,
            "Reference speed along the tool axis before the first contact."),
      field("bound.retract_speed", "m/s", &Params::retract_speed, 1e-4, 10.0,
            "Fastest back-off of the reference when holding it became unsafe."),
      field("bound.fallback_margin", "m", &Params::fallback_margin, 0.0, 0.1,
            "While the estimate is not confident, the surface is assumed this much closer "
            "(and as stiff as estimator.stiffness_max)."),
      field("bound.confidence", "", &Params::confidence, 0.0, 1.0,
            "Estimator confidence from which the estimate replaces the fallback."),
      field("bound.contact_damping", "N s/m", &Params::contact_damping, 0.0, 1e6,
            "Admittance damping along the tool axis near and in contact (variable "
            "admittance; zeta ~0.7 with M_d 2 kg, K_P 2500 N/m on a 2e4 N/m board)."),
      field("bound.damping_distance", "m", &Params::damping_distance, 0.0, 1.0,
            "The contact damping applies within this distance of the estimated surface."),
      field("bound.anchor_time", "s", &Params::anchor_time, 1e-3, 1.0,
            "Time constant of the low-passed measured force the prediction starts from "
            "in contact when it is above the estimate's."),
      field("bound.anchor_force", "N", &Params::anchor_force, 0.0, 1e4,
            "The measured force anchors the prediction from this force on (below it the "
            "F/T's inertial and stick-slip part is as large as the contact force)."),
  };
}
}  // namespace

ParamTable PredictiveBound::param_table() { return teleop::param_table(fields()); }

PredictiveBound::Params PredictiveBound::params_from(const ParamValues& v) {
  Params p = stored_params(fields(), v);
  p.tracking = TrackingModel::params_from(v);
  return p;
}

PredictiveBound::PredictiveBound(const Params& p) : params_(p), tracking_(p.tracking) {
  require(p.dt > 0.0 && std::isfinite(p.dt), "rate_hz", "must give a positive period");
  require(p.force > 0.0, "bound.force", "must be positive");
  require(p.margin >= 0.0 && p.margin < p.force, "bound.margin", "must be in [0, bound.force)");
  require(p.horizon_s >= p.dt, "bound.horizon", "must be at least one tick");
  require(p.mass > 0.0, "mass", "must be positive along the tool axis");
  require(p.stiffness > 0.0, "stiffness",
          "must be positive along the tool axis (the bound needs K_eq > 0)");
  require(p.damping >= 0.0, "damping", "must be >= 0");
  require(p.fallback_stiffness > 0.0, "estimator.stiffness_max", "must be positive");
  require(p.anchor_time > 0.0, "bound.anchor_time", "must be positive");
  require(p.anchor_force >= 0.0, "bound.anchor_force", "must be >= 0");
  require(p.tracking.dt == p.dt, "rate_hz", "must be the tracking model's period too");
  horizon_ticks_ = static_cast<int>(std::lround(p.horizon_s / p.dt));
}

void PredictiveBound::reset(double s_d) noexcept { s_d_prev_ = s_d; }

void PredictiveBound::advance_tracking(double s_c, State& st) const noexcept {
  tracking_.advance(s_c, st.anchor_force, st.tip);
}

double PredictiveBound::predict_peak(double s_d, const State& start, double k, double s0,
                                     double stop_above) const noexcept {
  State st = start;
  const Params& p = params_;
  double peak = 0.0;
  for (int i = 0; i <= horizon_ticks_; ++i) {
    const double f = k * std::max(0.0, st.tip.x - s0);
    peak = std::max(peak, f);
    if (peak > stop_above) break;
    // Admittance (semi-implicit Euler), then the tip towards s_c = s_d - e under the force.
    st.e_rate += p.dt * (f - p.damping * st.e_rate - p.stiffness * st.e) / p.mass;
    st.e += p.dt * st.e_rate;
    tracking_.advance(s_d - st.e, f, st.tip);
  }
  return peak;
}

void PredictiveBound::step(double s_h, const Surface& surface, const State& state,
                           Outputs& out) noexcept {
  const Params& p = params_;
  out.force_limited = false;
  out.fallback = !surface.known || surface.confidence < p.confidence;
  if (!std::isfinite(s_h)) s_h = s_d_prev_;
  const double k = out.fallback ? p.fallback_stiffness : surface.stiffness;
  const bool contact = state.force > kContactForce && std::isfinite(state.force);
  const double x = state.tip.x;
  double s0 = surface.rest - (out.fallback ? p.fallback_margin : 2.0 * surface.rest_std);
  if (contact && out.fallback) s0 = x - state.force / k;  // the rest the measured force implies
  // The measured force, where it says the surface is closer than the estimate does.
  // Below anchor_force the F/T's inertial and stick-slip part is as large as the contact force.
  if (contact && !out.fallback && state.anchor_force > p.anchor_force)
    s0 = std::min(s0, x - state.anchor_force / k);
  // Anticipation: the reference's speed into the surface shrinks with the distance to it.
  const double speed =
      surface.known ? p.approach_speed + std::max(0.0, s0 - x) / p.approach_time : p.unknown_speed;
  const double cand = std::min(s_h, s_d_prev_ + speed * p.dt);
  if (!surface.known) {
    out.s_d = cand;
    out.predicted_peak = 0.0;
    s_d_prev_ = out.s_d;
    return;
  }
  // Advancing must keep the prediction below force - margin; holding is kept while it stays
  // below force - margin / 2 (the hysteresis absorbs model mismatch at the limit).
  const double f_lim = p.force - p.margin;
  const double f_hold = p.force - 0.5 * p.margin;
  auto peak_of = [&](double s, double stop) { return predict_peak(s, state, k, s0, stop); };
  double chosen = cand;
  if (peak_of(cand, f_lim) > f_lim) {
    out.force_limited = true;
    const double hold = std::min(s_d_prev_, cand);
    if (peak_of(hold, f_hold) <= f_hold) {
      double lo = hold, hi = cand;
      if (peak_of(lo, f_lim) > f_lim) hi = lo;  // between f_lim and f_hold: hold
      for (int i = 0; i < kBisections && hi > lo; ++i) {
        const double mid = 0.5 * (lo + hi);
        (peak_of(mid, f_lim) <= f_lim ? lo : hi) = mid;
      }
      chosen = lo;
    } else if (!contact) {
      chosen = hold;  // no force to back off from: the estimate, not the hold, is wrong
    } else {
      // Holding became unsafe (a new estimate, a mismatch, a surface coming closer): back off in
      // growing steps, up to retract_speed. A large step can lose contact and make the
      // admittance spring back into the surface, so take the smallest step that is safe, else
      // the least bad one (the largest among equals: the current force weighs on all alike).
      const double max_step = p.retract_speed * p.dt;
      double best = hold, best_peak = peak_of(hold, 1e30);
      for (double step = max_step / 64.0; step <= max_step * (1.0 + 1e-9); step *= 2.0) {
        const double pk = peak_of(hold - step, 1e30);
        if (pk <= best_peak + 1e-9) {
          best = hold - step;
          best_peak = pk;
        }
        if (pk <= f_hold) break;
      }
      chosen = best;
    }
  }
  out.s_d = chosen;
  out.predicted_peak = predict_peak(chosen, state, k, s0, 1e30);
  s_d_prev_ = chosen;
}

}  // namespace teleop::estimated_bound
