#pragma once
/// \file The root attributes of an episode, from the scenario that runs and the plugins that
/// build it: one definition for every front end that records (headless, GUI).
#include <string>

#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"
#include "teleop/recording/episode_recorder.h"

namespace teleop::recording {

/// Scenario name, resolved YAML, seed, rates, `console_version`, whether the remote is simulated
/// (its capability) and the plugin and version of each section. Throws std::invalid_argument
/// with a user message when `record_rate_hz` does not divide the control rate.
EpisodeInfo episode_info(const Scenario& sc, const BlockRegistry& registry, double record_rate_hz,
                         const std::string& console_version);

}  // namespace teleop::recording
