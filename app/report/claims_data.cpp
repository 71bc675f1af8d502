#include "claims_data.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <algorithm>

namespace teleop::report {
namespace {

const std::vector<std::string> kClaimOps = {"at_least", "at_most", "above", "below", "between"};

/// Reads one claims entry, recording what it had to leave out.
class ClaimsReader {
 public:
  ClaimsReader(const std::string& path, std::vector<std::string>& problems)
      : path_(path), problems_(problems) {}

  void problem(const std::string& key, const std::string& what) {
    problems_.push_back(path_ + ": key '" + key + "': " + what);
  }

  // `v` as an object, or nothing (a problem saying that `what` is left out).
  std::optional<QJsonObject> object(const QJsonValue& v, const std::string& key, const char* what) {
    if (v.isObject()) return v.toObject();
    problem(key, std::string("expected an object; ") + what + " left out");
    return std::nullopt;
  }

  std::optional<ClaimSet> entry(const QJsonValue& v, const std::string& key) {
    const std::optional<QJsonObject> object_of_v = object(v, key, "claims entry");
    if (!object_of_v) return std::nullopt;
    const QJsonObject& o = *object_of_v;
    ClaimSet set;
    set.name = o["name"].isString() ? o["name"].toString().toStdString() : key;
    if (o.contains("name") && !o["name"].isString()) problem(key + ".name", "expected a string");
    scenarios(o["scenarios"], key + ".scenarios", set);
    reference(o["reference"], key + ".reference", set);
    paired(o["paired"], key + ".paired", set);
    if (!o["results"].isArray()) {
      problem(key + ".results", "expected an array of claim results");
    } else {
      const QJsonArray results = o["results"].toArray();
      for (qsizetype i = 0; i < results.size(); ++i) {
        const std::string rkey = key + ".results[" + std::to_string(i) + "]";
        if (auto r = result(results[i], rkey)) set.results.push_back(std::move(*r));
      }
    }
    return set;
  }

 private:
  /// A number, or nullopt for null; false in `ok` (and a problem) for anything else.
  std::optional<double> number_or_null(const QJsonValue& v, const std::string& key, bool& ok) {
    if (v.isDouble()) return v.toDouble();
    if (!v.isNull() && !v.isUndefined()) {
      problem(key, "expected a number or null; claim left out");
      ok = false;
    }
    return std::nullopt;
  }

  void scenarios(const QJsonValue& v, const std::string& key, ClaimSet& set) {
    if (v.isUndefined()) return;
    if (!v.isObject()) return problem(key, "expected {short name: stem}; left out");
    const QJsonObject o = v.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
      if (!it.value().isString()) {
        problem(key + "." + it.key().toStdString(), "expected a stem; left out");
        continue;
      }
      set.scenarios[it.key().toStdString()] = it.value().toString().toStdString();
    }
  }

  void reference(const QJsonValue& v, const std::string& key, ClaimSet& set) {
    if (v.isUndefined()) return;
    if (!v.isObject()) return problem(key, "expected {stem: {metric: value}}; left out");
    const QJsonObject o = v.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
      const std::string skey = key + "." + it.key().toStdString();
      if (!it.value().isObject()) {
        problem(skey, "expected {metric: value}; left out");
        continue;
      }
      const QJsonObject metrics = it.value().toObject();
      for (auto m = metrics.begin(); m != metrics.end(); ++m) {
        if (m.value().isDouble()) {
          set.reference[it.key().toStdString()][m.key().toStdString()] = m.value().toDouble();
        } else if (!m.value().isNull()) {
          problem(skey + "." + m.key().toStdString(), "expected a number; left out");
        }
      }
    }
  }

  void paired(const QJsonValue& v, const std::string& key, ClaimSet& set) {
    if (v.isUndefined()) return;
    if (!v.isArray()) return problem(key, "expected an array; left out");
    const QJsonArray a = v.toArray();
    for (qsizetype i = 0; i < a.size(); ++i) {
      const std::string pkey = key + "[" + std::to_string(i) + "]";
      const QJsonObject p = a[i].toObject();
      if (!a[i].isObject() || !p["scenario"].isString() || !p["other"].isString() ||
          !p["metric"].isString()) {
        problem(pkey, "expected {scenario, other, metric} (strings); left out");
        continue;
      }
      set.paired.push_back({p["scenario"].toString().toStdString(),
                            p["other"].toString().toStdString(),
                            p["metric"].toString().toStdString()});
    }
  }

  std::optional<ClaimOutcome> result(const QJsonValue& v, const std::string& key) {
    const std::optional<QJsonObject> object_of_v = object(v, key, "claim");
    if (!object_of_v) return std::nullopt;
    const QJsonObject& o = *object_of_v;
    ClaimOutcome r;
    if (!o["text"].isString()) {
      problem(key + ".text", "expected a string; claim left out");
      return std::nullopt;
    }
    r.text = o["text"].toString().toStdString();
    r.op = o["op"].toString().toStdString();
    if (std::find(kClaimOps.begin(), kClaimOps.end(), r.op) == kClaimOps.end()) {
      problem(key + ".op", "expected at_least, at_most, above, below or between; claim left out");
      return std::nullopt;
    }
    if (!o["met"].isBool()) {
      problem(key + ".met", "expected true or false; claim left out");
      return std::nullopt;
    }
    r.met = o["met"].toBool();
    bool ok = true;
    r.value = number_or_null(o["value"], key + ".value", ok);
    r.bound = number_or_null(o["bound"], key + ".bound", ok);
    if (r.op == "between") r.bound_high = number_or_null(o["bound_high"], key + ".bound_high", ok);
    r.n = static_cast<int>(number_or_null(o["n"], key + ".n", ok).value_or(0));
    if (!ok) return std::nullopt;
    return r;
  }

  const std::string& path_;
  std::vector<std::string>& problems_;
};

}  // namespace

std::optional<std::string> ClaimSet::short_name(const std::string& stem) const {
  for (const auto& [name, s] : scenarios) {
    if (s == stem) return name;
  }
  return std::nullopt;
}

int ClaimSet::met_count() const {
  return static_cast<int>(
      std::count_if(results.begin(), results.end(), [](const ClaimOutcome& r) { return r.met; }));
}

std::vector<ClaimSet> parse_claims(const QJsonValue& claims, const std::string& path,
                                   std::vector<std::string>& problems) {
  std::vector<ClaimSet> out;
  if (claims.isUndefined() || claims.isNull()) return out;
  ClaimsReader reader(path, problems);
  if (!claims.isArray()) {
    reader.problem("claims", "expected an array of claims entries; claims left out");
    return out;
  }
  const QJsonArray a = claims.toArray();
  for (qsizetype i = 0; i < a.size(); ++i) {
    if (auto set = reader.entry(a[i], "claims[" + std::to_string(i) + "]")) {
      out.push_back(std::move(*set));
    }
  }
  return out;
}

}  // namespace teleop::report
