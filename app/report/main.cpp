/// \file teleop-report BATCH_DIR: reads a batch written by `teleop-console --headless --batch`
/// (results.csv, summary.json, trials/) and writes BATCH_DIR/report.html and
/// BATCH_DIR/figures/*.png. Exit 0 on success, 2 on unreadable or malformed input (the message
/// names the file and line). Runs without a display: the Qt platform is `offscreen` unless
/// QT_QPA_PLATFORM is set.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "batch_data.h"
#include "html_report.h"
#include "report_error.h"
#include "report_figures.h"
#include "sweep_report.h"

namespace {

constexpr const char* kUsage =
    "usage: teleop-report BATCH_DIR\n"
    "Writes BATCH_DIR/report.html and BATCH_DIR/figures/*.png from the batch's results.csv,\n"
    "summary.json and trials/<scenario>/seed-<seed>/{log,trace}.csv (docs/report.md).\n"
    "Exit status: 0 report written, 2 bad input or usage.\n";

/// Qt's messages to stderr, minus the offscreen platform's harmless note that XDG_RUNTIME_DIR is
/// unset (usual on CI), which would read like a problem with the batch.
void quiet_qt_messages(QtMsgType type, const QMessageLogContext& context, const QString& text) {
  if (text.startsWith(QStringLiteral("QStandardPaths: XDG_RUNTIME_DIR"))) return;
  std::fprintf(stderr, "%s\n", qFormatLogMessage(type, context, text).toLocal8Bit().constData());
}

int run_batch(const std::string& dir) {
  using namespace teleop::report;
  const Batch batch = read_batch(dir);
  for (const std::string& warning : batch.warnings) {
    std::fprintf(stderr, "teleop-report: warning: %s\n", warning.c_str());
  }
  const ReportFigures figures = write_figures(batch);
  for (const QString& problem : figures.problems) {
    std::fprintf(stderr, "teleop-report: warning: %s\n", problem.toUtf8().constData());
  }
  for (const QString& missing : figures.missing) {
    std::fprintf(stderr, "teleop-report: figure missing: %s\n", missing.toUtf8().constData());
  }
  const std::string html = dir + "/report.html";
  write_html(batch, figures, html);
  std::printf("report  %s (%zu figures, %zu missing)\n", html.c_str(), figures.figures.size(),
              figures.missing.size());
  return 0;
}

// A swept batch: each point's own report (its folder is an unswept batch), then the page of
// metrics against the swept keys.
int run_sweep(const std::string& dir) {
  using namespace teleop::report;
  const SweepBatch batch = read_sweep_batch(dir);
  std::vector<PointReport> points;
  for (const SweepPoint& p : batch.points) {
    PointReport r{p.index, false, {}};
    try {
      run_batch(dir + "/" + p.folder);
      r.written = true;
    } catch (const std::exception& e) {
      r.message = QString::fromUtf8(e.what());
      std::fprintf(stderr, "teleop-report: warning: point %d: %s\n", p.index, e.what());
    }
    points.push_back(r);
  }
  const std::vector<Figure> figures = write_sweep_figures(batch);
  const std::string html = dir + "/report.html";
  QFile file(QString::fromStdString(html));
  const QByteArray bytes = render_sweep_html(batch, figures, points).toUtf8();
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(bytes) != bytes.size())
    throw ReportError(html, 0, "cannot write");
  std::printf("report  %s (%zu sweep figures, %zu point reports)\n", html.c_str(), figures.size(),
              points.size());
  return 0;
}

int run(const std::string& dir) {
  if (!QDir(QString::fromStdString(dir)).exists()) {
    throw teleop::report::ReportError(dir, 0, "no such directory");
  }
  return teleop::report::is_sweep_batch(dir) ? run_sweep(dir) : run_batch(dir);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (argc != 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (std::getenv("QT_QPA_PLATFORM") == nullptr) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  qInstallMessageHandler(quiet_qt_messages);
  QApplication app(argc, argv);  // QCustomPlot is a QWidget
  try {
    return run(argv[1]);
  } catch (const teleop::report::ReportError& e) {
    std::fprintf(stderr, "teleop-report: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-report: error: %s\n", e.what());
    return 2;
  }
}
