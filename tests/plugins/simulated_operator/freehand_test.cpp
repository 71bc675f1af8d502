// Freehand reference: the population of operators calibrated against the paper's human figures
// (median within +-10 %, a real spread between people), the typical operator, determinism.
#include "teleop/operator/freehand.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "quantile.h"
#include "teleop/operator/simulated_operator.h"

namespace teleop::op {
namespace {

ParamValues defaults() { return ParamValues::defaults(block_info().params); }

// Paper (Experiments): freehand "A-C-G" on a force-sensed board, mean -7.25 N, peak -12.16 N.
constexpr double kHumanMean = -7.25;
constexpr double kHumanPeak = -12.16;

using test::quantile;

// Operators 1-20 (the batch's seeds): the median person writes like the paper's human, and
// people differ: the 10th-90th percentile range of the mean force is at least 2 N wide.
TEST(FreehandPopulation, MedianMatchesTheHumanAndPeopleDiffer) {
  std::vector<double> means, peaks;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const FreehandResult r = run_freehand(defaults(), seed);
    ASSERT_TRUE(r.finished) << "operator " << seed;
    ASSERT_GT(r.contact_samples, 1000u);
    for (double f : r.force_normal) ASSERT_LE(f, 0.0);  // the board only pushes the pen out
    means.push_back(r.mean_contact);
    peaks.push_back(r.peak);
  }
  EXPECT_NEAR(quantile(means, 0.5), kHumanMean, 0.1 * std::abs(kHumanMean));
  EXPECT_NEAR(quantile(peaks, 0.5), kHumanPeak, 0.1 * std::abs(kHumanPeak));
  EXPECT_GE(quantile(means, 0.9) - quantile(means, 0.1), 2.0);
}

// Every trait pinned to its most likely value: the typical person is the paper's human.
TEST(FreehandPopulation, TheTypicalOperatorMatchesTheHuman) {
  ParamValues v = defaults();
  for (const TraitSpec& t : trait_table())
    v.set_vec3(std::string("population.") + t.name, Vec3::Constant(t.likely));
  const FreehandResult r = run_freehand(v, 1);
  ASSERT_TRUE(r.finished);
  EXPECT_NEAR(r.mean_contact, kHumanMean, 0.1 * std::abs(kHumanMean));
  EXPECT_NEAR(r.peak, kHumanPeak, 0.1 * std::abs(kHumanPeak));
}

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
  const TrialDraw d = draw_trial(p, 3);
  const TextLayout t = layout_hershey_text(p.writing.text, p.writing.font, d.letter_height);
  const double margin = 0.003;  // hand impedance tracking error
  for (std::size_t i = 0; i < r.pen.size(); ++i) {
    if (!r.contact[i]) continue;
    const Vec3 rel = r.pen[i] - p.writing.start;
    EXPECT_GT(rel.x(), -margin);
    EXPECT_LT(rel.x(), t.width + margin);
    EXPECT_GT(rel.y(), -margin);
    EXPECT_LT(rel.y(), d.letter_height + margin);
  }
}

}  // namespace
}  // namespace teleop::op
