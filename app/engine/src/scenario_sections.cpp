// The section table of scenario files and the parameter tables of the fixed sections that
// belong to no block.
#include "teleop/engine/scenario_sections.h"

#include "teleop/core/contact_classifier.h"
#include "teleop/core/mapping.h"
#include "teleop/core/passivity.h"
#include "teleop/core/safety_supervisor.h"
#include "teleop/core/teleop_modes.h"
#include "teleop/core/tremor_filter.h"
#include "teleop/engine/fault_injection.h"
#include "teleop/engine/remote_link.h"

namespace teleop {

ParamTable run_param_table() {
  return {
      string_param("name", "unnamed", {}, "scenario name shown in the GUI and reports"),
      string_param("description", "", {}, "one-paragraph description"),
      scalar_param("duration", "s", 30.0, 0.001, 86400.0, "simulated duration of a run"),
      int_param("rate_hz", "Hz", 1000, 100, 10000, "control rate of the fixed-step clock"),
      int_param("seed", "", 1, 0, 9007199254740991LL, "seed of every random stream in the run"),
  };
}

ParamTable safety_param_table() { return SafetySupervisor::param_table(); }

ParamTable metrics_param_table() {
  return {
      scalar_param("human_mean_N", "N", -7.25, -1e3, 1e3,
                   "mean board-normal force of the freehand reference (paper: -7.25 N)"),
      scalar_param("human_peak_N", "N", -12.16, -1e3, 1e3,
                   "peak board-normal force of the freehand reference (paper: -12.16 N)"),
      string_param("axis", "z", {"x", "y", "z"},
                   "end-effector axis normal to the board, for MD and delta-f"),
  };
}

namespace {

ScenarioSection plugin(const char* name, PluginSection Scenario::*member, BlockKind kind,
                       const char* default_id) {
  ScenarioSection s{name};
  s.plugin = member;
  s.kind = kind;
  s.default_plugin = default_id;
  return s;
}

ScenarioSection fixed(const char* name, ParamValues Scenario::*member, ParamTable (*table)(),
                      void (*check)(const ParamValues&, int), const char* summary) {
  ScenarioSection s{name};
  s.values = member;
  s.table = table;
  s.check = check;
  s.summary = summary;
  return s;
}

const ScenarioSection kSections[] = {
    plugin("device", &Scenario::device, BlockKind::kDevice, "replay"),
    fixed(
        "mapping", &Scenario::mapping, &StylusMapping::param_table,
        [](const ParamValues& v, int) { StylusMapping::configure(v); },
        "1:1 stylus -> end-effector mapping."),
    fixed("filter", &Scenario::filter, &TremorFilter::param_table, nullptr,
          "Moving-average tremor filter (position and Markley orientation)."),
    plugin("controller", &Scenario::controller, BlockKind::kController, "admittance"),
    plugin("feedback", &Scenario::feedback, BlockKind::kFeedback, "virtual_spring_damper"),
    plugin("remote", &Scenario::remote, BlockKind::kRemote, "ideal_point"),
    fixed(
        "contact", &Scenario::contact, &ContactClassifier::param_table,
        [](const ParamValues& v, int hz) { ContactClassifier::configure(v, hz); },
        "Contact-state classification."),
    fixed(
        "safety", &Scenario::safety, &safety_param_table,
        [](const ParamValues& v, int hz) { SafetySupervisor::configure(v, hz); },
        "Safety supervisor limits (docs/safety.md)."),
    fixed(
        "faults", &Scenario::faults, &faults_param_table,
        [](const ParamValues& v, int hz) { FaultPlan::configure(v, hz); },
        "Fault injection for tests (docs/safety.md); every fault is off by default."),
    fixed("metrics", &Scenario::metrics, &metrics_param_table, nullptr,
          "Reference figures for MD and delta-f_max."),
    fixed("transport", &Scenario::transport, &transport_param_table, nullptr,
          "Master <-> remote link: transport, channel emulation, link supervision, DDS "
          "(docs/network.md)."),
    fixed("passivity", &Scenario::passivity, &Passivity::param_table, nullptr,
          "Time-domain passivity on the feedback path: Ryu-Hannaford PO/PC or the "
          "energy-exchange TDPA (docs/network.md)."),
    fixed(
        "teleop", &Scenario::teleop, &TeleopModes::param_table,
        [](const ParamValues& v, int hz) { TeleopModes::configure(v, hz); },
        "Operator modes: motion scale, translation/rotation locks, feedback scale, "
        "alignment gate; neutral by default, changeable at run time in the GUI "
        "(docs/gui.md)."),
};

}  // namespace

std::span<const ScenarioSection> scenario_sections() { return kSections; }

std::vector<std::string> scenario_top_level_keys() {
  std::vector<std::string> keys;
  for (const ParamSpec& s : run_param_table()) keys.push_back(s.name);
  for (const ScenarioSection& s : kSections) keys.emplace_back(s.name);
  return keys;
}

}  // namespace teleop
