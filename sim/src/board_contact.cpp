#include "teleop/sim/board_contact.h"

#include <algorithm>
#include <cmath>

namespace teleop::sim {

ContactResult board_contact(const BoardParams& b, const Vec3& c, double r, const Vec3& v,
                            const Vec3& w) noexcept {
  ContactResult out;
  const Vec3& n = b.normal;
  out.point = c - r * n;
  out.depth = r - (c - b.point).dot(n);
  if (out.depth <= 0.0) return out;
  out.touching = true;
  const Vec3 vp = v + w.cross(out.point - c);  // velocity of the material contact point
  const double vn = vp.dot(n);                 // > 0 when leaving the board
  const double fn = std::max(0.0, b.stiffness * out.depth - b.damping * vn);
  const Vec3 vt = vp - vn * n;
  const Vec3 ft =
      -b.friction * fn / std::sqrt(vt.squaredNorm() + b.slip_velocity * b.slip_velocity) * vt;
  out.normal_force = fn;
  out.force = fn * n + ft;
  return out;
}

void board_axes(const BoardParams& b, Vec3& u_axis, Vec3& v_axis) noexcept {
  const Vec3& n = b.normal;
  Vec3 up = Vec3::UnitZ() - Vec3::UnitZ().dot(n) * n;
  if (up.norm() < 1e-6) up = Vec3::UnitX() - Vec3::UnitX().dot(n) * n;
  v_axis = up.normalized();
  u_axis = v_axis.cross(n);
}

}  // namespace teleop::sim
