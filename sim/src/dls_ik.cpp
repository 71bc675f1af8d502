#include "teleop/sim/dls_ik.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace teleop::sim {

DlsIk::DlsIk(const Chain& chain, const IkParams& params, double dt)
    : chain_(chain), p_(params), dt_(dt) {
  v_min_.setConstant(1.0 / std::sqrt(6.0));
}

IkResult DlsIk::step(const Pose& target, Vec6& q_ref, Vec6& qd_ref) noexcept {
  IkResult r;
  Chain::Frames f;
  chain_.forward(q_ref, f);
  Jacobian J;
  chain_.jacobian(f, J);

  Vec6 e;
  const Mat3 R_err = target.q.normalized().toRotationMatrix() * f.tip.linear().transpose();
  const Eigen::AngleAxisd aa(R_err);
  e.head<3>() = aa.angle() * aa.axis();
  e.tail<3>() = target.p - f.tip.translation();

  // sigma_min^2 = smallest eigenvalue of A = J J^T, by inverse iteration warm-started from the
  // previous tick's vector (J changes little per tick); 3 Cholesky solves instead of an SVD.
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  const Mat6 A = J * J.transpose();
  const Eigen::LLT<Mat6> llt(A + 1e-12 * Mat6::Identity());
  double sigma2 = 0.0;
  if (llt.info() == Eigen::Success) {
    Vec6 v = v_min_;
    for (int it = 0; it < 3; ++it) v = llt.solve(v).normalized();
    if (v.allFinite()) v_min_ = v;
    sigma2 = std::max(0.0, v_min_.dot(A * v_min_));
  }
  r.sigma_min = std::sqrt(sigma2);
  double lambda2 = 0.0;
  if (r.sigma_min < p_.singular_threshold) {
    const double k = r.sigma_min / p_.singular_threshold;
    lambda2 = std::max((1.0 - k * k) * p_.damping * p_.damping, 1e-10);
  }
  // dq = J^T (J J^T + lambda^2 I)^-1 e
  Vec6 dq = J.transpose() * (A + lambda2 * Mat6::Identity()).ldlt().solve(e);
  if (!dq.allFinite()) dq.setZero();

  // Scale the whole step (keeps its direction) to the joint speed limits.
  double scale = 1.0;
  for (int i = 0; i < kJoints; ++i) {
    const double vmax = chain_.model().joints[static_cast<size_t>(i)].velocity * dt_;
    if (std::abs(dq[i]) > vmax) scale = std::min(scale, vmax / std::abs(dq[i]));
  }
  dq *= scale;
  bool at_limit = false;
  Vec6 q_new = q_ref + dq;
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& j = chain_.model().joints[static_cast<size_t>(i)];
    if (q_new[i] < j.lower || q_new[i] > j.upper) {
      q_new[i] = std::clamp(q_new[i], j.lower, j.upper);
      at_limit = true;
    }
  }
  if (!q_new.allFinite()) {  // defensive: keep the last good reference
    qd_ref.setZero();
    r.limited = true;
    return r;
  }
  dq = q_new - q_ref;
  const Vec6 residual = e - J * dq;
  r.residual_position = residual.tail<3>().norm();
  r.limited = at_limit || r.residual_position > p_.position_tolerance ||
              residual.head<3>().norm() > p_.orientation_tolerance;
  qd_ref = dq / dt_;
  q_ref = q_new;
  return r;
}

}  // namespace teleop::sim
