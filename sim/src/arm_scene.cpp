// The Simbody multibody system of the remote scene and its per-tick path.
#include "teleop/sim/arm_scene.h"

#include <cmath>
#include <stdexcept>

#include "simbody_util.h"

namespace teleop::sim {
namespace {

using detail::to_eigen;

/// The servo's inertia scaling is refreshed every this many ticks (10 ms at 1 kHz).
constexpr long long kMassRefreshTicks = 10;
using detail::to_simtk;

/// Cross-product matrix: skew(a) b = a x b.
Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

/// Rotation taking z onto the unit axis a (Simbody's Pin turns about z).
Iso3 z_to_axis(const Vec3& a) {
  Iso3 x = Iso3::Identity();
  x.linear() = Quat::FromTwoVectors(Vec3::UnitZ(), a).toRotationMatrix();
  return x;
}

Iso3 tip_in_flange(const ToolParams& t) {
  Iso3 x = Iso3::Identity();
  x.translation() = Vec3(0, 0, t.length);
  return x;
}

MassProps payload(const ToolParams& t) {  // in the flange frame
  MassProps m;
  m.mass = t.mass;
  m.com = tip_in_flange(t) * t.com;
  m.inertia = t.inertia();
  return m;
}

SimTK::MassProperties to_simtk(const MassProps& m) {
  const Mat3& I = m.inertia;
  const SimTK::Inertia Ic(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  const SimTK::Vec3 c = detail::to_simtk(m.com);
  return {m.mass, c, Ic.shiftFromMassCenter(-c, m.mass)};
}

}  // namespace

struct ArmScene::Impl {
  explicit Impl(const SceneConfig& c)
      : cfg(c),
        chain(c.model, tip_in_flange(c.tool), payload(c.tool)),
        ik(chain, c.ik, c.dt),
        sensor(c.tool, c.sensor, c.gravity, c.seed),
        matter(system),
        forces(system) {
    // Last moving link frame -> tool tip, sphere centre and tool centre of mass.
    X_last_tip = c.model.tip_offset * tip_in_flange(c.tool);
    Iso3 sphere = X_last_tip;
    sphere.translate(Vec3(0, 0, -c.tool.tip_radius));
    com_last = to_simtk(Vec3(X_last_tip * c.tool.com));
    tip_last = to_simtk(Vec3(X_last_tip.translation()));

    SimTK::MobilizedBody parent = matter.Ground();
    for (int i = 0; i < kJoints; ++i) {
      const JointSpec& j = c.model.joints[static_cast<size_t>(i)];
      const Iso3 R = z_to_axis(j.axis);
      SimTK::Body::Rigid body(to_simtk(chain.link_mass(i)));
      SimTK::MobilizedBody::Pin pin(parent, to_simtk(Iso3(j.origin * R)), body, to_simtk(R));
      mobods[static_cast<size_t>(i)] = pin;
      parent = pin;
    }
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    for (int i = 0; i < kJoints; ++i) mobods[static_cast<size_t>(i)].setOneQ(s, 0, c.q0[i]);
    system.realize(s, SimTK::Stage::Position);

    // Servo gains: the PD is scaled by the joint-space inertia M(q) (see SceneForces).
    const double wn = 2.0 * M_PI * c.servo.bandwidth_hz;
    const double kp = wn * wn;
    const double kd = 2.0 * c.servo.damping_ratio * wn;
    M_buf.resize(kJoints, kJoints);
    refresh_mass_matrix(s);
    setpoint.q_ref = c.q0;
    q_ref = c.q0;
    // Force::Custom takes ownership of the implementation. The element is built after the
    // topology so that the gains can use M; realizeTopology again afterwards.
    SimTK::Force::Custom(
        forces, new detail::SceneForces(chain, mobods, setpoint, scratch, kp, kd, c.gravity,
                                        c.board, sphere, c.tool.tip_radius));
    system.realizeTopology();
    SimTK::State s0 = system.getDefaultState();
    // The per-tick path reads q and u as entries 0..5 of the state (detail::read_joints).
    for (int i = 0; i < kJoints; ++i) {
      const SimTK::MobilizedBody& b = mobods[static_cast<size_t>(i)];
      if (b.getFirstQIndex(s0) != SimTK::QIndex(i) || b.getFirstUIndex(s0) != SimTK::UIndex(i))
        throw std::logic_error("ArmScene: unexpected Simbody state layout");
    }
    if (s0.getNQ() != kJoints || s0.getNU() != kJoints || s0.getNZ() != 0)
      throw std::logic_error("ArmScene: unexpected Simbody state size");
    for (int i = 0; i < kJoints; ++i) mobods[static_cast<size_t>(i)].setOneQ(s0, 0, c.q0[i]);
    system.realize(s0, SimTK::Stage::Velocity);

    if (c.integrator == IntegratorKind::kSemiExplicitEuler) {
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, c.dt);
    } else {
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      integ->setAccuracy(c.accuracy);
    }
    integ->setAllowInterpolation(false);
    integ->initialize(s0);
    manual = integ->getState();
    system.realize(manual, SimTK::Stage::Velocity);  // a copied State does not carry its cache
    manual_euler = c.integrator == IntegratorKind::kSemiExplicitEuler;
    prev_v_com = to_eigen(mobods[kJoints - 1].findStationVelocityInGround(s0, com_last));
    prev_omega = Vec3::Zero();
    board_axes(c.board, board_u, board_v);
  }

  SceneConfig cfg;
  Chain chain;
  DlsIk ik;
  FtSensor sensor;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  std::array<SimTK::MobilizedBody, kJoints> mobods;
  detail::ServoSetpoint setpoint;
  detail::ForceScratch scratch;  ///< q and link frames of the last force evaluation
  std::unique_ptr<SimTK::Integrator> integ;
  Iso3 X_last_tip = Iso3::Identity();
  SimTK::Vec3 com_last, tip_last;
  Vec6 q_ref = Vec6::Zero();
  Vec6 qd_ref = Vec6::Zero();
  Vec3 prev_v_com = Vec3::Zero();
  Vec3 prev_omega = Vec3::Zero();
  Vec3 board_u = Vec3::UnitX(), board_v = Vec3::UnitY();  // board plane axes (trace x, y)
  SimTK::Matrix M_buf;                                    ///< preallocated for calcM()
  long long tick = 0;
  std::uint32_t pending_events = kEventNone;

  /// Fixed-step semi-explicit Euler is done here by hand on `manual` (see advance()); the
  /// integrator object then only serves the error-controlled reference method.
  SimTK::State manual;
  bool manual_euler = false;

  const SimTK::State& state() const { return manual_euler ? manual : integ->getState(); }
  /// Simulated time. The hand-stepped state's own time is left at 0: nothing in the model
  /// depends on it, and advancing it would re-realize Stage::Time every tick.
  double now() const {
    return manual_euler ? static_cast<double>(tick) * cfg.dt : integ->getState().getTime();
  }
  /// fill() of `s`, realized to Velocity.
  ToolKinematics fill(const SimTK::State& s, const Vec3& a_com, const Vec3& alpha,
                      RemoteState& out) const {
    const SimTK::MobilizedBody& last = mobods[kJoints - 1];
    return fill(s, last.getBodyTransform(s), last.getBodyVelocity(s), a_com, alpha, out);
  }

  /// setpoint.M = M(q) of `s` (realized to Position). No allocation: M_buf is 6x6 already.
  void refresh_mass_matrix(const SimTK::State& s) {
    matter.calcM(s, M_buf);
    for (int r = 0; r < kJoints; ++r)
      for (int k = 0; k < kJoints; ++k) setpoint.M(r, k) = M_buf(r, k);
  }

  /// Makes the friction of the step u0 -> u1 (explicit Euler) linearly implicit. The tip's
  /// apparent mass across the board is a fraction of a kilogram in wrist-dominated directions
  /// (Simbody has no rotor inertia), so the regularised law's viscous slope mu Fn / v_s exceeds
  /// the explicit stability limit 2 m / h from a few tens of newtons on and the tip chatters at
  /// full friction. With the secant coefficient c = mu Fn / sqrt(|v_t|^2 + v_s^2) and J_t the
  /// tangential Jacobian of the contact point, (M + h c J_t' J_t) u1' = M u1 + h c J_t' J_t u0.
  /// `scratch` holds the frames of the same q (the force evaluation of this step).
  void implicit_friction(const Vec6& u0, Vec6& u1) {
    if (cfg.board.friction <= 0.0) return;
    const Chain::Frames& f = scratch.frames;
    Jacobian J;
    chain.jacobian(f, J);
    const Vec3 centre = f.tip * Vec3(0, 0, -cfg.tool.tip_radius);
    const Vec3 omega = J.topRows<3>() * u0;
    const Vec3 v_centre = J.bottomRows<3>() * u0 + omega.cross(centre - f.tip.translation());
    const ContactResult cr = board_contact(cfg.board, centre, cfg.tool.tip_radius, v_centre, omega);
    if (!cr.touching || cr.normal_force <= 0.0) return;
    const Vec3& n = cfg.board.normal;
    const Eigen::Matrix<double, 3, 6> Jp =
        J.bottomRows<3>() - skew(Vec3(cr.point - f.tip.translation())) * J.topRows<3>();
    const Eigen::Matrix<double, 3, 6> Jt = (Mat3::Identity() - n * n.transpose()) * Jp;
    const Vec3 vt = Jt * u0;
    const double vs = cfg.board.slip_velocity;
    const double c = cfg.board.friction * cr.normal_force / std::sqrt(vt.squaredNorm() + vs * vs);
    const Eigen::Matrix<double, 6, 6> G = (cfg.dt * c) * (Jt.transpose() * Jt);
    u1 = (setpoint.M + G).ldlt().solve(setpoint.M * u1 + G * u0);
  }

  /// Pose, contact ground truth and chalk-break event of state `s`; returns the tool's motion
  /// and contact for the sensor model (the caller produces the reading).
  /// `X_GB`, `V_GB`: pose and velocity of the last link in `s` (realized to Velocity).
  ToolKinematics fill(const SimTK::State& s, const SimTK::Transform& X_GB,
                      const SimTK::SpatialVec& V_GB, const Vec3& a_com, const Vec3& alpha,
                      RemoteState& out) const {
    const Iso3 X_G_tip = to_eigen(X_GB) * X_last_tip;
    out.ee = to_pose(X_G_tip);
    out.joint_count = kJoints;
    Vec6 q;
    detail::read_joints(s.getQ(), q);
    for (int j = 0; j < kJoints; ++j) out.joint_positions[static_cast<size_t>(j)] = q[j];
    out.tip_position = X_G_tip.translation();
    const Vec3 rel = out.tip_position - cfg.board.point;
    out.tip_surface = Vec3(rel.dot(board_u), rel.dot(board_v), rel.dot(cfg.board.normal));
    const Vec3 omega = to_eigen(V_GB[0]);
    const Vec3 centre = X_G_tip * Vec3(0, 0, -cfg.tool.tip_radius);
    const SimTK::Vec3 centre_last = ~X_GB * to_simtk(centre);
    const Vec3 v_centre = to_eigen(detail::station_velocity(X_GB, V_GB, centre_last));
    const ContactResult cr = board_contact(cfg.board, centre, cfg.tool.tip_radius, v_centre, omega);
    out.contact_force_base = cr.force;
    out.normal_force = cr.normal_force;
    out.in_contact = cr.normal_force > cfg.board.contact_threshold;
    ToolKinematics k;
    k.R = X_G_tip.linear();
    k.a_com = a_com;
    k.omega = omega;
    k.alpha = alpha;
    k.contact_force = cr.force;
    k.contact_arm = cr.touching ? Vec3(cr.point - X_G_tip.translation()) : Vec3::Zero();
    const double approach = cr.touching ? -v_centre.dot(cfg.board.normal) : 0.0;
    if (chalk_load(cfg.chalk, cr.force, k.R.col(2), approach).failure() != ChalkFailure::kNone)
      out.events |= kEventChalkBroken;
    return k;
  }
};

ArmScene::ArmScene(const SceneConfig& config) : impl_(std::make_unique<Impl>(config)) {}
ArmScene::~ArmScene() = default;

void ArmScene::initial_state(RemoteState& out) const noexcept {
  out = RemoteState{};
  const ToolKinematics k = impl_->fill(impl_->state(), Vec3::Zero(), Vec3::Zero(), out);
  out.sensor = ideal_reading(impl_->cfg.tool, impl_->cfg.gravity, k);  // at rest, no noise
}

std::uint32_t ArmScene::update_reference(const RemoteCommand& cmd) noexcept {
  Impl& m = *impl_;
  std::uint32_t events = kEventNone;
  const bool finite =
      cmd.pose.p.allFinite() && cmd.pose.q.coeffs().allFinite() && cmd.pose.q.norm() > 1e-9;
  if (!finite) events |= kEventNonFinite;
  if (cmd.hold || !finite) {
    m.qd_ref.setZero();  // protective hold: the reference stays where it is
  } else {
    const IkResult r = m.ik.step(cmd.pose, m.q_ref, m.qd_ref);
    if (r.limited) events |= kEventWorkspaceLimit;
  }
  m.setpoint.q_ref = m.q_ref;
  m.setpoint.qd_ref = m.qd_ref;
  if (m.tick % kMassRefreshTicks == 0) m.refresh_mass_matrix(m.state());
  m.pending_events = events;
  return events;
}

void ArmScene::advance() noexcept {
  Impl& m = *impl_;
  if (m.manual_euler) {
    // Semi-explicit (symplectic) Euler, exactly what SemiExplicitEulerIntegrator does for pin
    // joints (qdot = u): u1 = u0 + h udot(t0, q0, u0), q1 = q0 + h u1. Done by hand because the
    // integrator needs reinitialize() after every set-point change, which roughly doubled the
    // cost of a tick (an extra realization and event bookkeeping).
    SimTK::State& s = m.manual;
    // The set-points changed, so the forces must be re-evaluated. The last step's updQ() left
    // the state below Position anyway; invalidating costs as much as a stage, so only if needed.
    if (s.getSystemStage() >= SimTK::Stage::Dynamics)
      s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    m.system.realize(s, SimTK::Stage::Acceleration);
    const double h = m.cfg.dt;
    Vec6 u0, udot, u1;
    detail::read_joints(s.getU(), u0);
    detail::read_joints(s.getUDot(), udot);
    for (int i = 0; i < kJoints; ++i) u1[i] = u0[i] + h * udot[i];
    m.implicit_friction(u0, u1);
    // Y = [q u]: one updY() invalidates the cache once (updQ() and updU() would do it twice).
    double* y = &s.updY()[0];
    for (int i = 0; i < kJoints; ++i) y[kJoints + i] = u1[i];
    for (int i = 0; i < kJoints; ++i) y[i] += h * u1[i];
    ++m.tick;
    return;
  }
  // The set-points are not state variables: invalidate the cached forces so the integrator
  // re-evaluates them (Stage::Dynamics) before the step.
  m.integ->updAdvancedState().invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  m.integ->reinitialize(SimTK::Stage::Dynamics, false);
  ++m.tick;
  const double t = static_cast<double>(m.tick) * m.cfg.dt;
  // After reinitialize() the first stepTo() only reports StartOfContinuousInterval; step until
  // the tick is reached (bounded: a fixed-step method needs one more call, RKM a few).
  for (int guard = 0; guard < 1000 && m.integ->getTime() < t - 1e-12; ++guard) {
    m.integ->stepTo(t, t);
  }
}

void ArmScene::measure(RemoteState& out) noexcept {
  Impl& m = *impl_;
  const SimTK::State& s = m.state();
  m.system.realize(s, SimTK::Stage::Velocity);
  const SimTK::MobilizedBody& last = m.mobods[kJoints - 1];
  const SimTK::Transform& X_GB = last.getBodyTransform(s);
  const SimTK::SpatialVec& V_GB = last.getBodyVelocity(s);
  // Tool accelerations by differencing the velocities of consecutive ticks (the integrator
  // leaves the state at Velocity stage; realizing Acceleration again would cost ~10 us).
  const Vec3 v_com = to_eigen(detail::station_velocity(X_GB, V_GB, m.com_last));
  const Vec3 omega = to_eigen(V_GB[0]);
  const Vec3 a_com = (v_com - m.prev_v_com) / m.cfg.dt;
  const Vec3 alpha = (omega - m.prev_omega) / m.cfg.dt;
  m.prev_v_com = v_com;
  m.prev_omega = omega;
  out.events = m.pending_events;
  const ToolKinematics k = m.fill(s, X_GB, V_GB, a_com, alpha, out);
  out.sensor = m.sensor.read(m.now(), k);
}

void ArmScene::step(const RemoteCommand& cmd, RemoteState& out) noexcept {
  update_reference(cmd);
  advance();
  measure(out);
}

double ArmScene::time() const noexcept { return impl_->now(); }

Vec6 ArmScene::joint_positions() const noexcept {
  Vec6 q;
  detail::read_joints(impl_->state().getQ(), q);
  return q;
}

const Vec6& ArmScene::joint_reference() const noexcept { return impl_->q_ref; }

Pose ArmScene::simbody_tip_pose() const noexcept {
  const SimTK::State& s = impl_->state();
  impl_->system.realize(s, SimTK::Stage::Position);
  return to_pose(to_eigen(impl_->mobods[kJoints - 1].getBodyTransform(s)) * impl_->X_last_tip);
}

const Chain& ArmScene::chain() const noexcept { return impl_->chain; }
const SceneConfig& ArmScene::config() const noexcept { return impl_->cfg; }
long long ArmScene::integrator_steps() const noexcept { return impl_->integ->getNumStepsTaken(); }

}  // namespace teleop::sim
