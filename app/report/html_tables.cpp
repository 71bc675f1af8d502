#include "html_tables.h"

#include <QUrl>
#include <algorithm>
#include <cmath>
#include <set>

#include "figure_style.h"
#include "html_report.h"

namespace teleop::report {
namespace {

QString esc(const std::string& s) { return html_escape(QString::fromStdString(s)); }

QString cell(const QString& html, const char* cls = nullptr) {
  return cls ? QStringLiteral("<td class=\"%1\">%2</td>").arg(cls, html)
             : QStringLiteral("<td>%1</td>").arg(html);
}

/// "median [Q1, Q3]" of a metric, or a dash.
QString median_iqr(const Batch& batch, const std::string& stem, const std::string& metric,
                   int decimals = 2, double scale = 1.0) {
  const auto s = batch.stats(stem, metric);
  if (!s) return QStringLiteral("—");
  return QStringLiteral("%1<br><span class=\"iqr\">[%2, %3]</span>")
      .arg(format_number(s->median * scale, decimals), format_number(s->q1 * scale, decimals),
           format_number(s->q3 * scale, decimals));
}

/// How a handwriting column is shown: heading, unit scale, decimals.
struct HandwritingColumn {
  QString heading;
  double scale = 1.0;
  int decimals = 3;
};

HandwritingColumn handwriting_column(const std::string& column) {
  if (column == "hw_rms_distance_m") return {QStringLiteral("RMS distance [mm]"), 1000.0, 2};
  if (column == "hw_coverage") return {QStringLiteral("stroke coverage [%]"), 100.0, 1};
  if (column == "hw_stroke_breaks") return {QStringLiteral("stroke breaks"), 1.0, 1};
  if (column == "hw_height_width_ratio") return {QStringLiteral("height / width"), 1.0, 2};
  return {html_escape(QString::fromStdString(column.substr(3))), 1.0, 3};
}

/// Seeds as compact ranges: "1–20" or "1–3, 7, 9".
QString seed_ranges(const Batch& batch) {
  std::set<long long> seeds;
  for (const TrialResult& r : batch.results) seeds.insert(r.seed);
  QStringList parts;
  for (auto it = seeds.begin(); it != seeds.end();) {
    const long long first = *it;
    long long last = first;
    while (++it != seeds.end() && *it == last + 1) last = *it;
    parts << (last > first ? QStringLiteral("%1–%2").arg(first).arg(last) : QString::number(first));
  }
  return parts.isEmpty() ? QStringLiteral("—") : parts.join(QStringLiteral(", "));
}

}  // namespace

QString format_number(std::optional<double> value, int decimals) {
  if (!value || !std::isfinite(*value)) return QStringLiteral("—");
  return QString::number(*value, 'f', decimals).replace('-', QStringLiteral("−"));
}

QString manifest_table(const Batch& batch) {
  const BatchManifest& m = batch.manifest;
  QStringList stems;
  for (const std::string& s : batch.scenario_order()) stems << esc(s);
  const auto row = [](const QString& key, const QString& value) {
    return QStringLiteral("<tr><th>%1</th><td>%2</td></tr>\n").arg(key, value);
  };
  QString html = QStringLiteral("<table class=\"manifest\">\n");
  html += row(QStringLiteral("scenarios"), stems.join(QStringLiteral(", ")));
  html += row(QStringLiteral("trials per scenario"), QString::number(m.trials));
  html += row(QStringLiteral("trials in results.csv"), QString::number(batch.results.size()));
  html += row(QStringLiteral("base seed"), QString::number(m.base_seed));
  html += row(QStringLiteral("seeds"), seed_ranges(batch));
  html += row(QStringLiteral("shard"),
              m.shard.empty() ? QStringLiteral("— (whole batch)") : esc(m.shard));
  html += row(QStringLiteral("parallel jobs"),
              m.jobs > 0 ? QString::number(m.jobs) : QStringLiteral("—"));
  html += row(QStringLiteral("teleop-console version"),
              m.version.empty() ? QStringLiteral("—") : esc(m.version));
  return html + QStringLiteral("</table>\n");
}

QString comparison_table(const Batch& batch) {
  QString html = QStringLiteral(
      "<table class=\"data\">\n<thead><tr><th rowspan=\"2\">scenario</th><th "
      "rowspan=\"2\">trials</th>"
      "<th colspan=\"2\">MD [N]</th><th colspan=\"2\">Δf̄ [N]</th>"
      "<th rowspan=\"2\">mean force [N]</th><th rowspan=\"2\">peak force [N]</th>"
      "<th colspan=\"5\">outcomes</th><th colspan=\"2\">attempts to first success</th></tr>\n"
      "<tr><th>ours</th><th>paper</th><th>ours</th><th>paper</th>"
      "<th>success</th><th>safety stop</th><th>chalk broken</th><th>interrupted</th><th>error</th>"
      "<th>ours</th><th>paper</th></tr></thead>\n<tbody>\n");
  for (const std::string& stem : batch.scenario_order()) {
    const auto paper = paper_values(stem);
    const auto summary = batch.summaries.find(stem);
    const bool has_summary = summary != batch.summaries.end();
    const int trials =
        has_summary ? summary->second.trials : static_cast<int>(batch.trials_of(stem).size());
    html += QStringLiteral("<tr>") + cell(esc(stem), "name") + cell(QString::number(trials));
    html += cell(median_iqr(batch, stem, "md_N")) +
            cell(paper ? format_number(paper->md_N) : QStringLiteral("—"), "paper");
    html += cell(median_iqr(batch, stem, "delta_fmax_N")) +
            cell(paper ? format_number(paper->delta_fmax_N) : QStringLiteral("—"), "paper");
    html += cell(median_iqr(batch, stem, "mean_force_N")) +
            cell(median_iqr(batch, stem, "peak_force_N"));
    for (const std::string& outcome : kOutcomes) {
      const int n = batch.outcome_count(stem, outcome);
      html += cell(QString::number(n), n > 0 && outcome != "success" ? "bad" : nullptr);
    }
    const auto first = has_summary ? summary->second.attempts.to_first_success : std::nullopt;
    html += cell(format_number(first, 0)) +
            cell(paper ? QString::number(paper->attempts) : QStringLiteral("—"), "paper");
    html += QStringLiteral("</tr>\n");
  }
  html += QStringLiteral(
      "<tr class=\"reference\"><td class=\"name\">paper freehand (human)</td><td>—</td>"
      "<td colspan=\"4\">reference of MD and Δf̄</td><td class=\"paper\">−7.25</td>"
      "<td class=\"paper\">−12.16</td><td colspan=\"7\"></td></tr>\n");
  return html + QStringLiteral("</tbody></table>\n");
}

QString handwriting_table(const Batch& batch) {
  std::vector<std::string> columns;
  for (const std::string& c : batch.metric_columns) {
    if (c.rfind("hw_", 0) == 0) columns.push_back(c);
  }
  if (columns.empty()) return {};
  QString html = QStringLiteral("<table class=\"data\">\n<thead><tr><th>scenario</th>");
  for (const std::string& c : columns) {
    html += QStringLiteral("<th>%1</th>").arg(handwriting_column(c).heading);
  }
  html += QStringLiteral("</tr></thead>\n<tbody>\n");
  for (const std::string& stem : batch.scenario_order()) {
    html += QStringLiteral("<tr>") + cell(esc(stem), "name");
    for (const std::string& c : columns) {
      const HandwritingColumn hw = handwriting_column(c);
      html += cell(median_iqr(batch, stem, c, hw.decimals, hw.scale));
    }
    html += QStringLiteral("</tr>\n");
  }
  return html + QStringLiteral("</tbody></table>\n");
}

QString trials_table(const Batch& batch, const ReportFigures& figures) {
  QString html = QStringLiteral(
      "<table class=\"data trials\">\n<thead><tr><th>scenario</th><th>trial</th><th>seed</th>"
      "<th>outcome</th><th>MD [N]</th><th>Δf̄ [N]</th><th>mean force [N]</th>"
      "<th>peak force [N]</th><th>trial folder</th></tr></thead>\n<tbody>\n");
  for (const TrialResult& r : batch.results) {
    const auto rep = figures.representative.find(r.scenario);
    const bool is_rep = rep != figures.representative.end() && rep->second == &r;
    const QString folder = QString::fromStdString(r.folder());
    const QString href = QString::fromUtf8(QUrl::toPercentEncoding(folder, "/-._~")) + '/';
    html += is_rep ? QStringLiteral("<tr class=\"rep\">") : QStringLiteral("<tr>");
    html += cell(esc(r.scenario), "name") + cell(QString::number(r.trial)) +
            cell(QString::number(r.seed)) +
            cell(esc(r.outcome), r.outcome == "success" ? nullptr : "bad") +
            cell(format_number(r.metric("md_N"))) + cell(format_number(r.metric("delta_fmax_N"))) +
            cell(format_number(r.metric("mean_force_N"))) +
            cell(format_number(r.metric("peak_force_N"))) +
            cell(QStringLiteral("<a href=\"%1\">%2</a>%3")
                     .arg(html_escape(href), html_escape(folder),
                          is_rep ? QStringLiteral(" <span class=\"tag\">representative</span>")
                                 : QString()),
                 "link");
    html += QStringLiteral("</tr>\n");
  }
  return html + QStringLiteral("</tbody></table>\n");
}

}  // namespace teleop::report
