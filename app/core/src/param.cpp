#include "teleop/core/param.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace teleop {

bool operator==(const ParamValue& a, const ParamValue& b) {
  return a.type == b.type && a.numbers == b.numbers && a.text == b.text;
}

int ParamSpec::element_count() const noexcept {
  switch (type) {
    case ParamType::kScalar:
    case ParamType::kInt:
    case ParamType::kBool:
      return 1;
    case ParamType::kVec3:
      return 3;
    case ParamType::kMat3:
      return 9;
    case ParamType::kString:
    case ParamType::kPath:
      return 0;
  }
  return 0;
}

ParamValues ParamValues::defaults(const ParamTable& table) {
  ParamValues v;
  for (const ParamSpec& s : table) {
    ParamValue pv;
    pv.type = s.type;
    pv.numbers = s.default_numbers;
    pv.text = s.default_text;
    v.set(s.name, std::move(pv));
  }
  return v;
}

const ParamValue& ParamValues::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw ConfigError("parameter '" + name + "' is not set");
  return it->second;
}

namespace {
const ParamValue& typed(const ParamValues& v, const std::string& name, int count) {
  const ParamValue& pv = v.get(name);
  if (static_cast<int>(pv.numbers.size()) != count) {
    throw ConfigError("parameter '" + name + "' does not hold " + std::to_string(count) +
                      " number(s)");
  }
  return pv;
}
}  // namespace

double ParamValues::scalar(const std::string& name) const {
  return typed(*this, name, 1).numbers[0];
}

long long ParamValues::integer(const std::string& name) const {
  return static_cast<long long>(std::llround(typed(*this, name, 1).numbers[0]));
}

bool ParamValues::flag(const std::string& name) const {
  return typed(*this, name, 1).numbers[0] != 0.0;
}

Vec3 ParamValues::vec3(const std::string& name) const {
  const auto& n = typed(*this, name, 3).numbers;
  return {n[0], n[1], n[2]};
}

Mat3 ParamValues::mat3(const std::string& name) const {
  const auto& n = typed(*this, name, 9).numbers;
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = n[static_cast<size_t>(3 * r + c)];
  return m;
}

const std::string& ParamValues::text(const std::string& name) const { return get(name).text; }

void ParamValues::set_scalar(const std::string& name, double v) {
  ParamValue pv;
  pv.type = ParamType::kScalar;
  pv.numbers = {v};
  set(name, std::move(pv));
}

void ParamValues::set_vec3(const std::string& name, const Vec3& v) {
  ParamValue pv;
  pv.type = ParamType::kVec3;
  pv.numbers = {v.x(), v.y(), v.z()};
  set(name, std::move(pv));
}

void ParamValues::set_text(const std::string& name, const std::string& v, ParamType t) {
  ParamValue pv;
  pv.type = t;
  pv.text = v;
  set(name, std::move(pv));
}

void ParamValues::set_flag(const std::string& name, bool v) {
  ParamValue pv;
  pv.type = ParamType::kBool;
  pv.numbers = {v ? 1.0 : 0.0};
  set(name, std::move(pv));
}

namespace {
std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

std::string check_value(const ParamSpec& spec, const ParamValue& v) {
  const int n = spec.element_count();
  if (n == 0) {
    if (!spec.choices.empty() &&
        std::find(spec.choices.begin(), spec.choices.end(), v.text) == spec.choices.end()) {
      std::string list;
      for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
      std::string msg = "expected one of: " + list + " (got '" + v.text + "')";
      const std::string near = closest_match(v.text, spec.choices);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      return msg;
    }
    if (spec.type == ParamType::kPath && v.text.empty()) return "expected a file path";
    return "";
  }
  if (static_cast<int>(v.numbers.size()) != n) {
    return "expected " + std::string(to_string(spec.type)) +
           (n == 1 ? "" : " (" + std::to_string(n) + " numbers)") + ", got " +
           std::to_string(v.numbers.size()) + " number(s)";
  }
  for (double x : v.numbers) {
    if (!std::isfinite(x)) return "expected a finite number";
    if (spec.type == ParamType::kBool) continue;
    if (x < spec.min || x > spec.max) {
      return "value " + fmt(x) + " is outside the range [" + fmt(spec.min) + ", " + fmt(spec.max) +
             "]" + (spec.unit.empty() ? "" : " " + spec.unit);
    }
    if (spec.type == ParamType::kInt && x != std::round(x)) return "expected an integer";
  }
  return "";
}

ParamValues resolve_params(const std::string& block, const ParamTable& table,
                           const ParamValues& values) {
  std::vector<std::string> names;
  for (const ParamSpec& s : table) names.push_back(s.name);
  ParamValues out = ParamValues::defaults(table);
  for (const auto& [name, value] : values.all()) {
    const ParamSpec* spec = find_spec(table, name);
    if (spec == nullptr) {
      std::string msg = block + ": unknown parameter '" + name + "'";
      const std::string near = closest_match(name, names);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      throw ConfigError(msg);
    }
    const std::string why = check_value(*spec, value);
    if (!why.empty()) throw ConfigError(block + ": parameter '" + name + "': " + why);
    ParamValue v = value;
    v.type = spec->type;
    out.set(name, std::move(v));
  }
  return out;
}

const ParamSpec* find_spec(const ParamTable& table, const std::string& name) {
  for (const ParamSpec& s : table)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {
size_t levenshtein(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = levenshtein(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

ParamSpec scalar_param(std::string name, std::string unit, double def, double min, double max,
                       std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kScalar;
  s.unit = std::move(unit);
  s.default_numbers = {def};
  s.min = min;
  s.max = max;
  s.description = std::move(description);
  return s;
}

ParamSpec int_param(std::string name, std::string unit, long long def, long long min, long long max,
                    std::string description) {
  ParamSpec s =
      scalar_param(std::move(name), std::move(unit), static_cast<double>(def),
                   static_cast<double>(min), static_cast<double>(max), std::move(description));
  s.type = ParamType::kInt;
  return s;
}

ParamSpec bool_param(std::string name, bool def, std::string description) {
  ParamSpec s =
      scalar_param(std::move(name), "", def ? 1.0 : 0.0, 0.0, 1.0, std::move(description));
  s.type = ParamType::kBool;
  return s;
}

ParamSpec vec3_param(std::string name, std::string unit, Vec3 def, double min, double max,
                     std::string description) {
  ParamSpec s =
      scalar_param(std::move(name), std::move(unit), 0.0, min, max, std::move(description));
  s.type = ParamType::kVec3;
  s.default_numbers = {def.x(), def.y(), def.z()};
  return s;
}

ParamSpec mat3_param(std::string name, std::string unit, const Mat3& def, double min, double max,
                     std::string description) {
  ParamSpec s =
      scalar_param(std::move(name), std::move(unit), 0.0, min, max, std::move(description));
  s.type = ParamType::kMat3;
  s.default_numbers.clear();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.default_numbers.push_back(def(r, c));
  return s;
}

ParamSpec string_param(std::string name, std::string def, std::vector<std::string> choices,
                       std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kString;
  s.default_text = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  return s;
}

ParamSpec path_param(std::string name, std::string def, std::string description) {
  ParamSpec s = string_param(std::move(name), std::move(def), {}, std::move(description));
  s.type = ParamType::kPath;
  return s;
}

}  // namespace teleop
