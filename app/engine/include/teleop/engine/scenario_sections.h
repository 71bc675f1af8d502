#pragma once
/// \file The section table of scenario files: every section (device, mapping, ..., teleop)
/// declared once with its Scenario member, parameter table or block kind, configure-time check
/// and reference text. The loader, the writer (to_yaml) and `--list-parameters` iterate it.
#include <span>

#include "teleop/engine/scenario.h"

namespace teleop {

/// One section of a scenario file.
struct ScenarioSection {
  const char* name;  ///< YAML key
  /// A plugin section (device, controller, feedback, remote): its member, block kind and the
  /// plugin used when the section names none. nullptr for a fixed section.
  PluginSection Scenario::*plugin = nullptr;
  BlockKind kind = BlockKind::kDevice;
  const char* default_plugin = "";
  /// A fixed section: its member and parameter table. nullptr for a plugin section.
  ParamValues Scenario::*values = nullptr;
  ParamTable (*table)() = nullptr;
  /// Cross-parameter checks run after loading (the block's configure(); throws ConfigError);
  /// nullptr when the section has none at load time.
  void (*check)(const ParamValues& values, int rate_hz) = nullptr;
  /// One line for the reference (`--list-parameters`, docs/scenarios.md); fixed sections.
  const char* summary = "";
};

/// Every section, in file order (the order to_yaml() writes them).
std::span<const ScenarioSection> scenario_sections();

/// The top-level keys (run_param_table()) followed by the section names: every key a scenario
/// file may have at its top level, in file order.
std::vector<std::string> scenario_top_level_keys();

}  // namespace teleop
