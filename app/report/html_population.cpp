#include "html_population.h"

#include <QStringList>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "html_report.h"
#include "html_tables.h"

namespace teleop::report {
namespace {

QString esc(const std::string& s) { return html_escape(QString::fromStdString(s)); }

/// How a trait is shown. The report reads files only, so it cannot ask the operator plugin
/// (plugins/device_simulated_operator/src/population.cpp) for units: the known traits are
/// listed here, others are shown as they are, without a unit.
struct TraitDisplay {
  QString unit;
  double scale = 1.0;
};

TraitDisplay trait_display(const std::string& name) {
  static const std::map<std::string, TraitDisplay> known = {
      {"target_force", {QStringLiteral("N")}},       {"target_force_device", {QStringLiteral("N")}},
      {"device_force_ratio", {QStringLiteral("—")}}, {"gain", {QStringLiteral("1/s")}},
      {"max_push", {QStringLiteral("N")}},           {"hand_stiffness", {QStringLiteral("N/m")}},
      {"hand_damping", {QStringLiteral("N s/m")}},   {"delay", {QStringLiteral("ms"), 1e3}},
      {"vision_delay", {QStringLiteral("ms"), 1e3}}, {"grip_stiffening", {QStringLiteral("—")}},
      {"tremor_freq", {QStringLiteral("Hz")}},       {"tremor_amp", {QStringLiteral("µm"), 1e6}},
      {"speed", {QStringLiteral("mm/s"), 1e3}},      {"letter_height", {QStringLiteral("mm"), 1e3}},
  };
  const auto it = known.find(name);
  return it == known.end() ? TraitDisplay{QString()} : it->second;
}

/// Decimals that show `magnitude` with 3 significant digits in fixed notation.
int decimals_for(double magnitude) {
  if (!(magnitude > 0) || !std::isfinite(magnitude)) return 2;
  return std::clamp(2 - static_cast<int>(std::floor(std::log10(magnitude))), 0, 6);
}

QString bound_text(const ClaimOutcome& r) {
  const auto b = format_claim_number(r.bound, r.value);
  if (r.op == "between") {
    return QStringLiteral("in [%1, %2]").arg(b, format_claim_number(r.bound_high, r.value));
  }
  if (r.op == "at_least") return QStringLiteral("≥ ") + b;
  if (r.op == "at_most") return QStringLiteral("≤ ") + b;
  if (r.op == "above") return QStringLiteral("&gt; ") + b;
  return QStringLiteral("&lt; ") + b;  // below
}

}  // namespace

QString format_claim_number(std::optional<double> value, std::optional<double> other) {
  if (!value || !std::isfinite(*value)) return QStringLiteral("—");
  int digits = 4;
  QString text = QString::number(*value, 'g', digits);
  if (other && std::isfinite(*other) && *other != *value) {
    while (digits < 12 && text == QString::number(*other, 'g', digits)) {
      text = QString::number(*value, 'g', ++digits);
    }
  }
  return text.replace('-', QStringLiteral("−"));
}

QString claims_tables(const Batch& batch) {
  QString html;
  for (const ClaimSet& set : batch.claims) {
    const int met = set.met_count();
    const int n = static_cast<int>(set.results.size());
    const QString count = n == 0 ? QStringLiteral("no readable claim results")
                                 : QStringLiteral("%1 of %2 met").arg(met).arg(n);
    html += QStringLiteral("<h3>%1 — <span class=\"%2\">%3</span></h3>\n")
                .arg(esc(set.name),
                     n > 0 && met == n ? QStringLiteral("met") : QStringLiteral("notmet"), count);
    QStringList names;
    for (const auto& [name, stem] : set.scenarios) {
      names << QStringLiteral("%1 = <code>%2</code>").arg(esc(name), esc(stem));
    }
    if (!names.isEmpty()) {
      html += QStringLiteral("<p class=\"sub\">Scenarios: %1.</p>\n")
                  .arg(names.join(QStringLiteral(", ")));
    }
    if (set.results.empty()) continue;
    html += QStringLiteral(
        "<table class=\"data claims\">\n<thead><tr><th>claim</th><th>value</th><th>bound</th>"
        "<th>n</th><th>result</th></tr></thead>\n<tbody>\n");
    for (const ClaimOutcome& r : set.results) {
      html += QStringLiteral(
                  "<tr class=\"%1\"><td class=\"claim\">%2</td><td>%3</td><td>%4</td><td>%5</td>"
                  "<td class=\"%1\">%6</td></tr>\n")
                  .arg(r.met ? QStringLiteral("met") : QStringLiteral("notmet"), esc(r.text),
                       format_claim_number(r.value, r.bound), bound_text(r), QString::number(r.n),
                       r.met ? QStringLiteral("✓ met") : QStringLiteral("✗ not met"));
    }
    html += QStringLiteral("</tbody></table>\n");
  }
  return html;
}

QString population_table(const Batch& batch) {
  const std::vector<std::string> traits = batch.trait_columns();
  if (traits.empty()) return {};
  // One row per operator: the first trial of each seed (the traits are the seed's).
  std::set<long long> seen;
  std::vector<const TrialResult*> operators;
  for (const TrialResult& r : batch.results) {
    if (seen.insert(r.seed).second) operators.push_back(&r);
  }
  QString html = QStringLiteral(
                     "<p>The %1 simulated operators of the batch (one per seed, the same person "
                     "in every scenario) and the traits drawn for them (the operator plugin's "
                     "<code>population.*</code> parameters, docs/operator.md).</p>\n"
                     "<table class=\"data\">\n<thead><tr><th>trait</th><th>unit</th>"
                     "<th>median</th><th>min</th><th>max</th><th>operators</th></tr></thead>\n"
                     "<tbody>\n")
                     .arg(operators.size());
  for (const std::string& column : traits) {
    const std::string name = column.substr(7);
    const TraitDisplay display = trait_display(name);
    std::vector<double> values;
    for (const TrialResult* r : operators) {
      if (const auto v = r->metric(column); v && std::isfinite(*v)) {
        values.push_back(*v * display.scale);
      }
    }
    const auto s = compute_stats(values);
    const int decimals = s ? decimals_for(std::max(std::fabs(s->min), std::fabs(s->max))) : 2;
    html += QStringLiteral("<tr><td class=\"name\">%1</td><td class=\"unit\">%2</td>")
                .arg(esc(name), display.unit.isEmpty() ? QStringLiteral("") : display.unit);
    html += QStringLiteral("<td>%1</td><td>%2</td><td>%3</td><td>%4</td></tr>\n")
                .arg(format_number(s ? std::optional(s->median) : std::nullopt, decimals),
                     format_number(s ? std::optional(s->min) : std::nullopt, decimals),
                     format_number(s ? std::optional(s->max) : std::nullopt, decimals))
                .arg(s ? s->n : 0);
  }
  return html + QStringLiteral("</tbody></table>\n");
}

}  // namespace teleop::report
