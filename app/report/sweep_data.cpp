#include "sweep_data.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>

#include "csv_table.h"
#include "report_error.h"

namespace teleop::report {
namespace {

QJsonObject read_summary(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) throw ReportError(path, 0, "cannot open");
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
  if (doc.isNull() || !doc.isObject()) {
    throw ReportError(path, 0, "invalid JSON: " + err.errorString().toStdString());
  }
  return doc.object();
}

double quantile7(const std::vector<double>& v, double p) {
  const double h = static_cast<double>(v.size() - 1) * p;
  const auto lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

}  // namespace

bool is_sweep_batch(const std::string& dir) {
  try {
    return read_summary(dir + "/summary.json").value(QStringLiteral("points")).isArray();
  } catch (const ReportError&) {
    return false;
  }
}

SweepBatch read_sweep_batch(const std::string& dir) {
  SweepBatch b;
  b.dir = dir;
  const std::string summary = dir + "/summary.json";
  const QJsonObject root = read_summary(summary);
  const QJsonObject batch = root.value(QStringLiteral("batch")).toObject();
  const QJsonObject sweep = batch.value(QStringLiteral("sweep")).toObject();
  b.mode = sweep.value(QStringLiteral("mode")).toString().toStdString();
  for (const auto& v : batch.value(QStringLiteral("scenarios")).toArray())
    b.scenarios.push_back(v.toString().toStdString());
  for (const auto& v : sweep.value(QStringLiteral("keys")).toArray())
    b.keys.push_back(v.toString().toStdString());
  if (b.keys.empty()) throw ReportError(summary, 0, "key 'batch.sweep.keys': expected a list");
  for (const auto& v : root.value(QStringLiteral("points")).toArray()) {
    const QJsonObject o = v.toObject();
    SweepPoint p;
    p.index = o.value(QStringLiteral("point")).toInt();
    p.folder = o.value(QStringLiteral("folder")).toString().toStdString();
    const QJsonObject values = o.value(QStringLiteral("values")).toObject();
    for (const std::string& k : b.keys) {
      const QJsonValue x = values.value(QString::fromStdString(k));
      if (!x.isString()) {
        throw ReportError(
            summary, 0,
            "key 'points[" + std::to_string(p.index) + "].values." + k + "': expected a string");
      }
      p.values.push_back(x.toString().toStdString());
    }
    b.points.push_back(p);
  }
  const CsvTable csv = CsvTable::read(dir + "/results.csv");
  std::vector<std::string> skip = {"scenario", "trial", "seed", "outcome", "point"};
  skip.insert(skip.end(), b.keys.begin(), b.keys.end());
  for (const std::string& c : csv.columns()) {
    if (std::find(skip.begin(), skip.end(), c) == skip.end() && c.rfind("traits.", 0) != 0)
      b.metrics.push_back(c);
  }
  for (size_t i = 0; i < csv.row_count(); ++i) {
    SweepRow r;
    r.scenario = csv.text(i, "scenario");
    r.outcome = csv.text(i, "outcome");
    const double p = csv.number(i, "point");
    if (!std::isfinite(p) || p < 0 || p >= static_cast<double>(b.points.size())) {
      throw ReportError(csv.path(), csv.line_of(i), "column 'point': not a point of the sweep");
    }
    r.point = static_cast<int>(p);
    for (const std::string& m : b.metrics) {
      const double x = csv.number(i, m);
      if (std::isfinite(x)) r.metrics[m] = x;
    }
    b.rows.push_back(std::move(r));
  }
  return b;
}

SweepAxis sweep_axis(const SweepBatch& batch, size_t k) {
  SweepAxis a;
  a.key = batch.keys[k];
  for (const SweepPoint& p : batch.points) {
    if (std::find(a.values.begin(), a.values.end(), p.values[k]) == a.values.end())
      a.values.push_back(p.values[k]);
  }
  a.numeric = !a.values.empty();
  for (const std::string& v : a.values) {
    const auto x = parse_number(v);
    if (!x || !std::isfinite(*x)) {
      a.numeric = false;
      break;
    }
    a.numbers.push_back(*x);
  }
  if (!a.numeric) a.numbers.clear();
  return a;
}

std::vector<SweepCurve> sweep_curves(const SweepBatch& batch, size_t k, const std::string& metric) {
  const SweepAxis axis = sweep_axis(batch, k);
  std::vector<SweepCurve> out;
  for (const std::string& s : batch.scenarios) {
    SweepCurve c;
    c.scenario = s;
    for (size_t xi = 0; xi < axis.values.size(); ++xi) {
      std::vector<double> v;
      for (const SweepRow& r : batch.rows) {
        if (r.scenario != s ||
            batch.points[static_cast<size_t>(r.point)].values[k] != axis.values[xi])
          continue;
        const auto it = r.metrics.find(metric);
        if (it != r.metrics.end()) v.push_back(it->second);
      }
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      c.x.push_back(static_cast<int>(xi));
      c.stats.push_back(
          {quantile7(v, 0.25), quantile7(v, 0.5), quantile7(v, 0.75), static_cast<int>(v.size())});
    }
    if (!c.x.empty()) out.push_back(std::move(c));
  }
  return out;
}

bool metric_varies(const SweepBatch& batch, const std::string& metric) {
  std::optional<double> first;
  for (const SweepRow& r : batch.rows) {
    const auto it = r.metrics.find(metric);
    if (it == r.metrics.end()) continue;
    if (first && *first != it->second) return true;
    first = it->second;
  }
  return false;
}

}  // namespace teleop::report
