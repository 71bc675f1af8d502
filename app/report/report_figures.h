#pragma once
/// \file Chooses the trials each figure shows and writes every figure of the report into
/// <batch>/figures/. Problems with trial folders (missing, unreadable, malformed) never stop
/// the report: they are recorded, and the figures that need them are listed as missing.
#include <QString>
#include <map>
#include <string>
#include <vector>

#include "batch_data.h"

namespace teleop::report {

/// A written figure: its path relative to the batch directory and its caption (plain text).
struct Figure {
  QString file;     ///< e.g. "figures/force-C-virtual-feedback-saturation.png"
  QString title;    ///< short heading
  QString caption;  ///< what it shows and how the trials were chosen
};

/// Everything the HTML needs to know about the figures.
struct ReportFigures {
  std::vector<Figure> figures;
  std::vector<QString> missing;   ///< "figure: reason", one per figure not written
  std::vector<QString> problems;  ///< trial files that could not be used, with file:line
  std::map<std::string, const TrialResult*> representative;  ///< by scenario stem
};

/// The representative trial of a scenario: the success trial whose md_N is closest to the
/// scenario's median md_N; else the first trial; nullptr if the scenario has no trials.
const TrialResult* choose_representative(const Batch& batch, const std::string& stem);

/// Writes all figures into `batch.dir`/figures (creating it). Throws ReportError only if the
/// figures folder cannot be created.
ReportFigures write_figures(const Batch& batch);

/// `text` reduced to [A-Za-z0-9._-] (others become '_'), for file names.
QString file_safe(const std::string& text);

}  // namespace teleop::report
