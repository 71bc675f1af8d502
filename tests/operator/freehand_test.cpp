// Freehand reference: calibration against the paper's human figures, and determinism.
#include "teleop/operator/freehand.h"

#include <gtest/gtest.h>

#include "teleop/operator/simulated_operator.h"

namespace teleop::op {
namespace {

ParamValues defaults() { return ParamValues::defaults(block_info().params); }

// Paper (Experiments): freehand "A-C-G" on a force-sensed board, mean -7.25 N, peak -12.16 N.
constexpr double kHumanMean = -7.25;
constexpr double kHumanPeak = -12.16;

class FreehandCalibration : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(FreehandCalibration, MatchesHumanMeanAndPeakWithinTenPercent) {
  const FreehandResult r = run_freehand(defaults(), GetParam());
  ASSERT_TRUE(r.finished);
  ASSERT_GT(r.contact_samples, 1000u);
  EXPECT_NEAR(r.mean_contact, kHumanMean, 0.1 * std::abs(kHumanMean));
  EXPECT_NEAR(r.peak, kHumanPeak, 0.1 * std::abs(kHumanPeak));
  for (double f : r.force_normal) EXPECT_LE(f, 0.0);  // the board only pushes the pen out
}

INSTANTIATE_TEST_SUITE_P(Seeds, FreehandCalibration, ::testing::Values(1, 2, 3, 7, 42, 1234));

TEST(Freehand, DeterministicPerSeedAndVariesAcrossSeeds) {
  const FreehandResult a = run_freehand(defaults(), 5);
  const FreehandResult b = run_freehand(defaults(), 5);
  const FreehandResult c = run_freehand(defaults(), 6);
  ASSERT_EQ(a.force_normal.size(), b.force_normal.size());
  for (std::size_t i = 0; i < a.force_normal.size(); ++i) {
    ASSERT_EQ(a.force_normal[i], b.force_normal[i]) << i;
    ASSERT_EQ(a.pen[i], b.pen[i]) << i;
  }
  EXPECT_NE(a.mean_contact, c.mean_contact);
}

TEST(Freehand, WritesInsideTheTextBoxWhileInContact) {
  const FreehandResult r = run_freehand(defaults(), 3);
  const auto p = parse_operator_params(defaults());
  const TextLayout t = layout_hershey_text(p.writing.text, p.writing.font, p.writing.letter_height);
  const double margin = 0.003;  // hand impedance tracking error
  for (std::size_t i = 0; i < r.pen.size(); ++i) {
    if (!r.contact[i]) continue;
    const Vec3 rel = r.pen[i] - p.writing.start;
    EXPECT_GT(rel.x(), -margin);
    EXPECT_LT(rel.x(), t.width + margin);
    EXPECT_GT(rel.y(), -margin);
    EXPECT_LT(rel.y(), p.writing.letter_height + margin);
  }
}

}  // namespace
}  // namespace teleop::op
