// Parameter table and validation of the simbody_arm Remote. Values and their sources are
// documented in docs/remote-simbody.md.
#include <cmath>
#include <fstream>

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

}  // namespace

BlockInfo block_info() {
  BlockInfo info;
  info.id = "simbody_arm";
  info.kind = BlockKind::kRemote;
  info.version = "0.1.0";
  info.capabilities = {{std::string(capability::kSimulated), "true"},
                       {std::string(capability::kSurfacePoint), "board.point"},
                       {std::string(capability::kSurfaceNormal), "board.normal"},
                       {std::string(capability::kRobotDescription), "urdf"}};
  info.description =
      "UR5e-class arm simulated in Simbody: DLS IK + joint servo at the control rate, chalk "
      "tool, wrist F/T sensor and a blackboard.";
  const sim::BoardParams b;
  const sim::ToolParams t;
  const sim::ChalkParams ch;
  const sim::SensorParams s;
  const sim::IkParams ik;
  const sim::ServoParams sv;
  info.params = {
      path_param("urdf", "robots/ur5e.urdf",
                 "Arm URDF with 6 revolute joints base_link..tip_link (default: bundled UR5e)."),
      string_param("base_link", "base_link", {}, "URDF link fixed to the world (robot base)."),
      string_param("tip_link", "tool0", {}, "URDF flange link; its z axis points out of it."),
      vec3_param("initial_joint_positions.q1_q3", "rad", Vec3(0.0, -kPi / 2, -0.7 * kPi), -7, 7,
                 "Start positions of joints 1-3 (shoulder pan, shoulder lift, elbow)."),
      vec3_param("initial_joint_positions.q4_q6", "rad", Vec3(0.2 * kPi, kPi / 2, 0.0), -7, 7,
                 "Start positions of joints 4-6 (wrist 1, 2, 3)."),
      vec3_param("board.point", "m", b.point, -10, 10,
                 "A point of the board's writing surface, robot base frame."),
      vec3_param("board.normal", "", b.normal, -1, 1,
                 "Board surface normal pointing out of the board, towards the robot."),
      scalar_param("board.stiffness", "N/m", b.stiffness, 1e2, 1e6,
                   "Normal contact stiffness K_e of chalk tip + board."),
      scalar_param("board.damping", "N s/m", b.damping, 0, 1e4, "Normal contact damping."),
      scalar_param("board.friction", "", b.friction, 0, 2,
                   "Coulomb friction coefficient of chalk on the board."),
      scalar_param("board.slip_velocity", "m/s", b.slip_velocity, 1e-4, 1,
                   "Regularisation velocity of the friction law (smaller: closer to Coulomb)."),
      scalar_param("board.contact_threshold", "N", b.contact_threshold, 0, 100,
                   "Normal force above which the tip counts as writing (trace, in_contact)."),
      scalar_param("tool.mass", "kg", t.mass, 0, 20, "Mass of chalk holder + chalk."),
      vec3_param("tool.com", "m", t.com, -1, 1,
                 "Tool centre of mass in the sensor (tool tip) frame; z < 0 is behind the tip."),
      scalar_param("tool.length", "m", t.length, 0.01, 1,
                   "Flange to chalk tip along the flange z axis."),
      scalar_param("tool.radius", "m", t.radius, 0.001, 0.2,
                   "Holder radius (inertia of a solid cylinder of this radius and length)."),
      scalar_param("tool.tip_radius", "m", t.tip_radius, 0.0005, 0.05,
                   "Radius of the chalk tip's contact sphere."),
      scalar_param("sensor.noise_std", "N", s.noise_std, 0, 100,
                   "Standard deviation of the white noise on each force axis."),
      scalar_param("sensor.torque_noise_std", "N m", s.torque_noise_std, 0, 10,
                   "Standard deviation of the white noise on each torque axis."),
      vec3_param("sensor.bias", "N", s.bias, -100, 100, "Constant force offset of the sensor."),
      vec3_param("sensor.torque_bias", "N m", s.torque_bias, -10, 10,
                 "Constant torque offset of the sensor."),
      scalar_param("sensor.rate_hz", "Hz", s.rate_hz, 1, 100000,
                   "Sample rate; readings are held between samples (<= control rate)."),
      scalar_param("chalk.diameter", "m", ch.diameter, 1e-3, 0.05, "Diameter of the chalk stick."),
      scalar_param("chalk.protrusion", "m", ch.protrusion, 1e-3, 0.1,
                   "Free length of the stick from the holder's jaws to the tip (bending lever)."),
      scalar_param("chalk.flexural_strength", "Pa", ch.flexural_strength, 1e4, 1e9,
                   "Modulus of rupture: bending stress at the jaws that snaps the stick."),
      scalar_param("chalk.compressive_strength", "Pa", ch.compressive_strength, 1e4, 1e10,
                   "Axial compressive stress that crushes the stick."),
      scalar_param("chalk.density", "kg/m^3", ch.density, 100, 2e4,
                   "Density of the stick (impact stress wave)."),
      scalar_param("chalk.youngs_modulus", "Pa", ch.youngs_modulus, 1e6, 1e12,
                   "Young's modulus of the stick (impact stress wave)."),
      scalar_param("servo.bandwidth_hz", "Hz", sv.bandwidth_hz, 1, 100,
                   "Natural frequency of every joint position loop."),
      scalar_param("servo.damping_ratio", "", sv.damping_ratio, 0.1, 3,
                   "Damping ratio of every joint position loop."),
      scalar_param("ik.damping", "", ik.damping, 0, 1,
                   "Maximum damping of the damped-least-squares IK (near singularities)."),
      scalar_param("ik.singular_threshold", "", ik.singular_threshold, 1e-4, 1,
                   "Smallest Jacobian singular value below which damping ramps in."),
      scalar_param("ik.position_tolerance", "m", ik.position_tolerance, 1e-5, 1,
                   "Unreached position per tick above which workspace_limit is raised."),
      scalar_param("ik.orientation_tolerance", "rad", ik.orientation_tolerance, 1e-4, 3,
                   "Unreached orientation per tick above which workspace_limit is raised."),
      string_param("integrator.method", "semi_explicit_euler",
                   {"semi_explicit_euler", "runge_kutta_merson"},
                   "Simbody integrator: fixed-step semi-explicit Euler at the control period, or "
                   "error-controlled Runge-Kutta-Merson."),
      scalar_param("integrator.accuracy", "", 1e-3, 1e-8, 1e-1,
                   "Relative accuracy of the error-controlled integrator."),
  };
  return info;
}

sim::SceneConfig scene_config(const ParamValues& values, const BlockContext& ctx) {
  const BlockInfo info = block_info();
  for (const ParamSpec& spec : info.params) {
    if (!values.contains(spec.name)) throw ConfigError("remote." + spec.name + ": missing");
    const std::string err = check_value(spec, values.get(spec.name));
    require(err.empty(), spec.name, err);
  }
  require(ctx.rate_hz > 0, "rate_hz", "control rate must be positive");
  sim::SceneConfig c;
  c.dt = 1.0 / ctx.rate_hz;
  c.seed = ctx.seed;
  const std::string urdf = resolve_resource(values.text("urdf"), ctx);
  c.model =
      sim::load_arm_urdf(urdf, values.text("base_link"), values.text("tip_link"), "remote.urdf");
  c.q0.head<3>() = values.vec3("initial_joint_positions.q1_q3");
  c.q0.tail<3>() = values.vec3("initial_joint_positions.q4_q6");
  for (int i = 0; i < sim::kJoints; ++i) {
    const sim::JointSpec& j = c.model.joints[static_cast<size_t>(i)];
    require(c.q0[i] >= j.lower && c.q0[i] <= j.upper,
            i < 3 ? "initial_joint_positions.q1_q3" : "initial_joint_positions.q4_q6",
            "joint '" + j.name + "' starts outside its URDF limits");
  }
  c.board.point = values.vec3("board.point");
  const Vec3 n = values.vec3("board.normal");
  require(n.norm() > 1e-6, "board.normal", "must not be zero");
  c.board.normal = n.normalized();
  c.board.stiffness = values.scalar("board.stiffness");
  c.board.damping = values.scalar("board.damping");
  c.board.friction = values.scalar("board.friction");
  c.board.slip_velocity = values.scalar("board.slip_velocity");
  c.board.contact_threshold = values.scalar("board.contact_threshold");
  c.tool.mass = values.scalar("tool.mass");
  c.tool.com = values.vec3("tool.com");
  c.tool.length = values.scalar("tool.length");
  c.tool.radius = values.scalar("tool.radius");
  c.tool.tip_radius = values.scalar("tool.tip_radius");
  require(c.tool.tip_radius < c.tool.length, "tool.tip_radius", "must be below tool.length");
  c.sensor.noise_std = values.scalar("sensor.noise_std");
  c.sensor.torque_noise_std = values.scalar("sensor.torque_noise_std");
  c.sensor.bias = values.vec3("sensor.bias");
  c.sensor.torque_bias = values.vec3("sensor.torque_bias");
  c.sensor.rate_hz = values.scalar("sensor.rate_hz");
  require(c.sensor.rate_hz <= ctx.rate_hz + 1e-9, "sensor.rate_hz",
          "must not exceed the control rate (" + std::to_string(ctx.rate_hz) + " Hz)");
  c.chalk.diameter = values.scalar("chalk.diameter");
  c.chalk.protrusion = values.scalar("chalk.protrusion");
  c.chalk.flexural_strength = values.scalar("chalk.flexural_strength");
  c.chalk.compressive_strength = values.scalar("chalk.compressive_strength");
  c.chalk.density = values.scalar("chalk.density");
  c.chalk.youngs_modulus = values.scalar("chalk.youngs_modulus");
  c.servo.bandwidth_hz = values.scalar("servo.bandwidth_hz");
  c.servo.damping_ratio = values.scalar("servo.damping_ratio");
  // Explicit integration of the servo: keep 2 zeta wn dt well below 2.
  require(2.0 * c.servo.damping_ratio * 2.0 * kPi * c.servo.bandwidth_hz * c.dt < 1.0,
          "servo.bandwidth_hz", "too high for the control period (2 zeta wn dt must be < 1)");
  c.ik.damping = values.scalar("ik.damping");
  c.ik.singular_threshold = values.scalar("ik.singular_threshold");
  c.ik.position_tolerance = values.scalar("ik.position_tolerance");
  c.ik.orientation_tolerance = values.scalar("ik.orientation_tolerance");
  c.integrator = values.text("integrator.method") == "runge_kutta_merson"
                     ? sim::IntegratorKind::kRungeKuttaMerson
                     : sim::IntegratorKind::kSemiExplicitEuler;
  c.accuracy = values.scalar("integrator.accuracy");

  // The tip must start in front of the board.
  const sim::Chain chain(c.model, Eigen::Translation3d(0, 0, c.tool.length) * sim::Iso3::Identity(),
                         sim::MassProps{});
  const Vec3 tip = chain.tip_pose(c.q0).p;
  require((tip - c.board.point).dot(c.board.normal) > c.tool.tip_radius, "board.point",
          "the chalk tip starts on or behind the board surface");
  return c;
}

}  // namespace teleop::remote_simbody_arm
