#include "html_report.h"

#include <QFile>
#include <QFileInfo>
#include <QUrl>
#include <algorithm>
#include <iterator>
#include <utility>

#include "html_population.h"
#include "html_tables.h"
#include "report_error.h"

namespace teleop::report {
namespace {

const char* const kStyle = R"css(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #222;
       max-width: 1320px; margin: 2em auto; padding: 0 1.2em; line-height: 1.45; }
h1 { font-size: 1.7em; margin-bottom: 0.1em; }
h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
h3 { font-size: 1.05em; margin: 1.4em 0 0.3em; }
p.sub { color: #666; margin-top: 0; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }
th, td { padding: 0.3em 0.6em; border-bottom: 1px solid #e2e2e2; }
thead th { background: #f3f3f3; border-bottom: 1.5px solid #999; text-align: center; }
table.manifest th { text-align: left; background: none; color: #555; font-weight: normal; }
table.data td { text-align: right; font-variant-numeric: tabular-nums; }
table.data td.name { text-align: left; font-weight: bold; white-space: nowrap; }
table.data td.link { text-align: left; }
td.paper { color: #555; background: #f8f8f4; }
td.bad { color: #b00020; font-weight: bold; }
tr.reference td { color: #555; font-style: italic; }
tr.rep td { background: #eef6f1; }
span.iqr { color: #777; font-size: 0.9em; }
span.tag { font-size: 0.8em; color: #2b6e4a; }
figure { margin: 1.2em 0 2em; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; margin-top: 0.4em; }
ul.missing li { color: #8a5a00; }
code { background: #f3f3f3; padding: 0 0.2em; }
table.claims td.claim { text-align: left; max-width: 52em; }
table.claims td.met, table.claims td.notmet { text-align: left; white-space: nowrap;
                                              font-weight: bold; }
td.met, span.met { color: #1b6e3c; }
td.notmet, span.notmet { color: #b00020; }
tr.notmet td { background: #fdf0f2; }
table.data td.unit { text-align: left; color: #555; }
div.grid figure { display: inline-block; width: 48%; vertical-align: top; margin: 0.6em 0.5%; }
)css";

QString list_items(const std::vector<QString>& items) {
  QString html = QStringLiteral("<ul class=\"missing\">\n");
  for (const QString& item : items) html += QStringLiteral("<li>%1</li>\n").arg(html_escape(item));
  return html + QStringLiteral("</ul>\n");
}

}  // namespace

QString report_style() { return QString::fromUtf8(kStyle); }

QString html_escape(const QString& text) {
  static const std::pair<char16_t, QLatin1StringView> kEntities[] = {
      {u'&', QLatin1StringView("&amp;")},
      {u'<', QLatin1StringView("&lt;")},
      {u'>', QLatin1StringView("&gt;")},
      {u'"', QLatin1StringView("&quot;")},
      {u'\'', QLatin1StringView("&#39;")}};
  QString out;
  out.reserve(text.size());
  for (const QChar c : text) {
    const auto* e = std::find_if(std::begin(kEntities), std::end(kEntities),
                                 [c](const auto& entity) { return entity.first == c.unicode(); });
    if (e != std::end(kEntities))
      out += e->second;
    else
      out += c;
  }
  return out;
}

QString render_html(const Batch& batch, const ReportFigures& figures) {
  const QString name = html_escape(QFileInfo(QString::fromStdString(batch.dir)).fileName());
  QString html = QStringLiteral(
                     "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>Teleop Console batch report %1</title>\n<style>%2</style>\n"
                     "</head>\n<body>\n")
                     .arg(name, QString::fromUtf8(kStyle));
  html += QStringLiteral(
              "<h1>Teleop Console: batch report</h1>\n<p class=\"sub\">Batch <code>%1</code>. "
              "Safe haptic teleoperation of admittance-controlled robots with virtualization of "
              "the force feedback (Pagliara, Ferrentino, Chiacchio, Russo): our batch next to "
              "the paper's experiment.</p>\n")
              .arg(name);
  html += QStringLiteral("<h2>Batch</h2>\n") + manifest_table(batch);
  const QString claims = claims_tables(batch);
  if (!claims.isEmpty() || !batch.warnings.empty()) {
    html += QStringLiteral(
        "<h2>Claims</h2>\n<p>The paper's claims checked by the batch over its operators "
        "(trial k of every scenario is operator k): a claims file (docs/batch.md) states each "
        "claim as a statistic over the trials and a bound; <code>summary.json</code> has the "
        "values.</p>\n");
    html += claims;
    if (!batch.warnings.empty()) {
      std::vector<QString> items;
      for (const std::string& w : batch.warnings) items.push_back(QString::fromStdString(w));
      html += QStringLiteral("<h3>Claims in summary.json that could not be read</h3>\n") +
              list_items(items);
    }
  }
  html += QStringLiteral(
      "<h2>Paper vs ours</h2>\n<p>Ours: median <span class=\"iqr\">[first quartile, third "
      "quartile]</span> over the trials of each scenario. MD = |mean board-normal force − "
      "freehand mean|, Δf̄ = |peak board-normal force − freehand peak|, both against the "
      "paper's human reference (−7.25 N, −12.16 N). Paper attempts: how many attempts the "
      "authors needed before a success.</p>\n");
  html += comparison_table(batch);
  const QString hw = handwriting_table(batch);
  if (!hw.isEmpty()) {
    html += QStringLiteral(
                "<h2>Handwriting</h2>\n<p>Quality of the chalk trace against the intended "
                "strokes, median <span class=\"iqr\">[Q1, Q3]</span>.</p>\n") +
            hw;
  }
  const QString population = population_table(batch);
  if (!population.isEmpty()) html += QStringLiteral("<h2>Operators</h2>\n") + population;
  html += QStringLiteral("<h2>Figures</h2>\n");
  for (const Figure& f : figures.figures) {
    const QString src = QString::fromUtf8(QUrl::toPercentEncoding(f.file, "/-._~"));
    html += QStringLiteral(
                "<figure>\n<h3>%1</h3>\n<img src=\"%2\" alt=\"%1\">\n<figcaption>%3</figcaption>"
                "\n</figure>\n")
                .arg(html_escape(f.title), html_escape(src), html_escape(f.caption));
  }
  if (!figures.missing.empty()) {
    html += QStringLiteral("<h3>Figures not drawn</h3>\n") + list_items(figures.missing);
  }
  if (!figures.problems.empty()) {
    html += QStringLiteral("<h3>Trial files that could not be used</h3>\n") +
            list_items(figures.problems);
  }
  html += QStringLiteral("<h2>Trials</h2>\n") + trials_table(batch, figures);
  html += QStringLiteral("</body>\n</html>\n");
  return html;
}

void write_html(const Batch& batch, const ReportFigures& figures, const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    throw ReportError(path, 0, "cannot write: " + file.errorString().toStdString());
  }
  const QByteArray bytes = render_html(batch, figures).toUtf8();
  if (file.write(bytes) != bytes.size() || !file.flush()) {
    throw ReportError(path, 0, "write failed: " + file.errorString().toStdString());
  }
}

}  // namespace teleop::report
