// --merge: combines batch output folders (typically the shards of one batch) into one.
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "batch_manifest.h"
#include "batch_run.h"

namespace fs = std::filesystem;

namespace teleop::app {

namespace {

// A trial's identity in a batch: scenario stem, sweep point, seed.
using TrialKey = std::tuple<std::string, int, std::uint64_t>;

struct Input {
  QString dir;
  Manifest manifest;
  std::vector<ResultsRow> rows;
  std::map<int, std::vector<std::string>> columns;  // point -> results.csv metric columns
  std::map<TrialKey, std::optional<double>> wall;
};

QString file_in(const QString& dir, const char* name) {
  return QDir(dir).filePath(QString::fromLatin1(name));
}

std::string read_input(const QString& path) {
  try {
    return read_text_file(path.toStdString());
  } catch (const std::exception& e) {
    throw BatchInputError(e.what());
  }
}

// Reads a folder's tables; with a sweep, those of each point folder (unswept format).
Input read_input_dir(const QString& dir) {
  Input in;
  in.dir = dir;
  in.manifest = read_manifest(file_in(dir, "batch.json"));
  const Sweep& sweep = in.manifest.sweep;
  try {
    for (int p = 0; p < sweep.point_count(); ++p) {
      const QString at = QDir(dir).filePath(QString::fromStdString(point_folder(sweep, p)));
      const QString results = file_in(at, "results.csv"), timing = file_in(at, "timing.csv");
      const std::string table = read_input(results);
      in.columns[p] = results_csv_metric_columns(table);
      for (ResultsRow& row : parse_results_csv(table, results.toStdString())) {
        row.point = p;
        in.rows.push_back(row);
      }
      for (auto& [key, w] : parse_timing_csv(read_input(timing), timing.toStdString())) {
        in.wall[{key.first, p, key.second}] = w;
      }
    }
  } catch (const BatchInputError&) {
    throw;
  } catch (const std::exception& e) {
    throw BatchInputError(e.what());
  }
  return in;
}

QStringList stems_of(const Manifest& m) {
  QStringList s;
  for (const auto& x : m.scenarios) s << x.stem;
  return s;
}

// Refuses inputs that are not slices of the same batch.
void check_compatible(const Input& a, const Input& b) {
  const QString fa = file_in(a.dir, "batch.json"), fb = file_in(b.dir, "batch.json");
  auto refuse = [&](const QString& what, const QString& va, const QString& vb) {
    throw BatchInputError(QStringLiteral("cannot merge: %1 and %2 have different %3 (%4 vs %5)")
                              .arg(fa, fb, what, va, vb)
                              .toStdString());
  };
  const QString sa = stems_of(a.manifest).join(','), sb = stems_of(b.manifest).join(',');
  if (sa != sb) refuse(QStringLiteral("scenario lists"), sa, sb);
  if (a.manifest.trials != b.manifest.trials) {
    refuse(QStringLiteral("trial counts"), QString::number(a.manifest.trials),
           QString::number(b.manifest.trials));
  }
  if (a.manifest.base_seed != b.manifest.base_seed) {
    refuse(QStringLiteral("base seeds"), QString::number(a.manifest.base_seed),
           QString::number(b.manifest.base_seed));
  }
  const QString oa = a.manifest.overrides.join(' '), ob = b.manifest.overrides.join(' ');
  if (oa != ob) refuse(QStringLiteral("overrides"), oa, ob);
  const auto sweep_text = [](const Sweep& s) {
    QString t = s.zip ? QStringLiteral("zip") : QStringLiteral("product");
    for (int p = 0; p < s.point_count(); ++p)
      t += " [" + QString::fromStdString(s.describe(p)) + "]";
    return s.active() ? t : QStringLiteral("none");
  };
  const QString wa = sweep_text(a.manifest.sweep), wb = sweep_text(b.manifest.sweep);
  if (wa != wb) refuse(QStringLiteral("sweeps"), wa, wb);
  for (size_t i = 0; i < a.manifest.scenarios.size(); ++i) {
    const auto &x = a.manifest.scenarios[i], &y = b.manifest.scenarios[i];
    if (x.sha256 != y.sha256) refuse(QStringLiteral("%1 files").arg(x.stem), x.sha256, y.sha256);
  }
}

// Appends the numbers and nulls of `v` under `key` (an object's members as "key.member").
void flatten(const std::string& key, const QJsonValue& v, std::vector<MetricEntry>& out) {
  if (v.isDouble()) out.emplace_back(key, v.toDouble());
  if (v.isNull()) out.emplace_back(key, std::nullopt);
  if (!v.isObject()) return;
  const QJsonObject o = v.toObject();
  for (auto it = o.begin(); it != o.end(); ++it)
    flatten((key.empty() ? "" : key + ".") + it.key().toStdString(), it.value(), out);
}

// A trial's metrics as metric_entries() gives them in memory, read from its metrics.json.
// QJsonObject orders keys by name, so they are put back in the order of `columns`, the header
// of the results.csv the trial is listed in: it has the trial's keys in metrics.json order
// (the order of first appearance, and a shard's trials appear in the merged order).
std::vector<MetricEntry> read_trial_metrics(const QString& path,
                                            const std::vector<std::string>& columns) {
  QJsonParseError error;
  const QJsonDocument doc =
      QJsonDocument::fromJson(QByteArray::fromStdString(read_input(path)), &error);
  if (error.error != QJsonParseError::NoError || !doc.isObject()) {
    throw BatchInputError(
        path.toStdString() + ": " +
        (error.error != QJsonParseError::NoError
             ? error.errorString().toStdString() + " at offset " + std::to_string(error.offset)
             : std::string("expected a JSON object")));
  }
  std::vector<MetricEntry> all, out;
  flatten("", doc.object(), all);
  const auto& ex = excluded_metric_keys();
  for (MetricEntry& m : all) {
    if (std::find(ex.begin(), ex.end(), m.first) == ex.end()) out.push_back(std::move(m));
  }
  const auto rank = [&](const MetricEntry& m) {
    return std::find(columns.begin(), columns.end(), m.first) - columns.begin();
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const MetricEntry& a, const MetricEntry& b) { return rank(a) < rank(b); });
  return out;
}

TrialResult load_trial(const Input& in, const ResultsRow& row, int scenario_index) {
  TrialResult r;
  r.scenario_index = scenario_index;
  r.point = row.point;
  r.scenario = row.scenario;
  r.trial = row.trial;
  r.seed = row.seed;
  r.outcome = row.outcome;
  const auto w = in.wall.find({row.scenario, row.point, row.seed});
  if (w != in.wall.end()) r.wall_seconds = w->second;
  const QString dir = trial_folder(in.dir, in.manifest.sweep, row.point,
                                   QString::fromStdString(row.scenario), row.seed);
  if (row.outcome == "error") {
    r.error = read_input(QDir(dir).filePath(QStringLiteral("error.txt")));
    while (!r.error.empty() && r.error.back() == '\n') r.error.pop_back();
  } else {
    const auto columns = in.columns.find(row.point);
    r.metrics = read_trial_metrics(
        QDir(dir).filePath(QStringLiteral("metrics.json")),
        columns == in.columns.end() ? std::vector<std::string>{} : columns->second);
  }
  return r;
}

// Trials of the batch that no input has, by the shard that should have run them, and how to
// rerun those shards (a Slurm batch's submit script, when the output folder has one).
void report_missing_trials(const QString& out, const std::vector<Input>& inputs,
                           const std::vector<TrialResult>& results, bool quiet) {
  const Manifest& first = inputs.front().manifest;
  std::set<TrialKey> present;
  for (const TrialResult& r : results) present.insert({r.scenario, r.point, r.seed});
  int shards = -1;  // the inputs' common shard count, 0 if they are not shards of one split
  for (const Input& in : inputs) {
    const int n = in.manifest.shard ? in.manifest.shard->section('/', 1).toInt() : 0;
    shards = shards < 0 || n == shards ? n : 0;
  }
  shards = std::max(shards, 0);
  const std::vector<PlannedTrial> all =
      plan_trials(static_cast<int>(first.scenarios.size()), first.trials, first.base_seed, Shard{},
                  first.sweep.point_count());
  std::map<int, QStringList> missing;  // shard (1-based, 0: unknown) -> trials
  size_t count = 0;
  for (const PlannedTrial& t : all) {
    const std::string stem =
        first.scenarios[static_cast<size_t>(t.scenario_index)].stem.toStdString();
    if (present.count({stem, t.point, t.seed})) continue;
    ++count;
    QString name = QString::fromStdString(stem);
    if (first.sweep.active()) name += QStringLiteral(" point %1").arg(t.point);
    missing[shards ? t.global_index % shards + 1 : 0]
        << name + QStringLiteral(" seed %1").arg(t.seed);
  }
  if (count == 0 || quiet) return;
  print_console_error(QStringLiteral("warning: merged %1 of the batch's %2 trials; missing %3:")
                          .arg(results.size())
                          .arg(all.size())
                          .arg(count));
  QStringList tasks;
  for (const auto& [shard, trials] : missing) {
    const QString head =
        shard ? QStringLiteral("shard %1/%2").arg(shard).arg(shards) : QStringLiteral("trials");
    std::fprintf(stderr, "  %s: %s\n", qPrintable(head), qPrintable(trials.join(", ")));
    if (shard) tasks << QString::number(shard - 1);
  }
  const QString submit = QDir(out).filePath(QStringLiteral("slurm/submit.sh"));
  if (QFileInfo::exists(submit) && !tasks.isEmpty()) {
    std::fprintf(stderr, "  rerun them (and merge again) with: %s %s\n",
                 qPrintable(QFileInfo(submit).absoluteFilePath()), qPrintable(tasks.join(',')));
  } else if (shards) {
    std::fprintf(stderr, "  rerun the batch with --shard i/%d for each shard i above, then merge\n",
                 shards);
  }
}

}  // namespace

int run_merge(const MergeOptions& opt) {
  std::vector<Input> inputs;
  std::vector<TrialResult> results;
  std::vector<size_t> source;  // input index of each result
  const QString out = opt.out_dir;
  try {
    if (opt.inputs.isEmpty()) throw BatchInputError("--merge needs at least one folder");
    if (out.isEmpty()) throw BatchInputError("--merge needs --out OUT");
    const QString out_abs = QFileInfo(out).absoluteFilePath();
    std::map<TrialKey, QString> owner;
    for (const QString& dir : opt.inputs) {
      if (QFileInfo(dir).absoluteFilePath() == out_abs) {
        throw BatchInputError(("--out " + out + " is also an input folder").toStdString());
      }
      inputs.push_back(read_input_dir(dir));
      const Input& in = inputs.back();
      if (inputs.size() > 1) check_compatible(inputs.front(), in);
      const QStringList stems = stems_of(in.manifest);
      const QString csv = file_in(dir, "results.csv");
      for (const ResultsRow& row : in.rows) {
        const auto idx = stems.indexOf(QString::fromStdString(row.scenario));
        if (idx < 0) {
          throw BatchInputError(csv.toStdString() + ": scenario '" + row.scenario +
                                "' is not in its batch.json");
        }
        const auto [it, fresh] = owner.emplace(TrialKey{row.scenario, row.point, row.seed}, csv);
        if (!fresh) {
          const QString at =
              in.manifest.sweep.active() ? QStringLiteral(" point %1").arg(row.point) : QString();
          throw BatchInputError(("cannot merge: trial " + QString::fromStdString(row.scenario) +
                                 at + " seed " + QString::number(row.seed) + " is in both " +
                                 it->second + " and " + csv)
                                    .toStdString());
        }
        results.push_back(load_trial(in, row, static_cast<int>(idx)));
        source.push_back(inputs.size() - 1);
      }
    }
  } catch (const std::exception& e) {
    print_console_error(QStringLiteral("error: ") + QString::fromStdString(e.what()));
    return 2;
  }

  const Manifest& first = inputs.front().manifest;
  BatchInfo info;
  for (const QString& s : stems_of(first)) info.scenarios.push_back(s.toStdString());
  info.trials = first.trials;
  info.base_seed = first.base_seed;
  info.version = first.version.toStdString();
  Manifest m = first;
  m.kind = QStringLiteral("merge");
  m.command = opt.command;
  m.shard.reset();
  m.jobs = 0;
  m.trial_list.clear();
  bool failed = false;
  try {
    QDir().mkpath(out);
    for (size_t i = 0; i < results.size(); ++i) {
      const TrialResult& r = results[i];
      const QString stem = QString::fromStdString(r.scenario);
      const fs::path to = trial_folder(out, first.sweep, r.point, stem, r.seed).toStdString();
      fs::remove_all(to);
      fs::create_directories(to);
      const fs::path from =
          trial_folder(inputs[source[i]].dir, first.sweep, r.point, stem, r.seed).toStdString();
      fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      failed = failed || r.outcome == "error" || r.outcome == "interrupted";
    }
    write_batch_tables(out, info, results, find_claims(opt.claims, info.scenarios), opt.quiet,
                       first.sweep);
    for (const TrialResult& r : results)
      m.trial_list.push_back({r.scenario_index, r.trial, r.seed, 0, r.point});
    for (const Input& in : inputs) m.merged_from << QFileInfo(in.dir).absoluteFilePath();
    write_manifest(QDir(out).filePath(QStringLiteral("batch.json")), m);
  } catch (const std::exception& e) {
    print_console_error(QStringLiteral("error: ") + QString::fromStdString(e.what()));
    return 2;
  }
  report_missing_trials(out, inputs, results, opt.quiet);
  if (!opt.quiet) {
    std::printf("merged     %zu trial(s) from %lld folder(s)\nresults    %s\n", results.size(),
                static_cast<long long>(inputs.size()),
                qPrintable(QFileInfo(QDir(out).filePath("results.csv")).absoluteFilePath()));
  }
  if (opt.report) make_report(out, opt.quiet);
  return failed ? 1 : 0;
}

}  // namespace teleop::app
