#include "batch_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "teleop/engine/run_writer.h"

namespace teleop::app {

namespace {

std::string num(double x) {
  const std::string s = format_number(x);
  return s.empty() ? "null" : s;
}

std::string stats_json(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::string n = std::to_string(v.size());
  if (v.empty()) {
    return "{\"median\": null, \"q1\": null, \"q3\": null, \"iqr\": null, \"min\": null, "
           "\"max\": null, \"n\": 0}";
  }
  const double q1 = quantile_sorted(v, 0.25), q3 = quantile_sorted(v, 0.75);
  return "{\"median\": " + num(quantile_sorted(v, 0.5)) + ", \"q1\": " + num(q1) +
         ", \"q3\": " + num(q3) + ", \"iqr\": " + num(q3 - q1) + ", \"min\": " + num(v.front()) +
         ", \"max\": " + num(v.back()) + ", \"n\": " + n + "}";
}

std::vector<double> values_of(const std::vector<const TrialResult*>& rs, const std::string& key,
                              bool success_only) {
  std::vector<double> v;
  for (const TrialResult* r : rs) {
    if (success_only && r->outcome != "success") continue;
    for (const auto& [k, x] : r->metrics) {
      if (k == key && x && std::isfinite(*x)) v.push_back(*x);
    }
  }
  return v;
}

std::string scenario_json(const std::vector<const TrialResult*>& rs,
                          const std::vector<std::string>& columns) {
  const std::string i3(6, ' '), i4(8, ' ');
  std::string s = "{\n" + i3 + "\"trials\": " + std::to_string(rs.size()) + ",\n";
  s += i3 + "\"outcomes\": {";
  int successes = 0;
  for (size_t i = 0; i < summary_outcomes().size(); ++i) {
    const std::string& o = summary_outcomes()[i];
    const auto k = std::count_if(rs.begin(), rs.end(), [&](auto* r) { return r->outcome == o; });
    if (o == "success") successes = static_cast<int>(k);
    s += (i ? ", " : "") + json_quote(o) + ": " + std::to_string(k);
  }
  s += "},\n";
  std::string first = "null";
  for (size_t i = 0; i < rs.size(); ++i) {
    if (rs[i]->outcome == "success") {
      first = std::to_string(i + 1);
      break;
    }
  }
  const double n = static_cast<double>(rs.size());
  s += i3 + "\"attempts\": {\"to_first_success\": " + first +
       ", \"mean_per_success\": " + (successes ? num(n / successes) : "null") +
       ", \"success_rate\": " + (rs.empty() ? "null" : num(successes / n)) + "},\n";
  s += i3 + "\"metrics\": {";
  for (size_t i = 0; i < columns.size(); ++i) {
    s += (i ? ",\n" : "\n") + i4 + json_quote(columns[i]) + ": " +
         stats_json(values_of(rs, columns[i], false));
  }
  s += columns.empty() ? "},\n" : "\n" + i3 + "},\n";
  s += i3 + "\"success_only\": {";
  const char* keys[] = {"md_N", "delta_fmax_N"};
  for (size_t i = 0; i < 2; ++i) {
    std::vector<double> v = values_of(rs, keys[i], true);
    std::sort(v.begin(), v.end());
    s += (i ? ", " : "") + json_quote(keys[i]) +
         ": {\"median\": " + (v.empty() ? "null" : num(quantile_sorted(v, 0.5))) +
         ", \"n\": " + std::to_string(v.size()) + "}";
  }
  s += "},\n" + i3 + "\"errors\": [";
  bool any = false;
  for (const TrialResult* r : rs) {
    if (r->outcome != "error") continue;
    s += (any ? ",\n" : "\n") + i4 + "{\"seed\": " + std::to_string(r->seed) +
         ", \"message\": " + json_quote(r->error) + "}";
    any = true;
  }
  s += any ? "\n" + i3 + "]\n" : "]\n";
  return s + "    }";
}

}  // namespace

double quantile_sorted(const std::vector<double>& v, double p) {
  if (v.empty()) return std::nan("");
  const double h = static_cast<double>(v.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

const std::vector<std::string>& summary_outcomes() {
  static const std::vector<std::string> o = {"success", "safety_stop", "chalk_broken",
                                             "interrupted", "error"};
  return o;
}

std::string json_quote(const std::string& s) { return teleop::json_quote(s, true); }

std::string scenarios_json(const std::vector<std::string>& scenarios,
                           const std::vector<TrialResult>& results) {
  const auto columns = metric_columns(results);
  std::string s = "{";
  for (size_t i = 0; i < scenarios.size(); ++i) {
    std::vector<const TrialResult*> rs;
    for (const auto& r : results) {
      if (r.scenario == scenarios[i]) rs.push_back(&r);
    }
    s += (i ? ",\n" : "\n") + std::string(4, ' ') + json_quote(scenarios[i]) + ": " +
         scenario_json(rs, columns);
  }
  return s + "\n  }";
}

std::string claims_member_json(const std::vector<std::string>& claims) {
  if (claims.empty()) return {};
  std::string s = ",\n  \"claims\": [";
  for (size_t i = 0; i < claims.size(); ++i) s += (i ? ",\n    " : "\n    ") + claims[i];
  return s + "\n  ]";
}

std::string batch_header_json(const BatchInfo& info, const std::string& extra) {
  std::string s = "{\"scenarios\": [";
  for (size_t i = 0; i < info.scenarios.size(); ++i) {
    s += (i ? ", " : "") + json_quote(info.scenarios[i]);
  }
  return s + "], \"trials\": " + std::to_string(info.trials) +
         ", \"base_seed\": " + std::to_string(info.base_seed) +
         ", \"shard\": " + (info.shard ? json_quote(*info.shard) : "null") +
         ", \"version\": " + json_quote(info.version) + extra + "}";
}

std::string summary_json(const BatchInfo& info, const std::vector<TrialResult>& results,
                         const std::vector<std::string>& claims) {
  return "{\n  \"batch\": " + batch_header_json(info, "") +
         ",\n  \"scenarios\": " + scenarios_json(info.scenarios, results) +
         claims_member_json(claims) + "\n}\n";
}

std::string sweep_summary_json(const BatchInfo& info, const Sweep& sweep,
                               const std::vector<TrialResult>& results,
                               const std::vector<std::vector<std::string>>& claims) {
  std::string keys;
  for (size_t j = 0; j < sweep.keys.size(); ++j)
    keys += (j ? ", " : "") + json_quote(sweep.keys[j]);
  std::string s =
      "{\n  \"batch\": " +
      batch_header_json(info, ", \"sweep\": {\"mode\": \"" +
                                  std::string(sweep.zip ? "zip" : "product") + "\", \"keys\": [" +
                                  keys + "], \"points\": " + std::to_string(sweep.point_count()) +
                                  "}") +
      ",\n  \"points\": [";
  for (int p = 0; p < sweep.point_count(); ++p) {
    std::vector<TrialResult> at;
    for (const auto& r : results) {
      if (r.point == p) at.push_back(r);
    }
    std::string values;
    for (size_t j = 0; j < sweep.keys.size(); ++j) {
      values += (j ? ", " : "") + json_quote(sweep.keys[j]) + ": " +
                json_quote(sweep.points[static_cast<size_t>(p)][j]);
    }
    s += std::string(p ? ",\n" : "\n") + "  {\"point\": " + std::to_string(p) +
         ", \"folder\": " + json_quote(point_folder(sweep, p)) + ", \"values\": {" + values +
         "},\n  \"scenarios\": " + scenarios_json(info.scenarios, at) +
         claims_member_json(p < static_cast<int>(claims.size()) ? claims[static_cast<size_t>(p)]
                                                                : std::vector<std::string>{}) +
         "}";
  }
  return s + "\n  ]\n}\n";
}

}  // namespace teleop::app
