#pragma once
/// \file The population sections of report.html (issue 17), as HTML fragments (escaped): the
/// claims checked by the batch, and the traits of its simulated operators.
#include <QString>
#include <optional>

#include "batch_data.h"

namespace teleop::report {

/// A claim's value next to its bound: 4 significant digits, more if needed to tell the two
/// apart (20.05 vs 20); an em dash if absent.
QString format_claim_number(std::optional<double> value, std::optional<double> other = {});

/// The claims section body: per claims entry a heading with the met count, the scenarios'
/// short names and a table (claim, value, bound, n, met / not met); empty if there are none.
QString claims_tables(const Batch& batch);

/// Per drawn trait (results.csv traits.* columns) the median, min and max over the batch's
/// operators (one per seed), in display units; empty if there are no trait columns.
QString population_table(const Batch& batch);

}  // namespace teleop::report
