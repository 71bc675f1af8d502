#include "teleop/engine/retune.h"

#include <algorithm>
#include <set>

#include "create_block.h"
#include "teleop/engine/scenario_sections.h"

namespace teleop {

namespace {

// Keys of `a` and `b` whose values differ (one missing counts), prefixed with `prefix`.
void diff_values(const std::string& prefix, const ParamValues& a, const ParamValues& b,
                 std::vector<std::string>& out) {
  std::set<std::string> keys;
  for (const auto& [k, v] : a.all()) keys.insert(k);
  for (const auto& [k, v] : b.all()) keys.insert(k);
  for (const std::string& k : keys) {
    if (!a.contains(k) || !b.contains(k) || !(a.get(k) == b.get(k))) out.push_back(prefix + k);
  }
}

// True when `key` ("controller.stiffness") is a live parameter of the plugin of its section.
bool is_live(const std::string& key, const Scenario& sc, const BlockRegistry& registry) {
  for (const ScenarioSection& sec : scenario_sections()) {
    if (sec.plugin == nullptr) continue;
    if (sec.kind != BlockKind::kController && sec.kind != BlockKind::kFeedback) continue;
    const std::string prefix = std::string(sec.name) + ".";
    if (key.rfind(prefix, 0) != 0) continue;
    const BlockRegistry::Entry* e = registry.find(sec.kind, (sc.*sec.plugin).plugin);
    const ParamSpec* spec = e ? find_spec(e->info.params, key.substr(prefix.size())) : nullptr;
    return spec != nullptr && spec->live;
  }
  return false;
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// "600", "[600, 600, 600]", "keep": a value as the event's text shows it.
std::string value_text(const ParamValue& v) {
  if (v.numbers.empty()) return v.text;
  std::string out;
  for (double x : v.numbers) out += (out.empty() ? "" : ", ") + format_double(x);
  return v.numbers.size() > 1 ? "[" + out + "]" : out;
}

// The value of `key` ("controller.stiffness") in `sc`, as text.
std::string value_text(const Scenario& sc, const std::string& key) {
  const bool controller = starts_with(key, "controller.");
  const ParamValues& values = controller ? sc.controller.values : sc.feedback.values;
  const std::string name = key.substr(key.find('.') + 1);
  return values.contains(name) ? value_text(values.get(name)) : "?";
}

}  // namespace

std::vector<std::string> changed_keys(const Scenario& a, const Scenario& b) {
  std::vector<std::string> out;
  if (a.name != b.name) out.push_back("name");
  if (a.description != b.description) out.push_back("description");
  if (a.duration != b.duration) out.push_back("duration");
  if (a.rate_hz != b.rate_hz) out.push_back("rate_hz");
  if (a.seed != b.seed) out.push_back("seed");
  if (a.source_file != b.source_file || a.base_dir != b.base_dir) out.push_back("source file");
  for (const ScenarioSection& sec : scenario_sections()) {
    const std::string prefix = std::string(sec.name) + ".";
    if (sec.plugin != nullptr) {
      const PluginSection& pa = a.*sec.plugin;
      const PluginSection& pb = b.*sec.plugin;
      if (pa.plugin != pb.plugin) {
        out.push_back(prefix + "plugin");
      } else {
        diff_values(prefix, pa.values, pb.values, out);
      }
    } else if (sec.values != nullptr && sec.values != &Scenario::teleop) {
      diff_values(prefix, a.*sec.values, b.*sec.values, out);
    }
  }
  return out;
}

Retune prepare_retune(const Scenario& running, const Scenario& edited,
                      const BlockRegistry& registry, const std::string& resource_dir) {
  Retune r;
  r.changed = changed_keys(running, edited);
  for (const std::string& key : r.changed) {
    if (!is_live(key, running, registry)) {
      r.reason = "key '" + key + "' is not live";
      return r;
    }
  }
  const bool controller = std::any_of(r.changed.begin(), r.changed.end(),
                                      [](const auto& k) { return starts_with(k, "controller."); });
  if (controller && running.transport.text("plugin") != "local") {
    r.reason = "the controller runs in the remote process (transport '" +
               running.transport.text("plugin") + "')";
    return r;
  }
  const BlockContext ctx = detail::block_context(edited, resource_dir);
  for (const std::string& key : r.changed) {
    if (!r.controller && starts_with(key, "controller.")) {
      r.controller = detail::create_block<ControllerFactoryFn>(
          edited, registry, BlockKind::kController, edited.controller, ctx);
    } else if (!r.feedback && starts_with(key, "feedback.")) {
      r.feedback = detail::create_block<FeedbackFactoryFn>(edited, registry, BlockKind::kFeedback,
                                                           edited.feedback, ctx);
    }
    r.summary += (r.summary.empty() ? "" : "; ") + key + " = " + value_text(edited, key);
  }
  // A plugin that marks keys live without implementing take_state (RetunableBlock) refuses
  // even its own state: rebuild instead of sending the loop a change it cannot take.
  if ((r.controller && !r.controller->take_state(*r.controller)) ||
      (r.feedback && !r.feedback->take_state(*r.feedback))) {
    r.reason = "the plugin cannot take new parameters while running";
    r.controller.reset();
    r.feedback.reset();
    return r;
  }
  r.live = !r.changed.empty();
  r.scenario = edited;
  return r;
}

}  // namespace teleop
