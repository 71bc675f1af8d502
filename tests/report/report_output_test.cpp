// The output of teleop-report: HTML escaping, and (with TELEOP_REPORT_BATCH set, after the CLI
// test ran the report on the fixture) every <img> of report.html is a real, non-trivial PNG.
#include <gtest/gtest.h>

#include <QFile>
#include <QRegularExpression>
#include <QString>
#include <cstdlib>

#include "batch_data.h"
#include "html_report.h"
#include "plausible_png.h"
#include "report_figures.h"

using namespace teleop::report;

TEST(Html, EscapesMarkupFromFiles) {
  EXPECT_EQ(html_escape(QStringLiteral("<a href=\"x\">&'</a>")),
            QStringLiteral("&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;"));
}

TEST(Html, ScenarioNamesAndVersionAreEscapedEverywhere) {
  Batch b;
  b.dir = "/tmp/batch<1>";
  b.manifest.scenarios = {"A-<script>alert(1)</script>"};
  b.manifest.version = "0.1<b>";
  TrialResult r;
  r.scenario = b.manifest.scenarios[0];
  r.outcome = "success";
  r.metrics["md_N"] = 1.0;
  r.metrics["hw_<i>"] = 0.5;
  b.results.push_back(r);
  b.metric_columns = {"md_N", "hw_<i>"};
  ReportFigures f;
  f.missing.push_back(QStringLiteral("force <figure>"));
  const QString html = render_html(b, f);
  EXPECT_FALSE(html.contains(QStringLiteral("<script>")));
  EXPECT_FALSE(html.contains(QStringLiteral("<b>")));
  EXPECT_FALSE(html.contains(QStringLiteral("<i>")));
  EXPECT_FALSE(html.contains(QStringLiteral("<figure>\n<h3>force")));
  EXPECT_TRUE(html.contains(QStringLiteral("A-&lt;script&gt;")));
  EXPECT_TRUE(html.contains(QStringLiteral("Handwriting")));
  EXPECT_TRUE(html.contains(QStringLiteral("href=\"trials/A-%3Cscript%3E")));
}

TEST(Html, NoHandwritingSectionWithoutHwColumns) {
  Batch b;
  b.metric_columns = {"md_N"};
  EXPECT_FALSE(render_html(b, {}).contains(QStringLiteral("<h2>Handwriting")));
}

TEST(ReportImages, EveryImageIsAPlausiblePng) {
  const char* batch = std::getenv("TELEOP_REPORT_BATCH");
  if (!batch) GTEST_SKIP() << "TELEOP_REPORT_BATCH not set (run through ctest)";
  const QString dir = QString::fromUtf8(batch);
  QFile file(dir + QStringLiteral("/report.html"));
  ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << "no report.html in " << batch;
  const QString html = QString::fromUtf8(file.readAll());
  const QRegularExpression img(QStringLiteral("<img src=\"([^\"]+)\""));
  int images = 0;
  for (auto it = img.globalMatch(html); it.hasNext();) {
    const QString src = it.next().captured(1);
    SCOPED_TRACE(src.toStdString());
    EXPECT_FALSE(src.startsWith('/')) << "image paths must be relative";
    QFile png(dir + '/' + src);
    ASSERT_TRUE(png.open(QIODevice::ReadOnly));
    EXPECT_TRUE(png.read(8).startsWith("\x89PNG\r\n\x1a\n"));
    test::expect_plausible_png(dir + '/' + src);
    ++images;
  }
  const char* min_images = std::getenv("TELEOP_REPORT_MIN_IMAGES");
  const int expected = min_images ? std::atoi(min_images) : 1;
  EXPECT_GE(images, expected);
}
