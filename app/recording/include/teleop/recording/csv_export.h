#pragma once
/// \file CSV export of an HDF5 episode, PlotJuggler-friendly: one time column `t` (from
/// `/raw/t`), then one column per signal component named `raw/<dataset>/<component>`
/// (`raw/p_h/x`, `raw/stylus_q/qw`, `raw/events`), one row per tick. The columns are the
/// `/raw/` fields of the tick table (tick_fields.h), in dataset-name order.
#include <string>

namespace teleop::h5 {

/// Writes `/raw/` of `episode` to `csv`; returns the number of rows. Throws ConfigError naming
/// the file (and the dataset) when the episode is unreadable, std::runtime_error when `csv`
/// cannot be written.
long long export_csv(const std::string& episode, const std::string& csv);

}  // namespace teleop::h5
