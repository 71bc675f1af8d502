#include "report_tool.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>

namespace teleop::app {

QStringList report_tool_candidates() {
  const QString env = qEnvironmentVariable("TELEOP_REPORT_TOOL");
  if (!env.isEmpty()) return {env};
  const QDir exe_dir(QCoreApplication::applicationDirPath());
  return {exe_dir.filePath(QStringLiteral("teleop-report")),
          QDir::cleanPath(exe_dir.filePath(QStringLiteral("../lib/teleop-console/teleop-report")))};
}

bool run_report_tool(const QString& dir, bool quiet, QString& why) {
  const QStringList candidates = report_tool_candidates();
  QString tool;
  for (const QString& c : candidates) {
    const QFileInfo fi(c);
    if (fi.isFile() && fi.isExecutable()) {
      tool = c;
      break;
    }
  }
  if (tool.isEmpty()) {
    why = QStringLiteral("teleop-report not found (tried %1)").arg(candidates.join(", "));
    return false;
  }
  QProcess p;
  p.setProcessChannelMode(quiet ? QProcess::ForwardedErrorChannel : QProcess::ForwardedChannels);
  if (quiet) p.setStandardOutputFile(QProcess::nullDevice());
  p.start(tool, {dir});
  if (!p.waitForStarted(10000)) {
    why = QStringLiteral("%1: cannot start: %2").arg(tool, p.errorString());
    return false;
  }
  // A swept batch has one report per point folder besides its own (docs/batch.md "Sweeps").
  const auto points = QDir(dir + QStringLiteral("/points"))
                          .entryList({QStringLiteral("point-*")}, QDir::Dirs)
                          .size();
  const int seconds = 120 + 60 * static_cast<int>(points);
  if (!p.waitForFinished(seconds * 1000)) {
    p.kill();
    p.waitForFinished(5000);
    why = QStringLiteral("%1 %2: timed out after %3 s").arg(tool, dir).arg(seconds);
    return false;
  }
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    why = QStringLiteral("%1 %2: failed (exit code %3)").arg(tool, dir).arg(p.exitCode());
    return false;
  }
  return true;
}

}  // namespace teleop::app
