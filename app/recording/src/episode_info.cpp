#include "teleop/recording/episode_info.h"

#include <utility>

#include "teleop/engine/remote_query.h"

namespace teleop::recording {

EpisodeInfo episode_info(const Scenario& sc, const BlockRegistry& registry, double record_rate_hz,
                         const std::string& console_version) {
  EpisodeInfo info;
  info.scenario_name = sc.name;
  info.scenario_yaml = to_yaml(sc);
  info.seed = sc.seed;
  info.rate_hz = sc.rate_hz;
  info.record_rate_hz = record_rate_hz;
  decimation(info.rate_hz, info.record_rate_hz);  // throws a user message
  info.console_version = console_version;
  info.sim = remote_is_simulated(sc, registry);
  const std::pair<BlockKind, const PluginSection*> sections[] = {
      {BlockKind::kDevice, &sc.device},
      {BlockKind::kController, &sc.controller},
      {BlockKind::kFeedback, &sc.feedback},
      {BlockKind::kRemote, &sc.remote}};
  for (const auto& [kind, sec] : sections) {
    const BlockRegistry::Entry* e = registry.find(kind, sec->plugin);
    info.plugins.emplace_back(to_string(kind), sec->plugin + " " + (e ? e->info.version : "?"));
  }
  return info;
}

}  // namespace teleop::recording
