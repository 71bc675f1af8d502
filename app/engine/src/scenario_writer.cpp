// Writes the fully resolved scenario (every parameter, defaults included) as YAML.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <sstream>

#include "teleop/engine/scenario.h"
#include "teleop/engine/scenario_sections.h"

namespace teleop {

std::string format_double(double x) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

namespace {

YAML::Node value_node(const ParamValue& v) {
  switch (v.type) {
    case ParamType::kString:
    case ParamType::kPath:
      return YAML::Node(v.text);
    case ParamType::kBool:
      return YAML::Node(v.numbers.at(0) != 0.0);
    case ParamType::kInt:
    case ParamType::kScalar:
      return YAML::Node(format_double(v.numbers.at(0)));
    case ParamType::kVec3: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (double x : v.numbers) seq.push_back(format_double(x));
      seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    }
    case ParamType::kMat3: {
      YAML::Node rows(YAML::NodeType::Sequence);
      for (int r = 0; r < 3; ++r) {
        YAML::Node row(YAML::NodeType::Sequence);
        for (int c = 0; c < 3; ++c)
          row.push_back(format_double(v.numbers.at(static_cast<size_t>(3 * r + c))));
        row.SetStyle(YAML::EmitterStyle::Flow);
        rows.push_back(row);
      }
      rows.SetStyle(YAML::EmitterStyle::Flow);
      return rows;
    }
  }
  return {};
}

YAML::Node section_node(const ParamValues& values, const std::string& plugin = "") {
  YAML::Node root(YAML::NodeType::Map);
  if (!plugin.empty()) root["plugin"] = plugin;
  for (const auto& [name, v] : values.all()) {
    // An unset path is the same as an absent key; written out it would read back as "no path".
    if (v.type == ParamType::kPath && v.text.empty()) continue;
    YAML::Node cur = root;
    size_t start = 0;
    for (size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', start)) {
      const std::string part = name.substr(start, dot - start);
      if (!cur[part]) cur[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[part];
      cur.reset(next);
      start = dot + 1;
    }
    cur[name.substr(start)] = value_node(v);
  }
  return root;
}

}  // namespace

std::string to_yaml(const ParamValue& v) {
  YAML::Emitter out;
  out << value_node(v);
  return out.c_str();
}

std::string to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::Comment("Resolved scenario: every parameter of the run, defaults included.");
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "duration" << YAML::Value << format_double(s.duration);
  out << YAML::Key << "rate_hz" << YAML::Value << s.rate_hz;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  for (const ScenarioSection& sec : scenario_sections()) {
    out << YAML::Key << sec.name << YAML::Value
        << (sec.plugin != nullptr ? section_node((s.*sec.plugin).values, (s.*sec.plugin).plugin)
                                  : section_node(s.*sec.values));
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace teleop
