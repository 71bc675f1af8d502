#include "batch_data.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "csv_table.h"
#include "report_error.h"

namespace teleop::report {
namespace {

const std::vector<std::string> kKeyColumns = {"scenario", "trial", "seed", "outcome"};

long long parse_integer(const CsvTable& csv, size_t row, const std::string& column) {
  const std::string& cell = csv.text(row, column);
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size()) {
    throw ReportError(csv.path(), csv.line_of(row),
                      "column '" + column + "': '" + cell + "' is not an integer");
  }
  return value;
}

/// Reads JSON values with errors that name the dotted key path.
class JsonReader {
 public:
  explicit JsonReader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ReportError(path_, 0, "key '" + key + "': " + what);
  }
  QJsonObject object(const QJsonValue& v, const std::string& key) const {
    if (!v.isObject()) fail(key, "expected an object");
    return v.toObject();
  }
  double number(const QJsonValue& v, const std::string& key) const {
    if (!v.isDouble()) fail(key, "expected a number");
    return v.toDouble();
  }
  std::optional<double> number_or_null(const QJsonValue& v, const std::string& key) const {
    if (v.isNull() || v.isUndefined()) return std::nullopt;
    return number(v, key);
  }
  std::string string(const QJsonValue& v, const std::string& key) const {
    if (!v.isString()) fail(key, "expected a string");
    return v.toString().toStdString();
  }

 private:
  std::string path_;
};

int line_of_offset(const std::string& text, int offset) {
  const auto end = text.begin() + std::clamp<int>(offset, 0, static_cast<int>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

double quantile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

std::optional<double> TrialResult::metric(const std::string& name) const {
  const auto it = metrics.find(name);
  if (it == metrics.end() || std::isnan(it->second)) return std::nullopt;
  return it->second;
}

std::string TrialResult::folder() const {
  return "trials/" + scenario + "/seed-" + std::to_string(seed);
}

std::vector<std::string> Batch::scenario_order() const {
  std::vector<std::string> order = manifest.scenarios;
  for (const TrialResult& r : results) {
    if (std::find(order.begin(), order.end(), r.scenario) == order.end()) {
      order.push_back(r.scenario);
    }
  }
  return order;
}

std::vector<const TrialResult*> Batch::trials_of(const std::string& scenario) const {
  std::vector<const TrialResult*> out;
  for (const TrialResult& r : results) {
    if (r.scenario == scenario) out.push_back(&r);
  }
  return out;
}

std::optional<MetricStats> Batch::stats(const std::string& scenario,
                                        const std::string& metric) const {
  const auto s = summaries.find(scenario);
  if (s != summaries.end()) {
    const auto m = s->second.metrics.find(metric);
    if (m != s->second.metrics.end() && m->second.n > 0) return m->second;
  }
  std::vector<double> values;
  for (const TrialResult* r : trials_of(scenario)) {
    if (const auto v = r->metric(metric)) values.push_back(*v);
  }
  return compute_stats(std::move(values));
}

std::vector<std::string> Batch::trait_columns() const {
  std::vector<std::string> out;
  for (const std::string& c : metric_columns) {
    if (c.rfind("traits.", 0) == 0 && c.size() > 7) out.push_back(c);
  }
  return out;
}

int Batch::outcome_count(const std::string& scenario, const std::string& outcome) const {
  const auto s = summaries.find(scenario);
  if (s != summaries.end() && !s->second.outcomes.empty()) {
    const auto it = s->second.outcomes.find(outcome);
    return it == s->second.outcomes.end() ? 0 : it->second;
  }
  int n = 0;
  for (const TrialResult* r : trials_of(scenario)) n += r->outcome == outcome;
  return n;
}

std::optional<double> Batch::reference(const std::string& scenario,
                                       const std::string& metric) const {
  for (const ClaimSet& set : claims) {
    const auto s = set.reference.find(scenario);
    if (s == set.reference.end()) continue;
    const auto m = s->second.find(metric);
    if (m != s->second.end()) return m->second;
  }
  return std::nullopt;
}

std::optional<MetricStats> compute_stats(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  MetricStats s;
  s.median = quantile(values, 0.5);
  s.q1 = quantile(values, 0.25);
  s.q3 = quantile(values, 0.75);
  s.iqr = s.q3 - s.q1;
  s.min = values.front();
  s.max = values.back();
  s.n = static_cast<int>(values.size());
  return s;
}

void read_results(const std::string& path, Batch& batch) {
  const CsvTable csv = CsvTable::read(path);
  for (const std::string& key : kKeyColumns) {
    if (!csv.has(key)) throw ReportError(path, 1, "the header has no '" + key + "' column");
  }
  for (const std::string& c : csv.columns()) {
    if (std::find(kKeyColumns.begin(), kKeyColumns.end(), c) == kKeyColumns.end()) {
      batch.metric_columns.push_back(c);
    }
  }
  for (size_t row = 0; row < csv.row_count(); ++row) {
    TrialResult r;
    r.line = csv.line_of(row);
    r.scenario = csv.text(row, "scenario");
    if (r.scenario.empty() || r.scenario.find_first_of("/\\") != std::string::npos ||
        r.scenario == "." || r.scenario == "..") {
      throw ReportError(path, r.line, "column 'scenario': '" + r.scenario + "' is not a file stem");
    }
    r.trial = static_cast<int>(parse_integer(csv, row, "trial"));
    r.seed = parse_integer(csv, row, "seed");
    r.outcome = csv.text(row, "outcome");
    if (std::find(kOutcomes.begin(), kOutcomes.end(), r.outcome) == kOutcomes.end()) {
      throw ReportError(path, r.line, "column 'outcome': unknown outcome '" + r.outcome + "'");
    }
    for (const std::string& c : batch.metric_columns) {
      const double v = csv.number(row, c);
      if (!std::isnan(v)) r.metrics[c] = v;
    }
    batch.results.push_back(std::move(r));
  }
}

void parse_summary(const std::string& path, const std::string& text, Batch& batch) {
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
  if (error.error != QJsonParseError::NoError) {
    throw ReportError(path, line_of_offset(text, error.offset),
                      "invalid JSON: " + error.errorString().toStdString());
  }
  const JsonReader json(path);
  if (!doc.isObject()) json.fail("(top level)", "expected an object");
  const QJsonObject root = doc.object();

  const QJsonObject b = json.object(root["batch"], "batch");
  BatchManifest& m = batch.manifest;
  if (!b["scenarios"].isArray()) json.fail("batch.scenarios", "expected an array of stems");
  for (const QJsonValue& s : b["scenarios"].toArray()) {
    m.scenarios.push_back(json.string(s, "batch.scenarios[]"));
  }
  m.trials = static_cast<int>(json.number(b["trials"], "batch.trials"));
  m.base_seed = static_cast<long long>(json.number(b["base_seed"], "batch.base_seed"));
  if (!b["shard"].isNull() && !b["shard"].isUndefined()) {
    m.shard = json.string(b["shard"], "batch.shard");
  }
  m.jobs = static_cast<int>(json.number_or_null(b["jobs"], "batch.jobs").value_or(0));
  if (b["version"].isString()) m.version = b["version"].toString().toStdString();

  const QJsonObject scenarios = json.object(root["scenarios"], "scenarios");
  for (auto it = scenarios.begin(); it != scenarios.end(); ++it) {
    const std::string stem = it.key().toStdString();
    const std::string key = "scenarios." + stem;
    const QJsonObject s = json.object(it.value(), key);
    ScenarioSummary& out = batch.summaries[stem];
    out.trials = static_cast<int>(json.number(s["trials"], key + ".trials"));
    const QJsonObject outcomes = json.object(s["outcomes"], key + ".outcomes");
    for (auto o = outcomes.begin(); o != outcomes.end(); ++o) {
      const std::string name = o.key().toStdString();
      out.outcomes[name] = static_cast<int>(json.number(o.value(), key + ".outcomes." + name));
    }
    if (s.contains("attempts")) {
      const QJsonObject a = json.object(s["attempts"], key + ".attempts");
      out.attempts.to_first_success =
          json.number_or_null(a["to_first_success"], key + ".attempts.to_first_success");
      out.attempts.mean_per_success =
          json.number_or_null(a["mean_per_success"], key + ".attempts.mean_per_success");
      out.attempts.success_rate =
          json.number_or_null(a["success_rate"], key + ".attempts.success_rate").value_or(0.0);
    }
    if (s.contains("metrics")) {
      const QJsonObject metrics = json.object(s["metrics"], key + ".metrics");
      for (auto mt = metrics.begin(); mt != metrics.end(); ++mt) {
        const std::string mkey = key + ".metrics." + mt.key().toStdString();
        const QJsonObject o = json.object(mt.value(), mkey);
        MetricStats st;
        st.n = static_cast<int>(json.number_or_null(o["n"], mkey + ".n").value_or(0));
        if (st.n == 0) continue;  // no values: statistics are null
        st.median = json.number(o["median"], mkey + ".median");
        st.q1 = json.number(o["q1"], mkey + ".q1");
        st.q3 = json.number(o["q3"], mkey + ".q3");
        st.iqr = json.number_or_null(o["iqr"], mkey + ".iqr").value_or(st.q3 - st.q1);
        st.min = json.number_or_null(o["min"], mkey + ".min").value_or(st.q1);
        st.max = json.number_or_null(o["max"], mkey + ".max").value_or(st.q3);
        out.metrics[mt.key().toStdString()] = st;
      }
    }
  }
  batch.claims = parse_claims(root["claims"], path, batch.warnings);
}

Batch read_batch(const std::string& dir) {
  Batch batch;
  batch.dir = dir;
  const std::string summary_path = dir + "/summary.json";
  QFile file(QString::fromStdString(summary_path));
  if (!file.open(QIODevice::ReadOnly)) {
    throw ReportError(summary_path, 0, "cannot open: " + file.errorString().toStdString());
  }
  parse_summary(summary_path, file.readAll().toStdString(), batch);
  read_results(dir + "/results.csv", batch);
  return batch;
}

}  // namespace teleop::report
