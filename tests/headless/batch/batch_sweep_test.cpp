// Sweep grids (issue 23, docs/batch.md "Sweeps"): list parsing, product and zip, point
// overrides, the sweep columns of results.csv and the points of summary.json.
#include "batch_sweep.h"

#include <gtest/gtest.h>

#include "batch_results.h"
#include "batch_summary.h"

namespace teleop::app {
namespace {

TEST(BatchSweep, SplitsValuesOutsideBrackets) {
  const SweepList l =
      parse_sweep_list("controller.stiffness=[1, 2,3], [4,5,6] ,{a: 1, b: 2},'x,y'");
  EXPECT_EQ(l.key, "controller.stiffness");
  ASSERT_EQ(l.values.size(), 4u);
  EXPECT_EQ(l.values[0], "[1, 2,3]");
  EXPECT_EQ(l.values[1], "[4,5,6]");
  EXPECT_EQ(l.values[2], "{a: 1, b: 2}");
  EXPECT_EQ(l.values[3], "'x,y'");
}

TEST(BatchSweep, RejectsMalformedLists) {
  EXPECT_THROW(parse_sweep_list("novalue"), SweepError);
  EXPECT_THROW(parse_sweep_list("=1,2"), SweepError);
  EXPECT_THROW(parse_sweep_list("k=1,,2"), SweepError);
  EXPECT_THROW(parse_sweep_list("k=[1,2"), SweepError);
  EXPECT_THROW(parse_sweep_list("k=1]"), SweepError);
  EXPECT_THROW(parse_sweep_list("k='a"), SweepError);
}

TEST(BatchSweep, ProductVariesTheLastKeyFastest) {
  const Sweep s = make_sweep({{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}}, false);
  ASSERT_EQ(s.point_count(), 6);
  EXPECT_EQ(s.points[0], (std::vector<std::string>{"1", "x"}));
  EXPECT_EQ(s.points[2], (std::vector<std::string>{"1", "z"}));
  EXPECT_EQ(s.points[3], (std::vector<std::string>{"2", "x"}));
  EXPECT_EQ(s.overrides(5), (std::vector<std::string>{"a=2", "b=z"}));
  EXPECT_EQ(s.describe(4), "a=2 b=y");
  EXPECT_EQ(point_folder(s, 4), "points/point-4");
}

TEST(BatchSweep, ZipPairsEqualLengthLists) {
  const Sweep s = make_sweep({{"a", {"1", "2"}}, {"b", {"x", "y"}}}, true);
  ASSERT_EQ(s.point_count(), 2);
  EXPECT_EQ(s.points[1], (std::vector<std::string>{"2", "y"}));
  EXPECT_THROW(make_sweep({{"a", {"1", "2"}}, {"b", {"x"}}}, true), SweepError);
}

TEST(BatchSweep, RefusesSeedAndRepeatedKeys) {
  EXPECT_THROW(make_sweep({{"seed", {"1", "2"}}}, false), SweepError);
  EXPECT_THROW(make_sweep({{"a", {"1"}}, {"a", {"2"}}}, false), SweepError);
}

TEST(BatchSweep, NoSweepIsOneImplicitPoint) {
  const Sweep s = make_sweep({}, false);
  EXPECT_FALSE(s.active());
  EXPECT_EQ(s.point_count(), 1);
  EXPECT_TRUE(s.overrides(0).empty());
  EXPECT_EQ(point_folder(s, 0), "");
}

TrialResult trial(int point, std::uint64_t seed, double md) {
  TrialResult r;
  r.point = point;
  r.scenario = "A";
  r.trial = static_cast<int>(seed) - 1;
  r.seed = seed;
  r.outcome = "success";
  r.metrics = {{"md_N", md}};
  return r;
}

TEST(BatchSweep, ResultsCsvHasPointAndKeyColumns) {
  const Sweep s = make_sweep({{"k.v", {"[1,2]", "[3,4]"}}}, false);
  std::vector<TrialResult> rs = {trial(1, 1, 2.5), trial(0, 2, 1), trial(0, 1, 0.5)};
  sort_results(rs);
  EXPECT_EQ(results_csv(rs, s),
            "scenario,trial,seed,outcome,point,k.v,md_N\n"
            "A,0,1,success,0,\"[1,2]\",0.5\n"
            "A,1,2,success,0,\"[1,2]\",1\n"
            "A,0,1,success,1,\"[3,4]\",2.5\n");
  EXPECT_EQ(results_csv(rs).substr(0, 32), "scenario,trial,seed,outcome,md_N");
  EXPECT_EQ(csv_cell("say \"hi\", x"), "\"say \"\"hi\"\", x\"");
}

TEST(BatchSweep, SummaryGroupsByPoint) {
  const Sweep s = make_sweep({{"k", {"1", "2"}}}, false);
  BatchInfo info;
  info.scenarios = {"A"};
  info.trials = 2;
  info.version = "t";
  std::vector<TrialResult> rs = {trial(0, 1, 1), trial(0, 2, 3), trial(1, 1, 10), trial(1, 2, 20)};
  const std::string js = sweep_summary_json(info, s, rs, {});
  EXPECT_NE(js.find("\"sweep\": {\"mode\": \"product\", \"keys\": [\"k\"], \"points\": 2}"),
            std::string::npos);
  const auto p0 =
      js.find("{\"point\": 0, \"folder\": \"points/point-0\", \"values\": {\"k\": \"1\"}");
  const auto p1 =
      js.find("{\"point\": 1, \"folder\": \"points/point-1\", \"values\": {\"k\": \"2\"}");
  ASSERT_NE(p0, std::string::npos);
  ASSERT_NE(p1, std::string::npos);
  // Each point's statistics are over its own trials: median 2 at point 0, 15 at point 1.
  const auto m0 = js.find("\"md_N\": {\"median\": 2,", p0);
  const auto m1 = js.find("\"md_N\": {\"median\": 15,", p1);
  EXPECT_TRUE(m0 != std::string::npos && m0 < p1);
  EXPECT_NE(m1, std::string::npos);
}

}  // namespace
}  // namespace teleop::app
