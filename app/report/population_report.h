#pragma once
/// \file The population part of the report (issue 17): prepares the distribution, paired and
/// outcome figures from a batch (trial k of every scenario is operator k, paired by seed) and
/// writes them. Batches without claims still get the distributions and outcome counts (with
/// the paper's built-in values for A/B/C/freehand); the paired views come from the claims.
#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "batch_data.h"
#include "population_figures.h"
#include "report_figures.h"

namespace teleop::report {

/// A scenario's label in the population figures: the claims' short name when the stem starts
/// with it ("A" for "A-measured-feedback"), else the stem when it is short ("freehand"), else
/// the short name. Without claims: the letter of an A-/B-/C- stem when no other scenario of
/// the batch has it, else the stem broken after '-' into lines of at most 12 characters.
QString population_label(const Batch& batch, const std::string& stem);

/// " Scenarios: A = A-measured-feedback, ..." for the labels that are not the stem (a stem
/// broken into lines counts as the stem), for captions; empty if every label is its stem.
QString label_key(const Batch& batch);

/// The paper's value of `metric` for `stem`: the claims' reference if any claims entry has
/// one, else the built-in paper table (MD, Δf̄ and peak of A/B/C, the freehand human's mean and
/// peak, MD = Δf̄ = 0), else nullopt.
std::optional<double> paper_reference(const Batch& batch, const std::string& stem,
                                      const std::string& metric);

/// The distribution panels (MD, Δf̄, peak f_e,z), one column per scenario with trials; panels
/// of metrics no trial has are left out.
std::vector<StripPanel> distribution_panels(const Batch& batch);

/// The operators (seeds) that have `c.metric` in both scenarios of `c`: left = c.other,
/// right = c.scenario.
PairedView paired_view(const Batch& batch, const PairedComparison& c);

/// The paired comparisons of all claims entries, without duplicates.
std::vector<PairedComparison> paired_comparisons(const Batch& batch);

/// Writes the population figures into `batch.dir`/figures (which must exist) and records them
/// (or why they are missing) in `out`.
void write_population_figures(const Batch& batch, ReportFigures& out);

}  // namespace teleop::report
