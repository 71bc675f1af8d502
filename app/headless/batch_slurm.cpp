#include "batch_slurm.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <algorithm>
#include <cstdio>

#include "batch_plan.h"

namespace teleop::app {

namespace {

constexpr int kDefaultShards = 16;

QString quoted(const QStringList& words) {
  QStringList q;
  for (const QString& w : words) q << shell_quote(w);
  return q.join(QLatin1Char(' '));
}

void write_script(const QString& path, const QString& text) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(text.toUtf8()) < 0) {
    throw BatchInputError((path + ": cannot write").toStdString());
  }
  f.setPermissions(f.permissions() | QFileDevice::ExeOwner | QFileDevice::ExeGroup |
                   QFileDevice::ExeOther);
}

}  // namespace

QString shell_quote(const QString& word) {
  if (!word.isEmpty() &&
      word.contains(QRegularExpression(QStringLiteral("^[A-Za-z0-9_./=:,+-]+$"))))
    return word;
  QString q = word;
  q.replace(QLatin1Char('\''), QStringLiteral("'\\''"));
  return QLatin1Char('\'') + q + QLatin1Char('\'');
}

QStringList shard_arguments(const BatchOptions& b) {
  QStringList a = {QStringLiteral("--headless"),  QStringLiteral("--batch"),
                   QStringLiteral("--scenarios"), b.scenarios,
                   QStringLiteral("--trials"),    b.trials};
  if (b.base_seed) a << QStringLiteral("--seed") << *b.base_seed;
  if (b.duration) a << QStringLiteral("--duration") << *b.duration;
  for (const QString& s : b.sets) a << QStringLiteral("--set") << s;
  for (const QString& s : b.sweeps) a << QStringLiteral("--sweep") << s;
  if (b.sweep_zip) a << QStringLiteral("--sweep-zip");
  for (const QString& d : b.plugin_dirs) a << QStringLiteral("--plugin-path") << d;
  if (!b.claims.isEmpty()) a << QStringLiteral("--claims") << b.claims;
  return a;
}

SlurmScripts slurm_scripts(const BatchOptions& batch, const SlurmOptions& slurm, int shards,
                           const QString& out, const QString& cwd, const QString& exe) {
  const QString n = QString::number(shards), here = out + QStringLiteral("/slurm");
  const QString made =
      QStringLiteral("# Written by teleop-console --slurm (docs/batch.md \"Slurm\"): %1\n")
          .arg(quoted(batch.command));
  SlurmScripts s;
  s.shards = QStringLiteral(
                 "#!/bin/bash\n"
                 "# One array task per shard of the batch: task t runs shard t+1 of %1.\n%2"
                 "#SBATCH --job-name=teleop-batch\n"
                 "#SBATCH --chdir=%3\n"
                 "#SBATCH --output=%4/logs/shard-%a.out\n"
                 "set -u\n"
                 "i=$((SLURM_ARRAY_TASK_ID + 1))\n"
                 "# The CPUs Slurm gave this task (--cpus-per-task, else the node allocation).\n"
                 "cpus=${SLURM_CPUS_PER_TASK:-${SLURM_JOB_CPUS_PER_NODE:-1}}\n"
                 "cpus=${cpus%%[(,]*}\n"
                 "rm -f %5/shards/shard-$i/batch.json  # a failed rerun leaves no stale shard\n"
                 "exec %6 %7 \\\n  --shard \"$i/%1\" --jobs \"$cpus\" --no-report --out "
                 "%5/shards/shard-$i\n")
                 .arg(n, made, shell_quote(cwd), shell_quote(here), shell_quote(out),
                      shell_quote(exe), quoted(shard_arguments(batch)));
  QStringList merge_args = {QStringLiteral("--headless"), QStringLiteral("--merge")};
  QString claims;
  if (!batch.claims.isEmpty()) claims = QStringLiteral(" --claims ") + shell_quote(batch.claims);
  s.merge = QStringLiteral(
                "#!/bin/bash\n"
                "# Merges the shards that finished into the batch folder and writes the "
                "report;\n# the merge names the trials of any shard that failed.\n%1"
                "#SBATCH --job-name=teleop-merge\n"
                "#SBATCH --chdir=%2\n"
                "#SBATCH --output=%3/logs/merge.out\n"
                "set -u\n"
                "shards=()\n"
                "for i in $(seq 1 %4); do\n"
                "  d=%5/shards/shard-$i\n"
                "  if [ -f \"$d/batch.json\" ]; then shards+=(\"$d\"); else\n"
                "    echo \"teleop-console: shard $i/%4 (array task $((i - 1))) wrote no "
                "results\" >&2; fi\n"
                "done\n"
                "if [ ${#shards[@]} -eq 0 ]; then\n"
                "  echo \"teleop-console: no shard finished; rerun with %3/submit.sh\" >&2\n"
                "  exit 1\n"
                "fi\n"
                "exec %6 --headless --merge \"${shards[@]}\" --out %5%7\n")
                .arg(made, shell_quote(cwd), shell_quote(here), n, shell_quote(out),
                     shell_quote(exe), claims);
  const QString opts = slurm.sbatch.isEmpty() ? QString() : quoted(slurm.sbatch) + QLatin1Char(' ');
  s.submit =
      QStringLiteral(
          "#!/bin/bash\n"
          "# submit.sh [TASKS]: submits the shard array (every task, or the array task "
          "ids\n# TASKS, e.g. 1,2 to rerun failed ones) and a merge job that runs after "
          "it.\n%1"
          "set -eu\n"
          "here=%2\n"
          "tasks=${1:-0-%3}\n"
          "array=$(sbatch --parsable --array=\"$tasks\" %4\"$here/shards.sh\")\n"
          "array=${array%%;*}\n"
          "merge=$(sbatch --parsable --dependency=afterany:\"$array\" %4\"$here/merge.sh\")\n"
          "merge=${merge%%;*}\n"
          "echo \"submitted  array job $array (shards: tasks $tasks of 0-%3), merge job "
          "$merge (after the array)\"\n"
          "echo \"results    %5/results.csv and report.html when job $merge ends\"\n"
          "echo \"logs       $here/logs/shard-<task>.out, merge.out\"\n")
          .arg(made, shell_quote(here), QString::number(shards - 1), opts, out);
  return s;
}

int run_slurm_batch(const BatchOptions& batch, const SlurmOptions& slurm) {
  const QString out =
      QFileInfo(batch.out_dir.isEmpty() ? QStringLiteral("results/batch") : batch.out_dir)
          .absoluteFilePath();
  SlurmScripts scripts;
  int shards = 0;
  try {
    if (!batch.shard.isEmpty())
      throw BatchInputError("--slurm makes the shards itself; leave out --shard");
    if (!batch.jobs.isEmpty()) {
      throw BatchInputError(
          "--jobs: with --slurm every task uses the CPUs Slurm gives it; ask for them with "
          "--slurm-opt \"--cpus-per-task=N\"");
    }
    const size_t total = validate_batch(batch);
    shards = static_cast<int>(std::min<size_t>(total, kDefaultShards));
    if (!slurm.shards.isEmpty()) {
      bool ok = false;
      shards = slurm.shards.toInt(&ok);
      if (!ok || shards < 1 || static_cast<size_t>(shards) > total) {
        throw BatchInputError(("--slurm-shards '" + slurm.shards +
                               "': expected an integer from 1 to the number of trials (" +
                               QString::number(total) + ")")
                                  .toStdString());
      }
    }
    if (!slurm.dry_run && QStandardPaths::findExecutable(QStringLiteral("sbatch")).isEmpty()) {
      throw BatchInputError(
          "--slurm: sbatch not found on PATH (Slurm's client commands; Debian: slurm-client); "
          "--slurm-dry-run prints the job scripts");
    }
    scripts = slurm_scripts(batch, slurm, shards, out, QDir::currentPath(),
                            QCoreApplication::applicationFilePath());
    if (slurm.dry_run) {
      std::printf("# %s/slurm/shards.sh\n%s\n# %s/slurm/merge.sh\n%s\n# %s/slurm/submit.sh\n%s",
                  qPrintable(out), qPrintable(scripts.shards), qPrintable(out),
                  qPrintable(scripts.merge), qPrintable(out), qPrintable(scripts.submit));
      return 0;
    }
    if (!QDir().mkpath(out + QStringLiteral("/slurm/logs")) ||
        !QDir().mkpath(out + QStringLiteral("/shards"))) {
      throw BatchInputError((out + ": cannot create").toStdString());
    }
    write_script(out + QStringLiteral("/slurm/shards.sh"), scripts.shards);
    write_script(out + QStringLiteral("/slurm/merge.sh"), scripts.merge);
    write_script(out + QStringLiteral("/slurm/submit.sh"), scripts.submit);
  } catch (const std::exception& e) {
    print_console_error(QStringLiteral("error: ") + QString::fromStdString(e.what()));
    return 2;
  }
  QProcess submit;
  submit.setProcessChannelMode(QProcess::ForwardedChannels);
  submit.start(QStringLiteral("/bin/bash"), {out + QStringLiteral("/slurm/submit.sh")});
  if (!submit.waitForFinished(120000) || submit.exitStatus() != QProcess::NormalExit ||
      submit.exitCode() != 0) {
    print_console_error(
        QStringLiteral("error: submitting with %1/slurm/submit.sh failed").arg(out));
    return 1;
  }
  return 0;
}

}  // namespace teleop::app
