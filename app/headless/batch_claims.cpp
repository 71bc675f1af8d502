#include "batch_claims.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "batch_summary.h"

namespace teleop::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Error at `node` naming `key`.
[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& what) {
  const YAML::Mark m = node.Mark();
  throw ClaimsError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                    ": key '" + key + "': " + what);
}

double number(const std::string& file, const YAML::Node& n, const std::string& key) {
  try {
    const double x = n.as<double>();
    if (std::isfinite(x)) return x;
  } catch (const YAML::Exception&) {
  }
  fail(file, n, key, "expected a number");
}

std::string text(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(file, n, key, "expected text");
  return n.as<std::string>();
}

/// Keys a mapping may hold; anything else is refused (a misspelt key must not be ignored).
void only_keys(const std::string& file, const YAML::Node& map, const std::string& where,
               const std::vector<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      fail(file, kv.first, where + k, "unknown key");
  }
}

const std::vector<std::string> kStats = {"median", "quantile", "spread", "fraction", "paired"};
const std::vector<std::string> kRelations = {"below", "above", "at_most", "at_least"};
const std::vector<std::string> kOps = {"at_least", "at_most", "above", "below", "between"};

ClaimQuantity quantity(const ClaimSet& set, const YAML::Node& n, const std::string& where) {
  const std::string& f = set.file;
  if (!n.IsMap()) fail(f, n, where, "expected {scenario, metric, stat, ...}");
  only_keys(f, n, where + ".",
            {"scenario", "metric", "stat", "q", "outcomes", "successful", "other", "relation"});
  auto scenario_of = [&](const YAML::Node& s, const std::string& key) {
    const std::string name = text(f, s, key);
    const auto it = set.scenarios.find(name);
    if (it == set.scenarios.end()) fail(f, s, key, "'" + name + "' is not in 'scenarios'");
    return it->second;
  };
  ClaimQuantity q;
  if (!n["scenario"]) fail(f, n, where + ".scenario", "missing");
  q.scenario = scenario_of(n["scenario"], where + ".scenario");
  if (n["stat"]) q.stat = text(f, n["stat"], where + ".stat");
  if (std::find(kStats.begin(), kStats.end(), q.stat) == kStats.end())
    fail(f, n["stat"], where + ".stat", "expected median, quantile, spread, fraction or paired");
  if (n["metric"]) q.metric = text(f, n["metric"], where + ".metric");
  if (q.metric.empty() && q.stat != "fraction")
    fail(f, n, where + ".metric", "missing (every statistic but fraction needs a metric)");
  if (const YAML::Node qn = n["q"]) {
    if (q.stat == "spread") {
      if (!qn.IsSequence() || qn.size() != 2) fail(f, qn, where + ".q", "expected [low, high]");
      q.q = number(f, qn[0], where + ".q");
      q.q_high = number(f, qn[1], where + ".q");
    } else {
      q.q = number(f, qn, where + ".q");
    }
    if (q.q < 0 || q.q > 1 || q.q_high < 0 || q.q_high > 1)
      fail(f, qn, where + ".q", "quantile levels lie in [0, 1]");
  }
  if (const YAML::Node o = n["outcomes"]) {
    if (!o.IsSequence()) fail(f, o, where + ".outcomes", "expected a list of outcomes");
    for (const auto& e : o) q.outcomes.push_back(text(f, e, where + ".outcomes"));
  }
  if (q.stat == "fraction" && q.outcomes.empty())
    fail(f, n, where + ".outcomes", "missing (fraction of which outcomes?)");
  if (const YAML::Node s = n["successful"]) q.successful_only = s.as<bool>();
  if (q.stat == "paired") {
    if (!n["other"]) fail(f, n, where + ".other", "missing (paired with which scenario?)");
    q.other = scenario_of(n["other"], where + ".other");
    if (n["relation"]) q.relation = text(f, n["relation"], where + ".relation");
    if (std::find(kRelations.begin(), kRelations.end(), q.relation) == kRelations.end())
      fail(f, n["relation"], where + ".relation", "expected below, above, at_most or at_least");
  }
  return q;
}

std::optional<double> metric_of(const TrialResult& r, const std::string& key) {
  for (const auto& [k, v] : r.metrics)
    if (k == key) return v;
  return std::nullopt;
}

bool holds(const std::string& relation, double a, double b) {
  if (relation == "below") return a < b;
  if (relation == "above") return a > b;
  if (relation == "at_most") return a <= b;
  return a >= b;  // at_least
}

/// The quantity's value and the number of trials it used.
std::pair<double, int> measure(const ClaimQuantity& q, const std::vector<TrialResult>& results) {
  std::vector<const TrialResult*> rs;
  for (const TrialResult& r : results)
    if (r.scenario == q.scenario && (!q.successful_only || r.outcome == "success"))
      rs.push_back(&r);
  if (q.stat == "fraction") {
    if (rs.empty()) return {kNaN, 0};
    const auto k = std::count_if(rs.begin(), rs.end(), [&](const TrialResult* r) {
      return std::find(q.outcomes.begin(), q.outcomes.end(), r->outcome) != q.outcomes.end();
    });
    return {static_cast<double>(k) / static_cast<double>(rs.size()), static_cast<int>(rs.size())};
  }
  if (q.stat == "paired") {  // operators are matched by seed
    int n = 0, ok = 0;
    for (const TrialResult* a : rs) {
      for (const TrialResult& b : results) {
        if (b.scenario != q.other || b.seed != a->seed) continue;
        const auto x = metric_of(*a, q.metric), y = metric_of(b, q.metric);
        if (!x || !y) continue;
        ++n;
        ok += holds(q.relation, *x, *y) ? 1 : 0;
      }
    }
    return {n ? static_cast<double>(ok) / n : kNaN, n};
  }
  std::vector<double> v;
  for (const TrialResult* r : rs)
    if (const auto x = metric_of(*r, q.metric); x && std::isfinite(*x)) v.push_back(*x);
  std::sort(v.begin(), v.end());
  const int n = static_cast<int>(v.size());
  if (q.stat == "median") return {quantile_sorted(v, 0.5), n};
  if (q.stat == "quantile") return {quantile_sorted(v, q.q), n};
  return {quantile_sorted(v, q.q_high) - quantile_sorted(v, q.q), n};  // spread
}

std::string num(double x) { return std::isfinite(x) ? format_number(x) : std::string("null"); }

}  // namespace

ClaimSet load_claims(const std::string& path) {
  ClaimSet set;
  set.file = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ClaimsError(path + ": cannot be read");
  } catch (const YAML::ParserException& e) {
    throw ClaimsError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ClaimsError(path + ": expected a mapping (name, scenarios, claims)");
  only_keys(path, root, "", {"name", "scenarios", "reference", "claims"});
  set.name = root["name"] ? text(path, root["name"], "name") : path;
  const YAML::Node sc = root["scenarios"];
  if (!sc || !sc.IsMap() || sc.size() == 0)
    fail(path, sc ? sc : root, "scenarios", "expected {short name: scenario stem, ...}");
  for (const auto& kv : sc) {
    const std::string k = kv.first.as<std::string>();
    set.scenarios[k] = text(path, kv.second, "scenarios." + k);
    set.scenario_order.push_back(k);
  }
  if (const YAML::Node ref = root["reference"]) {
    for (const auto& kv : ref) {
      const std::string k = kv.first.as<std::string>();
      const auto it = set.scenarios.find(k);
      if (it == set.scenarios.end()) fail(path, kv.first, "reference." + k, "not in 'scenarios'");
      for (const auto& m : kv.second) {
        const std::string key = "reference." + k + "." + m.first.as<std::string>();
        set.reference[it->second][m.first.as<std::string>()] = number(path, m.second, key);
      }
    }
  }
  const YAML::Node cl = root["claims"];
  if (!cl || !cl.IsSequence() || cl.size() == 0)
    fail(path, cl ? cl : root, "claims", "expected a list of claims");
  for (std::size_t i = 0; i < cl.size(); ++i) {
    const YAML::Node c = cl[i];
    const std::string where = "claims[" + std::to_string(i) + "]";
    if (!c.IsMap()) fail(path, c, where, "expected {text, value, <op>}");
    only_keys(path, c, where + ".",
              {"text", "value", "at_least", "at_most", "above", "below", "between"});
    Claim claim;
    claim.text = c["text"] ? text(path, c["text"], where + ".text") : where;
    if (!c["value"]) fail(path, c, where + ".value", "missing");
    claim.value = quantity(set, c["value"], where + ".value");
    for (const std::string& op : kOps) {
      const YAML::Node b = c[op];
      if (!b) continue;
      if (!claim.op.empty()) fail(path, b, where + "." + op, "a claim has one comparison");
      claim.op = op;
      if (op == "between") {
        if (!b.IsSequence() || b.size() != 2)
          fail(path, b, where + ".between", "expected [lo, hi]");
        claim.bound = number(path, b[0], where + ".between");
        claim.bound_high = number(path, b[1], where + ".between");
      } else if (b.IsMap()) {
        claim.bound_of = quantity(set, b, where + "." + op);
      } else {
        claim.bound = number(path, b, where + "." + op);
      }
    }
    if (claim.op.empty())
      fail(path, c, where, "missing a comparison (at_least, at_most, above, below, between)");
    set.claims.push_back(std::move(claim));
  }
  return set;
}

bool claims_apply(const ClaimSet& set, const std::vector<std::string>& stems) {
  for (const auto& [name, stem] : set.scenarios)
    if (std::find(stems.begin(), stems.end(), stem) == stems.end()) return false;
  return true;
}

std::vector<ClaimResult> evaluate_claims(const ClaimSet& set,
                                         const std::vector<TrialResult>& results) {
  std::vector<ClaimResult> out;
  for (const Claim& c : set.claims) {
    ClaimResult r;
    r.claim = &c;
    std::tie(r.value, r.n) = measure(c.value, results);
    r.bound = c.bound_of ? measure(*c.bound_of, results).first : c.bound.value_or(kNaN);
    r.bound_high = c.bound_high.value_or(kNaN);
    const double v = r.value;
    if (c.op == "between") {
      r.met = v >= r.bound && v <= r.bound_high;
    } else {
      r.met = std::isfinite(v) && std::isfinite(r.bound) && holds(c.op, v, r.bound);
    }
    out.push_back(r);
  }
  return out;
}

std::string claims_json(const ClaimSet& set, const std::vector<ClaimResult>& results) {
  std::string s = "{\"name\": " + json_quote(set.name) + ", \"scenarios\": {";
  bool first = true;
  for (const std::string& k : set.scenario_order) {
    s += (first ? "" : ", ") + json_quote(k) + ": " + json_quote(set.scenarios.at(k));
    first = false;
  }
  s += "}, \"reference\": {";
  first = true;
  for (const auto& [stem, metrics] : set.reference) {
    s += (first ? "" : ", ") + json_quote(stem) + ": {";
    first = false;
    bool f2 = true;
    for (const auto& [m, v] : metrics) {
      s += (f2 ? "" : ", ") + json_quote(m) + ": " + num(v);
      f2 = false;
    }
    s += "}";
  }
  s += "}, \"paired\": [";
  first = true;
  for (const Claim& c : set.claims) {
    if (c.value.stat != "paired") continue;
    s += std::string(first ? "" : ", ") + "{\"scenario\": " + json_quote(c.value.scenario) +
         ", \"other\": " + json_quote(c.value.other) +
         ", \"metric\": " + json_quote(c.value.metric) + "}";
    first = false;
  }
  s += "], \"results\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ClaimResult& r = results[i];
    s += "      {\"text\": " + json_quote(r.claim->text) + ", \"op\": " + json_quote(r.claim->op) +
         ", \"value\": " + num(r.value) + ", \"bound\": " + num(r.bound) +
         (r.claim->op == "between" ? ", \"bound_high\": " + num(r.bound_high) : "") +
         ", \"n\": " + std::to_string(r.n) + ", \"met\": " + (r.met ? "true" : "false") + "}" +
         (i + 1 < results.size() ? ",\n" : "\n");
  }
  return s + "    ]}";
}

std::string claims_text(const std::vector<ClaimResult>& results) {
  std::string s;
  for (const ClaimResult& r : results) {
    s += std::string(r.met ? "  met      " : "  NOT MET  ") + r.claim->text + "  (" + num(r.value) +
         (r.claim->op == "between" ? "" : " vs " + num(r.bound)) + ")\n";
  }
  return s;
}

}  // namespace teleop::app
