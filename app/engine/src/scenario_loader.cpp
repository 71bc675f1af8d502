// Loads and validates scenario YAML against the parameter tables of the blocks it names.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "teleop/engine/remote_link.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/scenario_sections.h"

namespace fs = std::filesystem;

namespace teleop {

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             std::string message)
    : std::runtime_error([&] {
        std::string where = file;
        if (line > 0) where += ":" + std::to_string(line) + ":" + std::to_string(column);
        return where + ": " + (key.empty() ? "" : "key '" + key + "': ") + message;
      }()),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

namespace {

// Child of a map without inserting it (operator[] on a non-const node would).
YAML::Node child(const YAML::Node& map, const char* key) {
  if (!map || !map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& cmap = map;
  return cmap[key];
}

// Keys set with --set, so their errors point at the command line instead of the file.
struct Source {
  std::string file;
  std::set<std::string> overridden;
};

[[noreturn]] void fail(const Source& src, const YAML::Node& node, const std::string& key,
                       const std::string& msg) {
  if (src.overridden.count(key)) throw ScenarioError("--set " + key, 0, 0, "", msg);
  const YAML::Mark m = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  const int line = m.line >= 0 ? m.line + 1 : 0;
  throw ScenarioError(src.file, line, m.column >= 0 ? m.column + 1 : 0, key, msg);
}

bool parse_number(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s == ".inf" || s == ".nan" || s == "-.inf") return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && ptr == e;
}

std::string node_kind(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsNull()) return "nothing";
  return "'" + n.Scalar() + "'";
}

ParamValue parse_value(const Source& src, const ParamSpec& spec, const YAML::Node& n,
                       const std::string& key, const std::string& base_dir) {
  ParamValue v;
  v.type = spec.type;
  const auto expect = [&](const std::string& what) {
    fail(src, n, key, "expected " + what + ", got " + node_kind(n));
  };
  switch (spec.type) {
    case ParamType::kString:
    case ParamType::kPath:
      if (!n.IsScalar()) expect("text");
      v.text = n.Scalar();
      if (spec.type == ParamType::kPath && !v.text.empty()) {
        fs::path p(v.text);
        if (p.is_relative()) p = fs::path(base_dir) / p;
        v.text = p.lexically_normal().string();
      }
      break;
    case ParamType::kBool: {
      bool b = false;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) expect("true or false");
      v.numbers = {b ? 1.0 : 0.0};
      break;
    }
    case ParamType::kScalar:
    case ParamType::kInt: {
      double x = 0;
      if (!parse_number(n, x)) expect(spec.type == ParamType::kInt ? "an integer" : "a number");
      v.numbers = {x};
      break;
    }
    case ParamType::kVec3: {
      double x = 0;
      if (parse_number(n, x)) {  // a scalar means the same value on every axis
        v.numbers = {x, x, x};
        break;
      }
      if (!n.IsSequence() || n.size() != 3) expect("a list of 3 numbers [x, y, z]");
      for (const auto& e : n) {
        if (!parse_number(e, x)) fail(src, e, key, "expected a number, got " + node_kind(e));
        v.numbers.push_back(x);
      }
      break;
    }
    case ParamType::kMat3: {
      if (!n.IsSequence() || n.size() != 3) expect("3 rows of 3 numbers");
      for (const auto& row : n) {
        if (!row.IsSequence() || row.size() != 3)
          fail(src, row, key, "expected a row of 3 numbers");
        for (const auto& e : row) {
          double x = 0;
          if (!parse_number(e, x)) fail(src, e, key, "expected a number, got " + node_kind(e));
          v.numbers.push_back(x);
        }
      }
      break;
    }
  }
  const std::string problem = check_value(spec, v);
  if (!problem.empty()) fail(src, n, key, problem);
  return v;
}

std::vector<std::string> names_at(const ParamTable& table, const std::string& prefix) {
  std::set<std::string> out;
  for (const auto& s : table) {
    if (s.name.rfind(prefix, 0) != 0) continue;
    const std::string rest = s.name.substr(prefix.size());
    out.insert(rest.substr(0, rest.find('.')));
  }
  return {out.begin(), out.end()};
}

// Walks a section map, matching (possibly nested) keys to the table's dotted names.
void read_section(const Source& src, const YAML::Node& map, const ParamTable& table,
                  const std::string& section, const std::string& prefix, ParamValues& values,
                  const std::string& base_dir, const std::set<std::string>& reserved) {
  for (const auto& kv : map) {
    const std::string k = kv.first.Scalar();
    if (prefix.empty() && reserved.count(k)) continue;
    const std::string name = prefix + k;
    const std::string key = section.empty() ? name : section + "." + name;
    if (const ParamSpec* spec = find_spec(table, name)) {
      values.set(name, parse_value(src, *spec, kv.second, key, base_dir));
      continue;
    }
    const auto here = names_at(table, prefix);
    if (kv.second.IsMap() && std::find(here.begin(), here.end(), k) != here.end()) {
      read_section(src, kv.second, table, section, name + ".", values, base_dir, reserved);
      continue;
    }
    std::string msg = "unknown key";
    std::vector<std::string> candidates = here;
    if (prefix.empty()) candidates.insert(candidates.end(), reserved.begin(), reserved.end());
    const std::string near = closest_match(k, candidates);
    if (!near.empty())
      msg += "; did you mean '" + near + "'?";
    else if (!here.empty()) {
      std::string list;
      for (const auto& h : here) list += (list.empty() ? "" : ", ") + h;
      msg += " (known: " + list + ")";
    }
    fail(src, kv.first, key, msg);
  }
}

ParamValues read_fixed(const Source& src, const YAML::Node& root, const char* section,
                       const ParamTable& table, const std::string& base_dir) {
  ParamValues v = ParamValues::defaults(table);
  const YAML::Node n = child(root, section);
  if (!n.IsDefined() || n.IsNull()) return v;
  if (!n.IsMap()) fail(src, n, section, "expected a map of parameters, got " + node_kind(n));
  read_section(src, n, table, section, "", v, base_dir, {});
  return v;
}

PluginSection read_plugin(const Source& src, const YAML::Node& root, const char* section,
                          BlockKind kind, const BlockRegistry& reg, const std::string& base_dir,
                          const char* default_id) {
  PluginSection out;
  const YAML::Node n = child(root, section);
  const bool present = n.IsDefined() && !n.IsNull();
  if (present && !n.IsMap())
    fail(src, n, section, "expected a map with a 'plugin' key, got " + node_kind(n));
  const YAML::Node id = present ? child(n, "plugin") : YAML::Node(YAML::NodeType::Undefined);
  const bool has_id = id.IsDefined() && !id.IsNull();
  if (has_id && !id.IsScalar())
    fail(src, id, std::string(section) + ".plugin", "expected a plugin id");
  out.plugin = has_id ? id.Scalar() : default_id;
  const BlockRegistry::Entry* e = reg.find(kind, out.plugin);
  if (!e) {
    const auto known = reg.ids(kind);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    std::string msg = "unknown " + std::string(to_string(kind)) + " plugin '" + out.plugin + "'";
    const std::string near = closest_match(out.plugin, known);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    msg += " (available: " + (list.empty() ? std::string("none") : list) + ")";
    fail(src, has_id ? id : n, std::string(section) + ".plugin", msg);
  }
  out.values = ParamValues::defaults(e->info.params);
  if (present) read_section(src, n, e->info.params, section, "", out.values, base_dir, {"plugin"});
  return out;
}

void apply_override(YAML::Node root, const std::string& assignment, Source& src) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError("--set " + assignment, 0, 0, "", "expected key.path=value");
  }
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& ex) {
    throw ScenarioError("--set " + key, 0, 0, "", "value is not valid YAML: " + ex.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  YAML::Node cur = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!cur[parts[i]] || !cur[parts[i]].IsMap()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[parts[i]];
    cur.reset(next);
  }
  cur[parts.back()] = value;
  src.overridden.insert(key);
}

Scenario build(const YAML::Node& root, Source& src, const std::string& base_dir,
               const BlockRegistry& reg) {
  if (!root.IsMap()) fail(src, root, "", "expected a map of scenario sections");
  const std::vector<std::string> kSections = scenario_top_level_keys();
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(kSections.begin(), kSections.end(), k) == kSections.end()) {
      std::string msg = "unknown section";
      const std::string near = closest_match(k, kSections);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      fail(src, kv.first, k, msg);
    }
  }
  Scenario s;
  s.source_file = src.file;
  s.base_dir = base_dir;
  ParamValues run = ParamValues::defaults(run_param_table());
  YAML::Node top(YAML::NodeType::Map);
  for (const ParamSpec& spec : run_param_table()) {
    const char* k = spec.name.c_str();
    if (child(root, k).IsDefined()) top[k] = child(root, k);
  }
  read_section(src, top, run_param_table(), "", "", run, base_dir, {});
  s.name = run.text("name");
  s.description = run.text("description");
  s.duration = run.scalar("duration");
  s.rate_hz = static_cast<int>(run.integer("rate_hz"));
  s.seed = static_cast<std::uint64_t>(run.integer("seed"));

  // Plugin sections first, then the fixed ones, each in file order.
  for (const ScenarioSection& sec : scenario_sections()) {
    if (sec.plugin != nullptr)
      s.*sec.plugin = read_plugin(src, root, sec.name, sec.kind, reg, base_dir, sec.default_plugin);
  }
  for (const ScenarioSection& sec : scenario_sections()) {
    if (sec.values != nullptr)
      s.*sec.values = read_fixed(src, root, sec.name, sec.table(), base_dir);
  }
  if (const auto ids = reg.ids(BlockKind::kTransport);
      std::find(ids.begin(), ids.end(), s.transport.text("plugin")) == ids.end()) {
    std::string list;
    for (const auto& id : ids) list += (list.empty() ? "" : ", ") + id;
    fail(src, child(child(root, "transport"), "plugin"), "transport.plugin",
         "unknown transport '" + s.transport.text("plugin") + "' (available here: " + list + ")");
  }
  try {
    for (const ScenarioSection& sec : scenario_sections()) {
      if (sec.check != nullptr) sec.check(s.*sec.values, s.rate_hz);
    }
  } catch (const ConfigError& e) {
    throw ScenarioError(src.file, 0, 0, "", e.what());
  }
  return s;
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const std::string& base_dir, const std::vector<std::string>& overrides,
                            const BlockRegistry& registry) {
  Source src{display_name, {}};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(display_name, e.mark.line + 1, e.mark.column + 1, "",
                        "YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) apply_override(root, o, src);
  return build(root, src, base_dir, registry);
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const BlockRegistry& registry) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  const fs::path abs = fs::absolute(path).lexically_normal();
  return load_scenario_text(ss.str(), abs.string(), abs.parent_path().string(), overrides,
                            registry);
}

}  // namespace teleop
