// Parameter table and validation of the simbody_arm Remote. Values and their sources are
// documented in docs/remote-simbody.md.
#include <cmath>
#include <fstream>

#include "block_identity.h"
#include "teleop/core/param_fields.h"
#include "teleop/remote_simbody_arm/remote_simbody_arm.h"
#include "teleop/sim/resources.h"

namespace teleop::remote_simbody_arm {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw ConfigError("remote." + key + ": " + what);
}

/// A relative path that does not exist as given is looked up under the context's resource
/// directory, then under the bundled resources (sim::resources_dir()).
std::string resolve_resource(const std::string& path, const BlockContext& ctx) {
  if (path.empty() || path.front() == '/' || std::ifstream(path).good()) return path;
  if (!ctx.resource_dir.empty()) {
    const std::string p = ctx.resource_dir + "/" + path;
    if (std::ifstream(p).good()) return p;
  }
  return sim::resources_dir() + "/" + path;
}

/// The block's parameters: the scene's, and what becomes its arm model and start pose.
struct ArmSettings {
  std::string urdf = "robots/ur5e.urdf";
  std::string base_link = "base_link";
  std::string tip_link = "tool0";
  Vec3 q1_q3 = Vec3(0.0, -kPi / 2, -0.7 * kPi);
  Vec3 q4_q6 = Vec3(0.2 * kPi, kPi / 2, 0.0);
  sim::SceneConfig scene;
};

ParamFields<sim::BoardParams> board_fields() {
  using B = sim::BoardParams;
  return {
      field("board.point", "m", &B::point, -10, 10,
            "A point of the board's writing surface, robot base frame."),
      field("board.normal", "", &B::normal, -1, 1,
            "Board surface normal pointing out of the board, towards the robot."),
      field("board.stiffness", "N/m", &B::stiffness, 1e2, 1e6,
            "Normal contact stiffness K_e of chalk tip + board."),
      field("board.damping", "N s/m", &B::damping, 0, 1e4, "Normal contact damping."),
      field("board.friction", "", &B::friction, 0, 2,
            "Coulomb friction coefficient of chalk on the board."),
      field("board.slip_velocity", "m/s", &B::slip_velocity, 1e-4, 1,
            "Regularisation velocity of the friction law (smaller: closer to Coulomb)."),
      field("board.contact_threshold", "N", &B::contact_threshold, 0, 100,
            "Normal force above which the tip counts as writing (trace, in_contact)."),
  };
}

ParamFields<sim::ToolParams> tool_fields() {
  using T = sim::ToolParams;
  return {
      field("tool.mass", "kg", &T::mass, 0, 20, "Mass of chalk holder + chalk."),
      field("tool.com", "m", &T::com, -1, 1,
            "Tool centre of mass in the sensor (tool tip) frame; z < 0 is behind the tip."),
      field("tool.length", "m", &T::length, 0.01, 1,
            "Flange to chalk tip along the flange z axis."),
      field("tool.radius", "m", &T::radius, 0.001, 0.2,
            "Holder radius (inertia of a solid cylinder of this radius and length)."),
      field("tool.tip_radius", "m", &T::tip_radius, 0.0005, 0.05,
            "Radius of the chalk tip's contact sphere."),
  };
}

ParamFields<sim::SensorParams> sensor_fields() {
  using S = sim::SensorParams;
  return {
      field("sensor.noise_std", "N", &S::noise_std, 0, 100,
            "Standard deviation of the white noise on each force axis."),
      field("sensor.torque_noise_std", "N m", &S::torque_noise_std, 0, 10,
            "Standard deviation of the white noise on each torque axis."),
      field("sensor.bias", "N", &S::bias, -100, 100, "Constant force offset of the sensor."),
      field("sensor.torque_bias", "N m", &S::torque_bias, -10, 10,
            "Constant torque offset of the sensor."),
      field("sensor.rate_hz", "Hz", &S::rate_hz, 1, 100000,
            "Sample rate; readings are held between samples (<= control rate)."),
  };
}

ParamFields<sim::ChalkParams> chalk_fields() {
  using C = sim::ChalkParams;
  return {
      field("chalk.diameter", "m", &C::diameter, 1e-3, 0.05, "Diameter of the chalk stick."),
      field("chalk.protrusion", "m", &C::protrusion, 1e-3, 0.1,
            "Free length of the stick from the holder's jaws to the tip (bending lever)."),
      field("chalk.flexural_strength", "Pa", &C::flexural_strength, 1e4, 1e9,
            "Modulus of rupture: bending stress at the jaws that snaps the stick."),
      field("chalk.compressive_strength", "Pa", &C::compressive_strength, 1e4, 1e10,
            "Axial compressive stress that crushes the stick."),
      field("chalk.density", "kg/m^3", &C::density, 100, 2e4,
            "Density of the stick (impact stress wave)."),
      field("chalk.youngs_modulus", "Pa", &C::youngs_modulus, 1e6, 1e12,
            "Young's modulus of the stick (impact stress wave)."),
  };
}

ParamFields<sim::SceneConfig> control_fields() {
  using C = sim::SceneConfig;
  using sim::IkParams, sim::ServoParams, sim::IntegratorKind;
  return join<C>({
      nested(&C::servo,
             ParamFields<ServoParams>{
                 field("servo.bandwidth_hz", "Hz", &ServoParams::bandwidth_hz, 1, 100,
                       "Natural frequency of every joint position loop."),
                 field("servo.damping_ratio", "", &ServoParams::damping_ratio, 0.1, 3,
                       "Damping ratio of every joint position loop."),
             }),
      nested(&C::ik,
             ParamFields<IkParams>{
                 field("ik.damping", "", &IkParams::damping, 0, 1,
                       "Maximum damping of the damped-least-squares IK (near singularities)."),
                 field("ik.singular_threshold", "", &IkParams::singular_threshold, 1e-4, 1,
                       "Smallest Jacobian singular value below which damping ramps in."),
                 field("ik.position_tolerance", "m", &IkParams::position_tolerance, 1e-5, 1,
                       "Unreached position per tick above which workspace_limit is raised."),
                 field("ik.orientation_tolerance", "rad", &IkParams::orientation_tolerance, 1e-4, 3,
                       "Unreached orientation per tick above which workspace_limit is raised."),
             }),
      {choice_field("integrator.method", &C::integrator,
                    {{"semi_explicit_euler", IntegratorKind::kSemiExplicitEuler},
                     {"runge_kutta_merson", IntegratorKind::kRungeKuttaMerson}},
                    "Simbody integrator: fixed-step semi-explicit Euler at the control period, or "
                    "error-controlled Runge-Kutta-Merson."),
       field("integrator.accuracy", "", &C::accuracy, 1e-8, 1e-1,
             "Relative accuracy of the error-controlled integrator.")},
  });
}

ParamFields<ArmSettings> fields() {
  using A = ArmSettings;
  using C = sim::SceneConfig;
  return join<A>({
      {path_field("urdf", &A::urdf,
                  "Arm URDF with 6 revolute joints base_link..tip_link (default: bundled UR5e)."),
       field("base_link", &A::base_link, {}, "URDF link fixed to the world (robot base)."),
       field("tip_link", &A::tip_link, {}, "URDF flange link; its z axis points out of it."),
       field("initial_joint_positions.q1_q3", "rad", &A::q1_q3, -7, 7,
             "Start positions of joints 1-3 (shoulder pan, shoulder lift, elbow)."),
       field("initial_joint_positions.q4_q6", "rad", &A::q4_q6, -7, 7,
             "Start positions of joints 4-6 (wrist 1, 2, 3).")},
      nested(&A::scene, join<C>({nested(&C::board, board_fields()), nested(&C::tool, tool_fields()),
                                 nested(&C::sensor, sensor_fields()),
                                 nested(&C::chalk, chalk_fields()), control_fields()})),
  });
}

}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

sim::SceneConfig scene_config(const ParamValues& values, const BlockContext& ctx) {
  const ArmSettings a = read_params("remote", fields(), values);
  require(ctx.rate_hz > 0, "rate_hz", "control rate must be positive");
  sim::SceneConfig c = a.scene;
  c.dt = 1.0 / ctx.rate_hz;
  c.seed = ctx.seed;
  c.model =
      sim::load_arm_urdf(resolve_resource(a.urdf, ctx), a.base_link, a.tip_link, "remote.urdf");
  c.q0.head<3>() = a.q1_q3;
  c.q0.tail<3>() = a.q4_q6;
  for (int i = 0; i < sim::kJoints; ++i) {
    const sim::JointSpec& j = c.model.joints[static_cast<size_t>(i)];
    require(c.q0[i] >= j.lower && c.q0[i] <= j.upper,
            i < 3 ? "initial_joint_positions.q1_q3" : "initial_joint_positions.q4_q6",
            "joint '" + j.name + "' starts outside its URDF limits");
  }
  require(c.board.normal.norm() > 1e-6, "board.normal", "must not be zero");
  c.board.normal.normalize();
  require(c.tool.tip_radius < c.tool.length, "tool.tip_radius", "must be below tool.length");
  require(c.sensor.rate_hz <= ctx.rate_hz + 1e-9, "sensor.rate_hz",
          "must not exceed the control rate (" + std::to_string(ctx.rate_hz) + " Hz)");
  // Explicit integration of the servo: keep 2 zeta wn dt well below 2.
  require(2.0 * c.servo.damping_ratio * 2.0 * kPi * c.servo.bandwidth_hz * c.dt < 1.0,
          "servo.bandwidth_hz", "too high for the control period (2 zeta wn dt must be < 1)");

  // The tip must start in front of the board.
  const sim::Chain chain(c.model, Eigen::Translation3d(0, 0, c.tool.length) * sim::Iso3::Identity(),
                         sim::MassProps{});
  const Vec3 tip = chain.tip_pose(c.q0).p;
  require((tip - c.board.point).dot(c.board.normal) > c.tool.tip_radius, "board.point",
          "the chalk tip starts on or behind the board surface");
  return c;
}

}  // namespace teleop::remote_simbody_arm
