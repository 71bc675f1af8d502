#pragma once
/// \file report.html: a self-contained page (inline CSS, relative image paths, no JavaScript)
/// with the batch manifest, the paper-vs-ours table, handwriting metrics, the figures and a
/// per-trial table. Every text that comes from an input file is HTML-escaped.
#include <QString>
#include <string>

#include "batch_data.h"
#include "report_figures.h"

namespace teleop::report {

/// `text` with & < > " ' replaced by entities.
QString html_escape(const QString& text);

/// The report's CSS (shared by the sweep report).
QString report_style();

/// The complete HTML page for `batch` and its `figures`.
QString render_html(const Batch& batch, const ReportFigures& figures);

/// Writes render_html() to `path` (UTF-8). Throws ReportError if it cannot be written.
void write_html(const Batch& batch, const ReportFigures& figures, const std::string& path);

}  // namespace teleop::report
