// URDF -> ArmModel with urdfdom. No Simbody here, but compiled with the rest of teleop_sim.
#include "teleop/sim/arm_model.h"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <vector>

#include "teleop/core/param.h"

namespace teleop::sim {
namespace {

Iso3 to_iso(const urdf::Pose& p) {
  Iso3 x = Iso3::Identity();
  x.linear() =
      Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  x.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return x;
}

MassProps mass_of(const urdf::LinkConstSharedPtr& link) {
  MassProps m;
  if (!link || !link->inertial) return m;
  const urdf::Inertial& in = *link->inertial;
  const Iso3 X = to_iso(in.origin);
  Mat3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  m.mass = in.mass;
  m.com = X.translation();
  m.inertia = X.linear() * I * X.linear().transpose();
  return m;
}

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

MassProps combine(const MassProps& a, const MassProps& b, const Iso3& X_ab) {
  MassProps out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) return out;
  const Vec3 cb = X_ab * b.com;
  out.com = (a.mass * a.com + b.mass * cb) / out.mass;
  const Mat3 Ib = X_ab.linear() * b.inertia * X_ab.linear().transpose();
  // Parallel-axis theorem: I_about_c = I_com - m skew(d)^2 with d = com - c.
  const Vec3 da = a.com - out.com;
  const Vec3 db = cb - out.com;
  out.inertia = a.inertia - a.mass * skew(da) * skew(da) + Ib - b.mass * skew(db) * skew(db);
  return out;
}

ArmModel load_arm_urdf(const std::string& path, const std::string& base_link,
                       const std::string& tip_link, const std::string& key) {
  if (!std::ifstream(path).good())
    throw ConfigError(key + ": cannot open URDF file '" + path + "'");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) throw ConfigError(key + ": '" + path + "' is not a valid URDF file");
  urdf::LinkConstSharedPtr link = model->getLink(tip_link);
  if (!link) throw ConfigError(key + ": URDF has no tip link '" + tip_link + "'");
  if (!model->getLink(base_link)) {
    throw ConfigError(key + ": URDF has no base link '" + base_link + "'");
  }
  std::vector<urdf::JointConstSharedPtr> chain;  // tip -> base
  while (link->name != base_link) {
    if (!link->parent_joint) {
      throw ConfigError(key + ": link '" + tip_link + "' is not below '" + base_link + "'");
    }
    chain.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
  }
  ArmModel arm;
  arm.base_link = base_link;
  arm.tip_link = tip_link;
  Iso3 pending = Iso3::Identity();
  int n = 0;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const urdf::Joint& j = **it;
    const Iso3 origin = to_iso(j.parent_to_joint_origin_transform);
    const urdf::LinkConstSharedPtr child = model->getLink(j.child_link_name);
    if (j.type == urdf::Joint::FIXED) {
      pending = pending * origin;
      if (n > 0) {
        MassProps& body = arm.joints[static_cast<size_t>(n - 1)].link;
        body = combine(body, mass_of(child), pending);
      }
      continue;
    }
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS) {
      throw ConfigError(key + ": joint '" + j.name + "' is neither revolute nor fixed");
    }
    if (n == kJoints) throw ConfigError(key + ": chain has more than 6 revolute joints");
    JointSpec& js = arm.joints[static_cast<size_t>(n++)];
    js.name = j.name;
    js.origin = pending * origin;
    pending = Iso3::Identity();
    js.axis = Vec3(j.axis.x, j.axis.y, j.axis.z);
    if (js.axis.norm() < 1e-9) throw ConfigError(key + ": joint '" + j.name + "' has no axis");
    js.axis.normalize();
    if (j.limits) {
      if (j.type == urdf::Joint::REVOLUTE) {
        js.lower = j.limits->lower;
        js.upper = j.limits->upper;
      }
      if (j.limits->velocity > 0.0) js.velocity = j.limits->velocity;
      if (j.limits->effort > 0.0) js.effort = j.limits->effort;
    }
    js.link = mass_of(child);
    if (js.link.mass <= 0.0 && n < kJoints) {
      throw ConfigError(key + ": link '" + j.child_link_name + "' has no mass");
    }
  }
  if (n != kJoints) {
    throw ConfigError(key + ": chain '" + base_link + "' -> '" + tip_link + "' has " +
                      std::to_string(n) + " revolute joints, expected 6");
  }
  arm.tip_offset = pending;
  return arm;
}

}  // namespace teleop::sim
