#include "teleop/admittance/admittance_filter.h"

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "teleop/core/param_fields.h"

namespace teleop::admittance {

namespace {
using Params = AdmittanceFilter::Params;

ParamFields<Params> fields() {
  return {
      field("mass", "kg", &Params::mass, 1e-3, 1e4,
            "Admittance virtual mass M_d per end-effector axis."),
      field("damping", "N s/m", &Params::damping, 0.0, 1e6,
            "Admittance damping K_D per end-effector axis (critical: 2 sqrt(K_P M_d))."),
      field("stiffness", "N/m", &Params::stiffness, 0.0, 1e7,
            "Admittance stiffness K_P per end-effector axis."),
      field("desired_force", "N", &Params::desired_force, -1e3, 1e3,
            "Desired exerted force f_d in the end-effector frame (0: pure compliance)."),
  };
}
}  // namespace

ParamTable AdmittanceFilter::param_table() { return teleop::param_table(fields()); }

AdmittanceFilter::Params AdmittanceFilter::params_from(const ParamValues& values, double dt) {
  Params p;
  store_params(fields(), values, p);
  p.dt = dt;
  return p;
}

AxisTransition zoh_transition(double mass, double damping, double stiffness, double dt) {
  // Augmented system d/dt [e, e', u] = [[0, 1, 0], [-K/M, -D/M, 1/M], [0, 0, 0]] [e, e', u]:
  // its exponential holds e^{A dt} and the ZOH input column in one matrix.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  a(0, 1) = 1.0;
  a(1, 0) = -stiffness / mass;
  a(1, 1) = -damping / mass;
  a(1, 2) = 1.0 / mass;
  const Eigen::Matrix3d phi = (a * dt).exp();
  AxisTransition t;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) t.ad[r][c] = phi(r, c);
    t.bd[r] = phi(r, 2);
  }
  return t;
}

AdmittanceFilter::AdmittanceFilter(const Params& p) : params_(p) {
  if (!(p.dt > 0.0) || !std::isfinite(p.dt)) {
    throw ConfigError("admittance: the sample period must be positive (check rate_hz)");
  }
  check_params("admittance", fields(), p);
  for (int j = 0; j < 3; ++j) {
    zoh_[static_cast<size_t>(j)] = zoh_transition(p.mass[j], p.damping[j], p.stiffness[j], p.dt);
  }
}

void AdmittanceFilter::reset() noexcept {
  e_.setZero();
  e_rate_.setZero();
}

void AdmittanceFilter::step(const Inputs& in, Outputs& out) noexcept {
  for (int j = 0; j < 3; ++j) {
    const AxisTransition& t = zoh_[static_cast<size_t>(j)];
    const double u = in.exerted_force_ee[j] - params_.desired_force[j];
    const double e = t.ad[0][0] * e_[j] + t.ad[0][1] * e_rate_[j] + t.bd[0] * u;
    const double de = t.ad[1][0] * e_[j] + t.ad[1][1] * e_rate_[j] + t.bd[1] * u;
    e_[j] = e;
    e_rate_[j] = de;
  }
  out.error = e_;
  out.error_rate = e_rate_;
}

}  // namespace teleop::admittance
