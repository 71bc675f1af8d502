// URDF loading and the Eigen chain against Simbody.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "sim_test_util.h"
#include "teleop/sim/resources.h"

namespace teleop::sim {
namespace {

TEST(ArmModel, BundledUr5eLoads) {
  const ArmModel m = load_arm_urdf(default_urdf_path(), "base_link", "tool0");
  const double masses[] = {3.761, 8.058, 2.846, 1.37, 1.3, 0.365};
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_NEAR(m.joints[static_cast<size_t>(i)].link.mass, masses[i], 1e-9);
    EXPECT_NEAR(m.joints[static_cast<size_t>(i)].velocity, M_PI, 1e-4);
  }
  EXPECT_NEAR(m.tip_offset.translation().z(), 0.0996, 1e-9);
}

TEST(ArmModel, MissingFileNamesKey) {
  try {
    load_arm_urdf("/nonexistent.urdf", "base_link", "tool0", "remote.urdf");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("remote.urdf"), std::string::npos);
  }
  EXPECT_THROW(load_arm_urdf(default_urdf_path(), "base_link", "no_such_link"), ConfigError);
  EXPECT_THROW(load_arm_urdf(default_urdf_path(), "wrist_1_link", "tool0"), ConfigError);
}

TEST(ArmModel, CombineMassProps) {
  MassProps a{1.0, Vec3(0, 0, 0), Mat3::Zero()};
  MassProps b{1.0, Vec3(0, 0, 0), Mat3::Zero()};
  Iso3 x = Iso3::Identity();
  x.translation() = Vec3(2, 0, 0);
  const MassProps c = combine(a, b, x);
  EXPECT_NEAR(c.mass, 2.0, 1e-12);
  EXPECT_NEAR(c.com.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.inertia(1, 1), 2.0, 1e-12);  // two unit masses at +-1 m
  EXPECT_NEAR(c.inertia(0, 0), 0.0, 1e-12);
}

TEST(Chain, MatchesSimbodyAndDhAtSeveralConfigurations) {
  const Vec6 qs[] = {Vec6::Zero(), (Vec6() << 0.3, -1.2, 1.1, -0.4, 0.9, 0.2).finished(),
                     (Vec6() << -1.0, -2.0, -2.2, 0.7, 1.5, -0.5).finished()};
  for (const Vec6& q : qs) {
    SceneConfig c = test::default_config();
    c.q0 = q;
    c.board.point = Vec3(50, 0, 0);  // far away: no contact whatever the pose
    ArmScene scene(c);
    const Pose a = scene.simbody_tip_pose();
    const Pose b = scene.chain().tip_pose(q);
    EXPECT_LT((a.p - b.p).norm(), 1e-9);
    EXPECT_GT(std::abs(a.q.dot(b.q)), 1.0 - 1e-12);
  }
  // Stretched UR5e at q = 0 (DH): tip at x = a2 + a3, y = -(d4 + d6 + L), z = d1 - d5.
  const SceneConfig c = test::default_config();
  const Pose p = Chain(c.model, Iso3(Eigen::Translation3d(0, 0, 0.15)), {}).tip_pose(Vec6::Zero());
  EXPECT_NEAR(p.p.x(), -0.8172, 1e-9);
  EXPECT_NEAR(p.p.y(), -(0.1333 + 0.0996 + 0.15), 1e-9);
  EXPECT_NEAR(p.p.z(), 0.1625 - 0.0997, 1e-9);
}

TEST(Chain, JacobianMatchesFiniteDifferences) {
  const SceneConfig c = test::default_config();
  const Chain chain(c.model, Iso3(Eigen::Translation3d(0, 0, 0.15)), {});
  const Vec6 q = (Vec6() << 0.3, -1.2, 1.1, -0.4, 0.9, 0.2).finished();
  Chain::Frames f;
  chain.forward(q, f);
  Jacobian J;
  chain.jacobian(f, J);
  const double h = 1e-7;
  for (int i = 0; i < kJoints; ++i) {
    Vec6 qh = q;
    qh[i] += h;
    Chain::Frames fh;
    chain.forward(qh, fh);
    const Vec3 dp = (fh.tip.translation() - f.tip.translation()) / h;
    const Eigen::AngleAxisd aa(fh.tip.linear() * f.tip.linear().transpose());
    const Vec3 dw = aa.angle() * aa.axis() / h;
    EXPECT_LT((dp - J.block<3, 1>(3, i)).norm(), 1e-5) << i;
    EXPECT_LT((dw - J.block<3, 1>(0, i)).norm(), 1e-5) << i;
  }
}

}  // namespace
}  // namespace teleop::sim

namespace teleop::sim {
namespace {

TEST(DlsIk, TracksSmallestSingularValueAndStaysFiniteAtSingularity) {
  const SceneConfig c = test::default_config();
  const Chain chain(c.model, Iso3(Eigen::Translation3d(0, 0, 0.15)), {});
  DlsIk ik(chain, IkParams{}, 1e-3);
  Vec6 q = (Vec6() << 0.3, -1.2, 1.1, -0.4, 0.9, 0.2).finished();
  Vec6 qd;
  const Pose target = chain.tip_pose(q);
  for (int i = 0; i < 20; ++i) ik.step(target, q, qd);  // converge the estimate in place
  const IkResult r = ik.step(target, q, qd);
  Chain::Frames f;
  chain.forward(q, f);
  Jacobian J;
  chain.jacobian(f, J);
  const double exact = Eigen::JacobiSVD<Jacobian>(J).singularValues()[5];
  EXPECT_NEAR(r.sigma_min, exact, 1e-6 + 1e-3 * exact);
  // Elbow straight and wrist aligned: singular. The step must stay finite and bounded.
  Vec6 qs = Vec6::Zero();
  const Pose far = {Vec3(-1.5, -0.4, 0.06), Quat::Identity()};
  const IkResult rs = ik.step(far, qs, qd);
  EXPECT_LT(rs.sigma_min, 1e-6);
  EXPECT_TRUE(qs.allFinite() && qd.allFinite());
  EXPECT_TRUE(rs.limited);
  EXPECT_LE(qd.cwiseAbs().maxCoeff(), M_PI + 1e-9);
}

}  // namespace
}  // namespace teleop::sim
