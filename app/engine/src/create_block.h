#pragma once
// Instantiates one block of a scenario from the registry (Session and RemoteEndpoint).
#include <string>
#include <variant>

#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

namespace teleop::detail {

/// What every block of `sc` is told about its run (rate, seed, folders, duration).
inline BlockContext block_context(const Scenario& sc, const std::string& resource_dir) {
  BlockContext ctx;
  ctx.rate_hz = sc.rate_hz;
  ctx.seed = sc.seed;
  ctx.scenario_dir = sc.base_dir;
  ctx.duration_s = sc.duration;
  ctx.resource_dir = resource_dir;
  return ctx;
}

/// Calls the factory `Fn` of `sec.plugin` for `kind`. Throws ScenarioError naming the section
/// when the plugin is missing or rejects its parameters.
template <typename Fn>
auto create_block(const Scenario& sc, const BlockRegistry& reg, BlockKind kind,
                  const PluginSection& sec, const BlockContext& ctx) {
  const BlockRegistry::Entry* e = reg.find(kind, sec.plugin);
  const std::string section = to_string(kind);
  if (!e) {
    throw ScenarioError(sc.source_file, 0, 0, section + ".plugin",
                        "plugin '" + sec.plugin + "' is not available");
  }
  try {
    auto block = std::get<Fn>(e->factory)(sec.values, ctx);
    if (!block) throw ConfigError("the plugin returned no block");
    return block;
  } catch (const ConfigError& ex) {
    throw ScenarioError(sc.source_file, 0, 0, section,
                        "plugin '" + sec.plugin + "' rejected its parameters: " + ex.what());
  }
}

}  // namespace teleop::detail
