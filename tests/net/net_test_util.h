#pragma once
// Helpers of the link tests: a clutched scripted device and run-to-the-end helpers.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "builtin_registry.h"
#include "press_rig.h"
#include "teleop/engine/session.h"

namespace teleop::test {

/// Clutch state as a function of time.
using ClutchScript = std::function<bool(double t)>;

/// builtin_registry() plus a device "clutched": stylus from `script`, engaged from `clutch`.
BlockRegistry clutched_registry(StylusScript script, ClutchScript clutch);

/// Records of one run plus the session's events.
struct NetRun {
  std::vector<TickRecord> records;
  std::vector<SessionEventRecord> events;
  Outcome outcome = Outcome::kRunning;
  LinkStats stats;
};

/// Loads `yaml` with `sets` and runs it to the end.
NetRun run_yaml(const std::string& yaml, const BlockRegistry& reg,
                const std::vector<std::string>& sets = {});

/// Ticks `s` 200 times (warm-up), then to its end under an AllocGuard: the allocations counted.
std::size_t allocations_after_warm_up(Session& s);

/// Ticks of the events of `kind`.
std::vector<std::int64_t> event_ticks(const NetRun& r, std::uint32_t kind);

/// A scenario pressing the ideal wall: 0.5 s still, 3 s ramp down to 40 mm, then hold.
extern const std::string kPressYaml;
/// The press profile of kPressYaml, in device coordinates.
Vec3 press_profile(double t);

}  // namespace teleop::test
