#pragma once
/// \file The properties the fuzz targets check, shared with the regression tests
/// (tests/engine/fuzz_regression_test.cpp) so a fixed crash stays fixed in the normal test run.
#include <cmath>
#include <exception>
#include <string>

#include "teleop/core/param.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"
#include "teleop/replay/replay_device.h"

namespace teleop::fuzz {

/// Loads `text` as a scenario: it must load or throw ScenarioError, and a loaded scenario's
/// to_yaml() must load again. Returns "" when that holds, else what went wrong.
inline std::string check_scenario_text(const std::string& text, const BlockRegistry& registry) {
  Scenario s;
  try {
    s = load_scenario_text(text, "fuzz.yaml", "/nonexistent", {}, registry);
  } catch (const ScenarioError&) {
    return "";
  } catch (const std::exception& e) {
    return std::string("not a ScenarioError: ") + e.what();
  }
  try {
    load_scenario_text(to_yaml(s), "resolved.yaml", "/nonexistent", {}, registry);
  } catch (const std::exception& e) {
    return std::string("to_yaml() does not load again: ") + e.what();
  }
  return "";
}

/// Parses `text` as a replay CSV: it must throw ConfigError or give finite rows with strictly
/// increasing times and unit quaternions. Returns "" when that holds, else what went wrong.
inline std::string check_replay_csv_text(const std::string& text) {
  try {
    double last_t = -INFINITY;
    for (const auto& r : replay::parse_stylus_csv(text, "fuzz.csv")) {
      if (!std::isfinite(r.t) || !(r.t > last_t)) return "times not finite and increasing";
      if (!r.pose.p.allFinite()) return "non-finite position";
      if (std::abs(r.pose.q.norm() - 1.0) > 1e-9) return "non-unit quaternion";
      last_t = r.t;
    }
  } catch (const ConfigError&) {
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  }
  return "";
}

}  // namespace teleop::fuzz
