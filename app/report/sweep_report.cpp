#include "sweep_report.h"

#include <qcustomplot.h>

#include <QDir>
#include <QUrl>
#include <algorithm>
#include <map>
#include <memory>

#include "batch_data.h"
#include "figure_style.h"
#include "html_report.h"

namespace teleop::report {
namespace {

constexpr int kWidth = 900, kHeight = 560;

QString pretty(const std::string& text) { return QString::fromStdString(text); }

// Categorical x positions are spread a little per scenario so whiskers do not overlap.
double x_of(const SweepAxis& axis, int xi, size_t series, size_t count) {
  if (axis.numeric) return axis.numbers[static_cast<size_t>(xi)];
  const double spread = count > 1 ? 0.24 : 0.0;
  return xi + (count > 1 ? spread * (static_cast<double>(series) / (count - 1) - 0.5) : 0.0);
}

}  // namespace

bool write_sweep_figure(const SweepBatch& batch, size_t k, const std::string& metric,
                        const QString& path) {
  const std::vector<SweepCurve> curves = sweep_curves(batch, k, metric);
  if (curves.empty()) return false;
  const SweepAxis axis = sweep_axis(batch, k);
  std::unique_ptr<QCustomPlot> plot(make_plot(kWidth, kHeight));
  plot->plotLayout()->insertRow(0);
  plot->plotLayout()->addElement(
      0, 0,
      new QCPTextElement(plot.get(), pretty(metric) + QStringLiteral(" vs ") + pretty(axis.key),
                         figure_font(15, true)));
  QCPAxisRect* rect = plot->axisRect();
  style_axis_rect(rect, 12);
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  double lo = 0, hi = 0;
  bool any = false;
  for (size_t i = 0; i < curves.size(); ++i) {
    const SweepCurve& c = curves[i];
    QVector<double> xs, med, below, above;
    for (size_t j = 0; j < c.x.size(); ++j) {
      xs << x_of(axis, c.x[j], i, curves.size());
      med << c.stats[j].median;
      below << c.stats[j].median - c.stats[j].q1;
      above << c.stats[j].q3 - c.stats[j].median;
      lo = any ? std::min(lo, c.stats[j].q1) : c.stats[j].q1;
      hi = any ? std::max(hi, c.stats[j].q3) : c.stats[j].q3;
      any = true;
    }
    const QColor color = scenario_color(c.scenario);
    auto* g = plot->addGraph(x, y);
    g->setName(scenario_label(c.scenario));
    g->setPen(QPen(color, 2.2));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, color, Qt::white, 8));
    g->setData(xs, med, true);
    auto* whiskers = new QCPErrorBars(x, y);
    whiskers->removeFromLegend();
    whiskers->setDataPlottable(g);
    whiskers->setPen(QPen(color.darker(120), 1.4));
    whiskers->setWhiskerWidth(10);
    whiskers->setData(below, above);
  }
  if (axis.numeric) {
    const auto [mn, mx] = std::minmax_element(axis.numbers.begin(), axis.numbers.end());
    const double pad = *mx > *mn ? 0.06 * (*mx - *mn) : 0.5;
    x->setRange(*mn - pad, *mx + pad);
  } else {
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (size_t i = 0; i < axis.values.size(); ++i) ticker->addTick(i, pretty(axis.values[i]));
    x->setTicker(ticker);
    x->setSubTicks(false);
    x->setRange(-0.5, static_cast<double>(axis.values.size()) - 0.5);
  }
  const double pad = hi > lo ? 0.08 * (hi - lo) : std::max(1e-9, std::abs(hi) * 0.1 + 1e-9);
  y->setRange(lo - pad, hi + pad);
  x->grid()->setZeroLinePen(Qt::NoPen);  // x = 0 means nothing special for a swept key
  x->setLabel(pretty(axis.key));
  y->setLabel(pretty(metric));
  plot->legend->setVisible(true);
  style_legend(plot->legend, 11);
  place_legend_above(plot.get(), true, 4);
  return save_plot(plot.get(), path, kWidth, kHeight);
}

std::vector<Figure> write_sweep_figures(const SweepBatch& batch) {
  std::vector<Figure> out;
  QDir().mkpath(QString::fromStdString(batch.dir + "/figures"));
  // The paper's figures first, then the others in results.csv order.
  std::vector<std::string> metrics = batch.metrics;
  const std::vector<std::string> first = {"md_N", "delta_fmax_N", "peak_force_N", "mean_force_N"};
  std::stable_partition(metrics.begin(), metrics.end(), [&](const std::string& m) {
    return std::find(first.begin(), first.end(), m) != first.end();
  });
  for (size_t k = 0; k < batch.keys.size(); ++k) {
    for (const std::string& m : metrics) {
      if (!metric_varies(batch, m)) continue;
      const QString file =
          QStringLiteral("figures/sweep-%1-%2.png").arg(file_safe(batch.keys[k]), file_safe(m));
      if (!write_sweep_figure(batch, k, m, QString::fromStdString(batch.dir) + "/" + file))
        continue;
      const QString pooled =
          batch.keys.size() > 1 && batch.mode != "zip"
              ? QStringLiteral(
                    " Trials of the points with the same value are pooled over the "
                    "other swept keys.")
              : QString();
      out.push_back({file, pretty(m) + QStringLiteral(" vs ") + pretty(batch.keys[k]),
                     QStringLiteral("Median over the trials of each scenario at each value of %1; "
                                    "whiskers from the first to the third quartile.%2")
                         .arg(pretty(batch.keys[k]), pooled)});
    }
  }
  return out;
}

QString render_sweep_html(const SweepBatch& batch, const std::vector<Figure>& figures,
                          const std::vector<PointReport>& points) {
  QString keys;
  for (const std::string& k : batch.keys)
    keys += QStringLiteral("<th>%1</th>").arg(html_escape(pretty(k)));
  QString html = QStringLiteral(
                     "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>Sweep report</title>\n<style>%1</style>\n</head>\n<body>\n"
                     "<h1>Sweep report</h1>\n<p class=\"sub\">%2 point(s) (%3 of %4), "
                     "scenarios %5; every point runs the same operators (seeds).</p>\n")
                     .arg(report_style())
                     .arg(batch.points.size())
                     .arg(html_escape(pretty(batch.mode)))
                     .arg(html_escape(QStringList([&] {
                                        QStringList l;
                                        for (const auto& k : batch.keys) l << pretty(k);
                                        return l;
                                      }())
                                          .join(QStringLiteral(", "))))
                     .arg(html_escape(QStringList([&] {
                                        QStringList l;
                                        for (const auto& s : batch.scenarios) l << pretty(s);
                                        return l;
                                      }())
                                          .join(QStringLiteral(", "))));
  html +=
      QStringLiteral("<h2>Points</h2>\n<table class=\"data\">\n<thead><tr><th>point</th>") + keys;
  for (const std::string& s : batch.scenarios)
    html += QStringLiteral("<th>%1<br>trials · success</th>").arg(html_escape(pretty(s)));
  html += QStringLiteral("<th>report</th></tr></thead>\n<tbody>\n");
  for (const SweepPoint& p : batch.points) {
    html += QStringLiteral("<tr><td class=\"name\">%1</td>").arg(p.index);
    for (const std::string& v : p.values)
      html += QStringLiteral("<td class=\"link\"><code>%1</code></td>").arg(html_escape(pretty(v)));
    for (const std::string& s : batch.scenarios) {
      int n = 0, ok = 0;
      for (const SweepRow& r : batch.rows) {
        if (r.point != p.index || r.scenario != s) continue;
        ++n;
        ok += r.outcome == "success";
      }
      html += QStringLiteral("<td>%1 · %2</td>").arg(n).arg(ok);
    }
    const auto it = std::find_if(points.begin(), points.end(),
                                 [&](const PointReport& r) { return r.index == p.index; });
    const QString link = QString::fromUtf8(
        QUrl::toPercentEncoding(pretty(p.folder) + QStringLiteral("/report.html"), "/-._~"));
    if (it != points.end() && it->written) {
      html += QStringLiteral("<td class=\"link\"><a href=\"%1\">%2</a></td></tr>\n")
                  .arg(html_escape(link), html_escape(pretty(p.folder)));
    } else {
      html += QStringLiteral("<td class=\"bad\">%1</td></tr>\n")
                  .arg(html_escape(it != points.end() ? it->message : QStringLiteral("no report")));
    }
  }
  html += QStringLiteral("</tbody>\n</table>\n<h2>Metrics against the swept keys</h2>\n");
  if (figures.empty()) html += QStringLiteral("<p>No metric varies over the sweep.</p>\n");
  html += QStringLiteral("<div class=\"grid\">\n");
  for (const Figure& f : figures) {
    const QString src = QString::fromUtf8(QUrl::toPercentEncoding(f.file, "/-._~"));
    html += QStringLiteral(
                "<figure>\n<h3>%1</h3>\n<img src=\"%2\" alt=\"%1\">\n<figcaption>%3</figcaption>"
                "\n</figure>\n")
                .arg(html_escape(f.title), html_escape(src), html_escape(f.caption));
  }
  return html + QStringLiteral("</div>\n</body>\n</html>\n");
}

}  // namespace teleop::report
