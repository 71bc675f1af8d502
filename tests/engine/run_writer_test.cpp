#include "teleop/engine/run_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "builtin_registry.h"
#include "file_text.h"
#include "teleop/engine/async_writer.h"

namespace teleop {
namespace {

namespace fs = std::filesystem;
using test::file_text;
const std::string kDemo = TELEOP_SOURCE_DIR "/resources/scenarios/ideal-wall-demo.yaml";

fs::path run_to(const std::string& name, const std::vector<std::string>& sets,
                LogOptions logs = {}) {
  const BlockRegistry reg = test::builtin_registry();
  const Scenario sc = load_scenario(kDemo, sets, reg);
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  Session s(sc, reg);
  RunWriter w(dir.string(), sc, logs);
  {
    AsyncRunWriter async(w);
    TickRecord r;
    while (!s.finished()) {
      s.tick(r);
      async.push(r);
    }
  }
  w.finish(s, 1.0);
  return dir;
}

// The device's operator traits reach metrics.json (the batch turns them into results.csv
// columns), and the device is shown the remote scene every tick.
TEST(RunWriter, MetricsCarryTheDeviceTraitsAndTheDeviceWatchesTheScene) {
  test::scripted_observations() = {};
  const fs::path dir = run_to("traits", {"duration=2", "device={plugin: scripted}"});
  const std::string metrics = file_text(dir / "metrics.json");
  EXPECT_NE(metrics.find("\"traits\": {\"reach\": 0.5}"), std::string::npos) << metrics;
  EXPECT_EQ(test::scripted_observations().views, 2000);
  EXPECT_LT(test::scripted_observations().lowest_tip, 0.5);
}

TEST(RunWriter, WritesEveryOutputFile) {
  const fs::path dir = run_to("demo_a", {"duration=5"});
  for (const char* f :
       {"log.csv", "trace.csv", "events.jsonl", "metrics.json", "scenario.resolved.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream log(dir / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t,stylus_x,stylus_y,stylus_z,p_h_x", 0), 0u);
  for (const char* col : {"p_d_z", "p_c_z", "f_e_z", "f_h_z", "sat_z", "contact_state"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  long rows = 0;
  for (std::string line; std::getline(log, line);) ++rows;
  EXPECT_EQ(rows, 5000);
  const std::string metrics = file_text(dir / "metrics.json");
  for (const char* key :
       {"\"outcome\": \"success\"", "\"md_N\"", "\"delta_fmax_N\"", "\"real_time_factor\"",
        "\"saturation_activations\"", "\"mean_force_N\"", "\"peak_force_N\"", "\"sim_seconds\""})
    EXPECT_NE(metrics.find(key), std::string::npos) << key;
}

TEST(RunWriter, SameSeedGivesAByteIdenticalLog) {
  const std::vector<std::string> sets = {"duration=10", "remote.sensor.noise_std=0.1", "seed=9"};
  const fs::path a = run_to("det_a", sets), b = run_to("det_b", sets);
  EXPECT_EQ(file_text(a / "log.csv"), file_text(b / "log.csv"));
  EXPECT_EQ(file_text(a / "trace.csv"), file_text(b / "trace.csv"));
  EXPECT_EQ(file_text(a / "scenario.resolved.yaml"), file_text(b / "scenario.resolved.yaml"));
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A decimated log (the batch's --keep-logs reduced) is exactly every n-th row of the full log,
// header and first tick included, and so is the trace; metrics.json is unchanged.
TEST(RunWriter, DecimatedLogIsEveryNthRowOfTheFullLog) {
  const std::vector<std::string> sets = {"duration=3", "remote.sensor.noise_std=0.1", "seed=4"};
  const fs::path full = run_to("dec_full", sets), dec = run_to("dec_10", sets, LogOptions{10});
  const auto first_field = [](const std::string& line) { return line.substr(0, line.find(',')); };
  const std::vector<std::string> log = lines(full / "log.csv"), log10 = lines(dec / "log.csv");
  ASSERT_EQ(log.size(), 3001u);
  std::vector<std::string> expected = {log.front()};  // header, then ticks 0, 10, 20, ...
  std::set<std::string> kept_t;
  for (size_t i = 1; i < log.size(); i += 10) {
    expected.push_back(log[i]);
    kept_t.insert(first_field(log[i]));
  }
  EXPECT_EQ(log10, expected);
  const std::vector<std::string> trace = lines(full / "trace.csv");
  std::vector<std::string> expected_trace = {trace.front()};
  for (size_t i = 1; i < trace.size(); ++i)
    if (kept_t.count(first_field(trace[i])) != 0) expected_trace.push_back(trace[i]);
  EXPECT_GT(expected_trace.size(), 10u);
  EXPECT_EQ(lines(dec / "trace.csv"), expected_trace);
  const auto without_wall = [](std::string m) {
    std::string out;
    std::istringstream in(m);
    for (std::string line; std::getline(in, line);)
      if (line.find("wall_seconds") == std::string::npos &&
          line.find("real_time_factor") == std::string::npos)
        out += line + "\n";
    return out;
  };
  EXPECT_EQ(without_wall(file_text(full / "metrics.json")),
            without_wall(file_text(dec / "metrics.json")));
}

TEST(RunWriter, UnwritableOutputIsAClearError) {
  const BlockRegistry reg = test::builtin_registry();
  const Scenario sc = load_scenario(kDemo, {}, reg);
  try {
    RunWriter w("/proc/forbidden/out", sc);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/forbidden/out"), std::string::npos);
  }
}

}  // namespace
}  // namespace teleop
