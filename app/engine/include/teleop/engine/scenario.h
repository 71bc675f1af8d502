#pragma once
/// \file Scenario files (YAML): loading with validation against the blocks' parameter tables,
/// `--set key.path=value` overrides, and the fully resolved form written next to every run.
/// The schema is documented in docs/scenarios.md.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "teleop/core/param.h"
#include "teleop/core/plugin_info.h"
#include "teleop/engine/registry.h"

namespace teleop {

/// A user-facing scenario error: names the file, line, column and key, and what was expected.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// One pluggable section (device, controller, feedback, remote).
struct PluginSection {
  std::string plugin;  ///< id, e.g. "admittance"
  ParamValues values;  ///< complete (defaults filled in) and validated
};

/// A loaded, validated scenario. Each section member is bound to its YAML key, parameter table
/// and checks in the section table (scenario_sections.h), which the loader and writer iterate.
struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;  ///< absolute path of the YAML file
  std::string base_dir;     ///< directory relative paths were resolved against
  double duration = 30.0;   ///< s
  int rate_hz = 1000;
  std::uint64_t seed = 1;
  PluginSection device, controller, feedback, remote;
  ParamValues mapping, filter, contact, safety, faults, metrics;
  ParamValues transport;  ///< master <-> remote link (transport_param_table(), remote_link.h)
  ParamValues passivity;  ///< time-domain passivity on the loop (Passivity::param_table())
  ParamValues teleop;     ///< operator modes: scale, locks, feedback scale, alignment gate
};

/// Parameter tables of the fixed (non-plugin) sections.
ParamTable run_param_table();      ///< top level: name, description, duration, rate_hz, seed
ParamTable safety_param_table();   ///< safety: the SafetySupervisor's table
ParamTable metrics_param_table();  ///< metrics: human_mean_N, human_peak_N, axis

/// Loads `path`, applies `overrides` ("key.path=value", value in YAML syntax), validates every
/// key against `registry`. Throws ScenarioError.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const BlockRegistry& registry);

/// Same, from text; `display_name` is used in errors and `base_dir` resolves relative paths.
Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const std::string& base_dir, const std::vector<std::string>& overrides,
                            const BlockRegistry& registry);

/// The complete configuration, defaults included, as YAML that load_scenario() accepts.
std::string to_yaml(const Scenario& s);

/// One parameter value as the scenario writer writes it ("0.5", "[1, 2, 3]", rows of a matrix
/// as "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"), for messages that print a key to paste into a file.
std::string to_yaml(const ParamValue& v);

/// Shortest text that parses back to exactly `x`.
std::string format_double(double x);

}  // namespace teleop
