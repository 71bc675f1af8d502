#include "teleop/core/contact_classifier.h"

#include <gtest/gtest.h>

namespace teleop {
namespace {

ContactClassifier::Params params() {
  return ContactClassifier::configure(ParamValues::defaults(ContactClassifier::param_table()),
                                      1000);
}

TEST(ContactClassifier, WalksThroughThePapersFourStates) {
  const auto p = params();
  ContactClassifier::State s;
  const AxisFlags none{}, sat{false, false, true};
  EXPECT_EQ(ContactClassifier::step(p, s, Vec3(0, 0, 0.1), none), ContactState::kNoContact);
  EXPECT_EQ(ContactClassifier::step(p, s, Vec3(0, 0, 2.0), none), ContactState::kCollision);
  for (int i = 0; i < 60; ++i) ContactClassifier::step(p, s, Vec3(0, 0, 5.0), none);
  EXPECT_EQ(ContactClassifier::step(p, s, Vec3(0, 0, 5.0), none), ContactState::kPenetration);
  EXPECT_EQ(ContactClassifier::step(p, s, Vec3(0, 0, 12.5), sat), ContactState::kSaturation);
  EXPECT_EQ(ContactClassifier::step(p, s, Vec3(0, 0, 0.0), none), ContactState::kNoContact);
}

TEST(ContactClassifier, HysteresisIgnoresNoiseAroundTheThreshold) {
  const auto p = params();
  ContactClassifier::State s;
  ContactClassifier::step(p, s, Vec3(0, 0, 1.0), {});
  int exits = 0;
  for (int i = 0; i < 1000; ++i) {  // noise between release (0.3) and contact (0.5) thresholds
    const double f = 0.4 + 0.09 * std::sin(i * 0.7);
    exits += ContactClassifier::step(p, s, Vec3(0, 0, f), {}) == ContactState::kNoContact;
  }
  EXPECT_EQ(exits, 0);
}

TEST(ContactClassifier, RejectsReleaseAboveContactThreshold) {
  ParamValues v = ParamValues::defaults(ContactClassifier::param_table());
  v.set_scalar("release_threshold", 2.0);
  EXPECT_THROW(ContactClassifier::configure(v, 1000), ConfigError);
}

}  // namespace
}  // namespace teleop
