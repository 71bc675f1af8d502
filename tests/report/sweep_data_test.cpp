// The sweep part of teleop-report (issue 23): reading a swept batch, the curves of a metric
// against a key (type-7 quartiles per value, pooled over the other keys), axes.
#include "sweep_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "report_error.h"

namespace teleop::report {
namespace {

std::string write_batch(const std::string& name, const std::string& csv) {
  const auto dir = std::filesystem::temp_directory_path() / ("sweep_data_test_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json")
      << R"({"batch": {"scenarios": ["A", "B"], "trials": 3, "base_seed": 1, "shard": null,
            "version": "t", "sweep": {"mode": "product", "keys": ["k", "v"], "points": 4}},
  "points": [
   {"point": 0, "folder": "points/point-0", "values": {"k": "1", "v": "[0,1]"}, "scenarios": {}},
   {"point": 1, "folder": "points/point-1", "values": {"k": "1", "v": "[1,0]"}, "scenarios": {}},
   {"point": 2, "folder": "points/point-2", "values": {"k": "2.5", "v": "[0,1]"}, "scenarios": {}},
   {"point": 3, "folder": "points/point-3", "values": {"k": "2.5", "v": "[1,0]"}, "scenarios": {}}
  ]})";
  std::ofstream(dir / "results.csv") << csv;
  return dir.string();
}

const char* kCsv =
    "scenario,trial,seed,outcome,point,k,v,md_N,sim_seconds,traits.gain\n"
    "A,0,1,success,0,1,\"[0,1]\",1,1,4\n"
    "A,1,2,success,0,1,\"[0,1]\",2,1,4\n"
    "A,0,1,success,1,1,\"[1,0]\",3,1,4\n"
    "A,1,2,safety_stop,1,1,\"[1,0]\",4,1,4\n"
    "A,0,1,success,2,2.5,\"[0,1]\",10,1,4\n"
    "A,0,1,success,3,2.5,\"[1,0]\",,1,4\n"
    "B,0,1,success,3,2.5,\"[1,0]\",7,1,4\n";

TEST(SweepData, ReadsPointsAndMetricColumns) {
  const SweepBatch b = read_sweep_batch(write_batch("read", kCsv));
  EXPECT_TRUE(is_sweep_batch(b.dir));
  EXPECT_EQ(b.keys, (std::vector<std::string>{"k", "v"}));
  ASSERT_EQ(b.points.size(), 4u);
  EXPECT_EQ(b.points[1].values[1], "[1,0]");
  EXPECT_EQ(b.metrics, (std::vector<std::string>{"md_N", "sim_seconds"}));  // no traits.*
  ASSERT_EQ(b.rows.size(), 7u);
  EXPECT_EQ(b.rows[5].metrics.count("md_N"), 0u);  // empty cell: no value
  EXPECT_TRUE(metric_varies(b, "md_N"));
  EXPECT_FALSE(metric_varies(b, "sim_seconds"));
}

TEST(SweepData, CurvesPoolOverTheOtherKeys) {
  const SweepBatch b = read_sweep_batch(write_batch("curves", kCsv));
  const SweepAxis k = sweep_axis(b, 0);
  EXPECT_TRUE(k.numeric);
  EXPECT_EQ(k.numbers, (std::vector<double>{1, 2.5}));
  EXPECT_FALSE(sweep_axis(b, 1).numeric);  // vectors: categories
  const std::vector<SweepCurve> c = sweep_curves(b, 0, "md_N");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].scenario, "A");
  ASSERT_EQ(c[0].x.size(), 2u);
  // k = 1: points 0 and 1 pooled, values 1 2 3 4 -> Q1 1.75, median 2.5, Q3 3.25 (type 7).
  EXPECT_DOUBLE_EQ(c[0].stats[0].q1, 1.75);
  EXPECT_DOUBLE_EQ(c[0].stats[0].median, 2.5);
  EXPECT_DOUBLE_EQ(c[0].stats[0].q3, 3.25);
  EXPECT_EQ(c[0].stats[0].n, 4);
  EXPECT_EQ(c[0].stats[1].n, 1);  // k = 2.5: one trial with a value
  EXPECT_EQ(c[1].scenario, "B");
  EXPECT_EQ(c[1].x, (std::vector<int>{1}));
}

TEST(SweepData, BadPointColumnNamesTheLine) {
  const std::string dir =
      write_batch("bad", "scenario,trial,seed,outcome,point,k,v,md_N\nA,0,1,success,9,1,x,1\n");
  try {
    read_sweep_batch(dir);
    FAIL() << "no error";
  } catch (const ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("results.csv:2: column 'point'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace teleop::report
