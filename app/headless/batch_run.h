#pragma once
/// \file Batch mode: seeded trials of several scenarios on worker threads, then results.csv,
/// timing.csv, summary.json, batch.json and the report; and --merge of shard folders
/// (docs/batch.md).
#include <QString>
#include <QStringList>
#include <optional>
#include <string>
#include <vector>

#include "batch_claims.h"
#include "batch_results.h"
#include "batch_summary.h"

namespace teleop::app {

/// Options of `--headless --batch` (from the command line, unvalidated).
struct BatchOptions {
  QString scenarios;  ///< --scenarios A,B,...
  QString trials = QStringLiteral("1");
  QString jobs;                      ///< empty: one per hardware thread
  QString out_dir;                   ///< empty: results/batch
  QString shard;                     ///< empty: the whole list
  std::optional<QString> base_seed;  ///< --seed (default 1)
  std::optional<QString> duration;   ///< --duration
  QStringList sets;                  ///< --set overrides
  QStringList sweeps;                ///< --sweep KEY=V1,V2,... (docs/batch.md "Sweeps")
  bool sweep_zip = false;            ///< --sweep-zip: pair the lists instead of multiplying
  QStringList plugin_dirs;
  QString claims;     ///< --claims FILE | none; empty: every installed claims file that applies
  QString keep_logs;  ///< --keep-logs reduced | all; empty: reduced (kReducedLogDecimation)
  bool quiet = false;
  bool report = true;   ///< false: --no-report (e.g. the shards of a Slurm batch)
  QStringList command;  ///< the full command line, for batch.json
};

/// Per-trial log decimation of `--keep-logs reduced` (the default): log.csv and trace.csv keep
/// every 10th tick (100 Hz at the 1 kHz control rate), about 1 MB per 30 s trial.
inline constexpr int kReducedLogDecimation = 10;

/// Runs a batch. Returns 0 when every trial ran (whatever its outcome), 1 when a trial had
/// outcome "error" or the batch was interrupted (SIGINT), 2 on bad input (nothing written).
int run_batch(const BatchOptions& options);

/// Checks a batch as run_batch() does before its first trial (plugins, scenarios, overrides,
/// sweep, claims) and returns the number of trials of the whole (unsharded) batch. Throws
/// BatchInputError (or ClaimsError) with the message run_batch() would print.
size_t validate_batch(const BatchOptions& options);

/// Options of `--merge DIR... --out OUT`.
struct MergeOptions {
  QStringList inputs;
  QString out_dir;
  QString claims;  ///< as BatchOptions::claims
  bool quiet = false;
  bool report = true;  ///< false: --no-report
  QStringList command;
};

/// Merges batch output folders (shards) into `out_dir`. Returns 0, 1 (a trial with outcome
/// "error"), or 2 (mismatched or overlapping inputs; nothing written).
int run_merge(const MergeOptions& options);

/// The claims files a batch of `stems` checks: `option` "none" gives none; a path or a bare name
/// (looked up in the installed claims folder, resource_dir()/claims) gives that file, which must
/// name only scenarios of the batch; empty gives every installed claims file that applies.
/// Throws ClaimsError or BatchInputError.
std::vector<ClaimSet> find_claims(const QString& option, const std::vector<std::string>& stems);

/// Writes results.csv, timing.csv and summary.json of `results` (sorted here) into `dir`, with
/// the outcome of every claim of `claims`; prints the claims unless `quiet`. With an active
/// `sweep`, the tables of `dir` cover every point (sweep columns, summary grouped by point) and
/// each point's folder gets its own tables as an unswept batch would write them; claims are
/// checked per point.
void write_batch_tables(const QString& dir, const BatchInfo& info,
                        std::vector<TrialResult>& results, const std::vector<ClaimSet>& claims,
                        bool quiet, const Sweep& sweep = {});

/// The folder of a trial: `out`/[points/point-<p>/]trials/<stem>/seed-<seed>.
QString trial_folder(const QString& out, const Sweep& sweep, int point, const QString& stem,
                     std::uint64_t seed);

/// Runs teleop-report on `dir` and warns on stderr when it is missing or fails (unless quiet).
void make_report(const QString& dir, bool quiet);

/// Prints "teleop-console: <text>" on stderr.
void print_console_error(const QString& text);

}  // namespace teleop::app
