#pragma once
/// \file batch.json: the manifest of a batch or merge output folder (command line, scenario
/// files with size and sha256, overrides, the trial list). --merge reads it to check that the
/// folders it combines belong to the same batch (QtCore).
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

#include "batch_plan.h"
#include "batch_sweep.h"

namespace teleop::app {

/// A scenario file as recorded in batch.json.
struct ManifestScenario {
  QString stem;
  QString token;
  QString path;  ///< absolute
  qint64 size = 0;
  QString sha256;  ///< hex
};

/// The content of batch.json.
struct Manifest {
  QString kind = QStringLiteral("batch");  ///< "batch" or "merge"
  QStringList command;                     ///< the exact command line
  QString version;
  std::vector<ManifestScenario> scenarios;
  int trials = 0;
  std::uint64_t base_seed = 1;
  std::optional<QString> shard;  ///< "i/n"
  int jobs = 1;
  QString logs = QStringLiteral("all");  ///< --keep-logs: "reduced" (every 10th tick) or "all"
  QStringList overrides;  ///< duration and --set overrides, in order (the seed is per trial)
  Sweep sweep;            ///< --sweep points (inactive: none)
  std::vector<PlannedTrial> trial_list;  ///< of this folder (scenario_index, trial, seed)
  QStringList merged_from;               ///< input folders of a merge
};

/// Describes a scenario file (size and sha256 of its bytes); throws BatchInputError when it
/// cannot be read.
ManifestScenario describe_scenario(const BatchScenario& s);

/// Writes `m` as `path` (indented JSON); throws std::runtime_error.
void write_manifest(const QString& path, const Manifest& m);

/// Reads `path`; throws BatchInputError naming the file when it is missing or malformed.
Manifest read_manifest(const QString& path);

}  // namespace teleop::app
