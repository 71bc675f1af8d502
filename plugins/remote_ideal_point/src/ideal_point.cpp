#include "teleop/ideal_point/ideal_point.h"

#include <cmath>
#include <random>

namespace teleop::ideal_point {

namespace {

struct Params {
  Vec3 initial_position;
  Quat initial_orientation;
  Vec3 wall_point, wall_normal;
  double k = 2e4, c = 0.0, mu = 0.0, v_eps = 0.01;
  double noise_std = 0.0;
  Vec3 bias = Vec3::Zero();
  double tool_mass = 0.0;
  Vec3 tool_com = Vec3::Zero();
  Vec3 gravity = Vec3(0, 0, -9.81);
  double dt = 1e-3;
};

class IdealPoint final : public Remote {
 public:
  IdealPoint(const Params& p, std::uint64_t seed) : p_(p), rng_(seed ^ 0x1dea1901ULL) {
    // Orthonormal basis of the wall (trace x, y), as the Simbody board's: v is "up" (world z in
    // the plane) and u = v x n on a wall; on a table-like surface u is world x and v = n x u, so
    // text written along x reads upright in trace.csv.
    const Vec3& n = p_.wall_normal;
    const Vec3 up = Vec3::UnitZ() - Vec3::UnitZ().dot(n) * n;
    if (up.norm() > 1e-6) {
      v_ = up.normalized();
      u_ = v_.cross(n);
    } else {
      const Vec3 ax = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      u_ = (ax - ax.dot(n) * n).normalized();
      v_ = n.cross(u_);
    }
    pose_.p = p_.initial_position;
    pose_.q = p_.initial_orientation;
    prev_depth_ = depth(pose_.p);
  }

  void initial_state(RemoteState& out) const noexcept override {
    RemoteState s;
    measure(pose_, Vec3::Zero(), 0.0, s);
    s.sensor.force += p_.bias;  // no noise sample before the first step
    out = s;
  }

  void step(const RemoteCommand& cmd, RemoteState& out) noexcept override {
    std::uint32_t events = 0;
    Pose next = pose_;
    if (!cmd.hold) {
      if (cmd.pose.p.allFinite() && cmd.pose.q.coeffs().allFinite()) {
        next.p = cmd.pose.p;
        next.q = cmd.pose.q.normalized();
      } else {
        events |= kEventNonFinite;
      }
    }
    const Vec3 vel = (next.p - pose_.p) / p_.dt;
    pose_ = next;
    const double d = depth(pose_.p);
    const double d_rate = (d - prev_depth_) / p_.dt;
    prev_depth_ = d;
    double fn = 0.0;
    if (d > 0.0) fn = std::fmax(0.0, p_.k * d + p_.c * d_rate);
    measure(pose_, vel, fn, out);
    if (p_.noise_std > 0.0) {
      for (int i = 0; i < 3; ++i) out.sensor.force[i] += p_.noise_std * gauss_(rng_);
    }
    out.sensor.force += p_.bias;
    out.events = events;
  }

 private:
  double depth(const Vec3& p) const noexcept { return -(p - p_.wall_point).dot(p_.wall_normal); }

  void measure(const Pose& pose, const Vec3& vel, double fn, RemoteState& out) const noexcept {
    Vec3 f = fn * p_.wall_normal;
    if (fn > 0.0 && p_.mu > 0.0) {
      const Vec3 vt = vel - vel.dot(p_.wall_normal) * p_.wall_normal;
      const double speed = vt.norm();
      if (speed > 1e-12) f -= p_.mu * fn * std::tanh(speed / p_.v_eps) * vt / speed;
    }
    const Mat3 R = pose.q.toRotationMatrix();
    const Vec3 weight_ee = R.transpose() * (p_.tool_mass * p_.gravity);
    out.ee = pose;
    out.tip_position = pose.p;
    const Vec3 rel = pose.p - p_.wall_point;
    out.tip_surface = Vec3(rel.dot(u_), rel.dot(v_), rel.dot(p_.wall_normal));
    out.contact_force_base = f;
    out.normal_force = fn;
    out.in_contact = fn > 0.0;
    out.sensor.force = R.transpose() * f + weight_ee;
    out.sensor.torque = p_.tool_com.cross(weight_ee);
    out.events = kEventNone;
  }

  Params p_;
  Pose pose_;
  Vec3 u_, v_;
  double prev_depth_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace

BlockInfo block_info() {
  BlockInfo info;
  info.id = "ideal_point";
  info.kind = BlockKind::kRemote;
  info.version = "1.0.0";
  info.capabilities = {{std::string(capability::kSimulated), "true"},
                       {std::string(capability::kSurfacePoint), "wall.point"},
                       {std::string(capability::kSurfaceNormal), "wall.normal"}};
  info.description =
      "Kinematic point robot that reaches the commanded pose exactly, against a planar "
      "spring-damper wall with regularised Coulomb friction (the analytic plant)";
  info.params = {
      vec3_param("initial_position", "m", Vec3(0, 0, 0.02), -10, 10,
                 "tool tip position at start, robot base frame"),
      vec3_param(
          "initial_rpy", "rad", Vec3(M_PI, 0, 0), -7, 7,
          "tool orientation at start as roll-pitch-yaw (default: tool z axis pointing down)"),
      vec3_param("wall.point", "m", Vec3::Zero(), -10, 10, "a point on the wall surface"),
      vec3_param("wall.normal", "", Vec3(0, 0, 1), -1, 1, "outward wall normal (normalised)"),
      scalar_param("wall.stiffness", "N/m", 2.0e4, 0.0, 1e9, "wall stiffness Ke"),
      scalar_param("wall.damping", "N s/m", 0.0, 0.0, 1e6, "wall damping"),
      scalar_param("wall.friction", "", 0.0, 0.0, 5.0, "Coulomb friction coefficient"),
      scalar_param("wall.friction_velocity", "m/s", 0.01, 1e-6, 1.0,
                   "velocity scale of the friction regularisation (tanh)"),
      scalar_param("sensor.noise_std", "N", 0.0, 0.0, 100.0, "white noise on each force axis"),
      vec3_param("sensor.bias", "N", Vec3::Zero(), -1e3, 1e3, "constant force bias, sensor frame"),
      scalar_param("tool.mass", "kg", 0.0, 0.0, 50.0, "tool mass seen by the wrist sensor"),
      vec3_param("tool.com", "m", Vec3::Zero(), -1, 1, "tool centre of mass, sensor frame"),
      vec3_param("gravity", "m/s^2", Vec3(0, 0, -9.81), -100, 100, "gravity, robot base frame"),
  };
  return info;
}

std::unique_ptr<Remote> make_remote(const ParamValues& v, const BlockContext& ctx) {
  Params p;
  p.initial_position = v.vec3("initial_position");
  const Vec3 rpy = v.vec3("initial_rpy");
  p.initial_orientation = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                          Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX());
  p.wall_point = v.vec3("wall.point");
  p.wall_normal = v.vec3("wall.normal");
  if (p.wall_normal.norm() < 1e-9) throw ConfigError("remote.wall.normal: must not be zero");
  p.wall_normal.normalize();
  p.k = v.scalar("wall.stiffness");
  p.c = v.scalar("wall.damping");
  p.mu = v.scalar("wall.friction");
  p.v_eps = v.scalar("wall.friction_velocity");
  p.noise_std = v.scalar("sensor.noise_std");
  p.bias = v.vec3("sensor.bias");
  p.tool_mass = v.scalar("tool.mass");
  p.tool_com = v.vec3("tool.com");
  p.gravity = v.vec3("gravity");
  p.dt = 1.0 / ctx.rate_hz;
  return std::make_unique<IdealPoint>(p, ctx.seed);
}

}  // namespace teleop::ideal_point
