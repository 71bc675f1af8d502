#include "teleop/ideal_point/ideal_point.h"

#include <cmath>
#include <random>

#include "block_identity.h"
#include "teleop/core/param_fields.h"

namespace teleop::ideal_point {

namespace {

/// The block's parameters (the initialisers are the defaults of the table).
struct Params {
  Vec3 initial_position = Vec3(0, 0, 0.02);
  Vec3 initial_rpy = Vec3(M_PI, 0, 0);
  Quat initial_orientation = Quat::Identity();  ///< from initial_rpy
  Vec3 wall_point = Vec3::Zero();
  Vec3 wall_normal = Vec3(0, 0, 1);
  double k = 2e4, c = 0.0, mu = 0.0, v_eps = 0.01;
  double noise_std = 0.0;
  Vec3 bias = Vec3::Zero();
  double tool_mass = 0.0;
  Vec3 tool_com = Vec3::Zero();
  Vec3 gravity = Vec3(0, 0, -9.81);
  double dt = 1e-3;  ///< from the control rate
};

ParamFields<Params> fields() {
  using P = Params;
  return {
      field("initial_position", "m", &P::initial_position, -10, 10,
            "tool tip position at start, robot base frame"),
      field("initial_rpy", "rad", &P::initial_rpy, -7, 7,
            "tool orientation at start as roll-pitch-yaw (default: tool z axis pointing down)"),
      field("wall.point", "m", &P::wall_point, -10, 10, "a point on the wall surface"),
      field("wall.normal", "", &P::wall_normal, -1, 1, "outward wall normal (normalised)"),
      field("wall.stiffness", "N/m", &P::k, 0.0, 1e9, "wall stiffness Ke"),
      field("wall.damping", "N s/m", &P::c, 0.0, 1e6, "wall damping"),
      field("wall.friction", "", &P::mu, 0.0, 5.0, "Coulomb friction coefficient"),
      field("wall.friction_velocity", "m/s", &P::v_eps, 1e-6, 1.0,
            "velocity scale of the friction regularisation (tanh)"),
      field("sensor.noise_std", "N", &P::noise_std, 0.0, 100.0, "white noise on each force axis"),
      field("sensor.bias", "N", &P::bias, -1e3, 1e3, "constant force bias, sensor frame"),
      field("tool.mass", "kg", &P::tool_mass, 0.0, 50.0, "tool mass seen by the wrist sensor"),
      field("tool.com", "m", &P::tool_com, -1, 1, "tool centre of mass, sensor frame"),
      field("gravity", "m/s^2", &P::gravity, -100, 100, "gravity, robot base frame"),
  };
}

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

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Remote> make_remote(const ParamValues& v, const BlockContext& ctx) {
  Params p = read_params("remote.ideal_point", fields(), v);
  const Vec3& rpy = p.initial_rpy;
  p.initial_orientation = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                          Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX());
  if (p.wall_normal.norm() < 1e-9) throw ConfigError("remote.wall.normal: must not be zero");
  p.wall_normal.normalize();
  p.dt = 1.0 / ctx.rate_hz;
  return std::make_unique<IdealPoint>(p, ctx.seed);
}

}  // namespace teleop::ideal_point
