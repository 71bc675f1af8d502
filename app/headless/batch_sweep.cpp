#include "batch_sweep.h"

#include <set>

namespace teleop::app {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

SweepList parse_sweep_list(const std::string& text) {
  const auto eq = text.find('=');
  const std::string where = "--sweep '" + text + "'";
  if (eq == std::string::npos) throw SweepError(where + ": expected KEY=V1,V2,...");
  SweepList out;
  out.key = trim(text.substr(0, eq));
  if (out.key.empty()) throw SweepError(where + ": empty key");
  std::string cell;
  int depth = 0;
  char quote = 0;
  auto flush = [&] {
    const std::string v = trim(cell);
    if (v.empty()) throw SweepError(where + ": empty value for key '" + out.key + "'");
    out.values.push_back(v);
    cell.clear();
  };
  for (size_t i = eq + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      if (--depth < 0) throw SweepError(where + ": unbalanced '" + std::string(1, c) + "'");
    } else if (c == ',' && depth == 0) {
      flush();
      continue;
    }
    cell += c;
  }
  if (quote) throw SweepError(where + ": unterminated quote");
  if (depth != 0) throw SweepError(where + ": unbalanced brackets");
  flush();
  return out;
}

std::vector<std::string> Sweep::overrides(int p) const {
  std::vector<std::string> out;
  if (!active()) return out;
  for (size_t j = 0; j < keys.size(); ++j) out.push_back(keys[j] + "=" + points[p][j]);
  return out;
}

std::string Sweep::describe(int p) const {
  std::string s;
  for (const std::string& o : overrides(p)) s += (s.empty() ? "" : " ") + o;
  return s;
}

Sweep make_sweep(const std::vector<SweepList>& lists, bool zip) {
  Sweep s;
  s.zip = zip;
  std::set<std::string> seen;
  for (const SweepList& l : lists) {
    if (l.key == "seed") {
      throw SweepError(
          "--sweep seed: trial k of every point runs with seed BASE + k; use "
          "--trials and --seed BASE");
    }
    if (!seen.insert(l.key).second) throw SweepError("--sweep " + l.key + ": key given twice");
    s.keys.push_back(l.key);
  }
  if (lists.empty()) return s;
  if (zip) {
    for (const SweepList& l : lists) {
      if (l.values.size() != lists.front().values.size()) {
        throw SweepError("--sweep-zip: --sweep " + l.key + " has " +
                         std::to_string(l.values.size()) + " values but --sweep " +
                         lists.front().key + " has " + std::to_string(lists.front().values.size()));
      }
    }
    for (size_t i = 0; i < lists.front().values.size(); ++i) {
      std::vector<std::string> point;
      for (const SweepList& l : lists) point.push_back(l.values[i]);
      s.points.push_back(point);
    }
    return s;
  }
  s.points = {{}};
  for (const SweepList& l : lists) {  // the last list varies fastest
    std::vector<std::vector<std::string>> next;
    for (const auto& point : s.points) {
      for (const std::string& v : l.values) {
        next.push_back(point);
        next.back().push_back(v);
      }
    }
    s.points = std::move(next);
  }
  return s;
}

std::string point_folder(const Sweep& sweep, int p) {
  return sweep.active() ? "points/point-" + std::to_string(p) : std::string();
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string o = "\"";
  for (const char c : text) {
    if (c == '"') o += '"';
    o += c;
  }
  return o + "\"";
}

}  // namespace teleop::app
