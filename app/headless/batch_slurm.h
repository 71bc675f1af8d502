#pragma once
/// \file `--batch ... --slurm`: runs a batch on a Slurm cluster as a job array, one array task
/// per shard, and a merge job that runs after the whole array and writes the merged tables and
/// the report (docs/batch.md "Slurm"). The scripts are written to OUT/slurm/; reruns of failed
/// tasks use the same scripts (OUT/slurm/submit.sh TASKS). QtCore only.
#include <QString>
#include <QStringList>

#include "batch_run.h"

namespace teleop::app {

/// The Slurm part of the command line.
struct SlurmOptions {
  QString shards;        ///< --slurm-shards N (empty: the default)
  QStringList sbatch;    ///< --slurm-opt "...", split into sbatch arguments
  bool dry_run = false;  ///< --slurm-dry-run: print the scripts, write and submit nothing
};

/// The three scripts of a Slurm batch, as text.
struct SlurmScripts {
  QString shards;  ///< the array job: one shard per task
  QString merge;   ///< the merge job
  QString submit;  ///< `submit.sh [TASKS]`: sbatch of the array (or of TASKS) and the merge
};

/// Single-quotes `word` for a POSIX shell.
QString shell_quote(const QString& word);

/// The command line of shard `$i` of `batch` (without --out, --shard and --jobs, which the
/// script adds), as arguments.
QStringList shard_arguments(const BatchOptions& batch);

/// The scripts for `batch` split into `shards` shards, output folder `out` (absolute), run from
/// `cwd` by the console executable `exe`.
SlurmScripts slurm_scripts(const BatchOptions& batch, const SlurmOptions& slurm, int shards,
                           const QString& out, const QString& cwd, const QString& exe);

/// Checks the batch, writes OUT/slurm/{shards,merge,submit}.sh and runs submit.sh (or, with
/// --slurm-dry-run, prints the scripts). Returns 0 when submitted, 1 when sbatch failed, 2 on
/// bad input (nothing written or submitted).
int run_slurm_batch(const BatchOptions& batch, const SlurmOptions& slurm);

}  // namespace teleop::app
