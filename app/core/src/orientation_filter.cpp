#include "teleop/core/orientation_filter.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace teleop {

namespace {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

// Index of entry (r, c), r <= c, among the 10 distinct entries of a symmetric 4x4 matrix.
constexpr int kIdx[4][4] = {{0, 1, 2, 3}, {1, 4, 5, 6}, {2, 5, 7, 8}, {3, 6, 8, 9}};

Mat4 unpack(const std::array<std::int64_t, 10>& sum, int count) noexcept {
  Mat4 m;
  const double inv = 1.0 / (OrientationFilter::kScale * count);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m(r, c) = static_cast<double>(sum[static_cast<size_t>(kIdx[r][c])]) * inv;
  return m;
}

Vec4 dominant_eigenvector(const Mat4& m, const Vec4& warm) noexcept {
  Vec4 v = warm;
  // A warm start orthogonal to the answer (e.g. after a half-turn) would stall power iteration:
  // start from the column with the largest diagonal entry instead, which is never orthogonal.
  if ((m * v).norm() < 1e-3 * m.trace()) {
    int j = 0;
    m.diagonal().maxCoeff(&j);
    v = m.col(j);
  }
  v.normalize();
  for (int it = 0; it < 8; ++it) {
    Vec4 next = m * v;
    const double n = next.norm();
    if (!(n > 0.0)) break;
    next /= n;
    const double change = (next - v).norm();
    v = next;
    if (change < 1e-13) return v;
  }
  // Slow convergence (widely spread window): solve exactly. Fixed-size: no allocation.
  Eigen::SelfAdjointEigenSolver<Mat4> es(m);
  return es.eigenvectors().col(3);
}

}  // namespace

OrientationFilter::State OrientationFilter::make_state(const Params& p) {
  State s;
  s.ring.assign(static_cast<size_t>(p.window), {});
  return s;
}

void OrientationFilter::reset(State& s) noexcept {
  s.sum = {};
  s.head = 0;
  s.count = 0;
  s.has_last = false;
}

Quat OrientationFilter::step(const Params& p, State& s, const Quat& q_in) noexcept {
  Vec4 q(q_in.x(), q_in.y(), q_in.z(), q_in.w());
  const double n = q.norm();
  q = (n > 0.0 && std::isfinite(n)) ? Vec4(q / n) : Vec4(0, 0, 0, 1);
  auto& slot = s.ring[static_cast<size_t>(s.head)];
  for (int r = 0; r < 4; ++r) {
    for (int c = r; c < 4; ++c) {
      const auto k = static_cast<size_t>(kIdx[r][c]);
      const std::int64_t v = std::llround(q[r] * q[c] * kScale);
      if (s.count == p.window) s.sum[k] -= slot[k];
      s.sum[k] += v;
      slot[k] = v;
    }
  }
  s.head = (s.head + 1) % p.window;
  if (s.count < p.window) ++s.count;

  const Vec4 warm = s.has_last ? s.last : q;
  Vec4 avg = dominant_eigenvector(unpack(s.sum, s.count), warm);
  if (avg.dot(warm) < 0.0) avg = -avg;  // sign consistency with the previous output
  s.last = avg;
  s.has_last = true;
  return Quat(avg[3], avg[0], avg[1], avg[2]);
}

Quat markley_average(const std::vector<Quat>& qs) {
  Mat4 m = Mat4::Zero();
  for (const Quat& q : qs) {
    const Vec4 v(q.x(), q.y(), q.z(), q.w());
    m += v * v.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat4> es(m);
  const Vec4 v = es.eigenvectors().col(3);
  return Quat(v[3], v[0], v[1], v[2]);
}

}  // namespace teleop
