#pragma once
/// \file Runs the external report generator, `teleop-report DIR` (writes DIR/report.html and
/// DIR/figures/*.png), after a batch or a merge (QtCore).
#include <QString>
#include <QStringList>

namespace teleop::app {

/// Candidate locations of teleop-report, in order: $TELEOP_REPORT_TOOL (if set, the only
/// candidate), <exe dir>/teleop-report (build tree: build/<preset>/bin),
/// <exe dir>/../lib/teleop-console/teleop-report (installed).
QStringList report_tool_candidates();

/// Runs the first existing, executable candidate on `dir` (timeout 120 s, plus 60 s per sweep
/// point folder); its stderr is passed
/// through, its stdout too unless `quiet`. Returns true on exit code 0; otherwise false with
/// `why` naming what was tried or how it failed. Results stay valid either way: the caller only
/// warns.
bool run_report_tool(const QString& dir, bool quiet, QString& why);

}  // namespace teleop::app
