#include "batch_run.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "batch_manifest.h"
#include "batch_plan.h"
#include "headless_run.h"
#include "progress.h"
#include "report_tool.h"
#include "run_loop.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"

namespace fs = std::filesystem;

namespace teleop::app {

namespace {

// --sweep/--sweep-zip: the grid; a key also given by --set or --duration is refused.
Sweep parse_sweep_options(const BatchOptions& opt) {
  if (opt.sweep_zip && opt.sweeps.isEmpty()) throw BatchInputError("--sweep-zip needs --sweep");
  try {
    std::vector<SweepList> lists;
    for (const QString& s : opt.sweeps) lists.push_back(parse_sweep_list(s.toStdString()));
    Sweep sweep = make_sweep(lists, opt.sweep_zip);
    for (const std::string& k : sweep.keys) {
      const QString key = QString::fromStdString(k);
      if (k == "duration" && opt.duration) {
        throw BatchInputError("--sweep duration: the batch also has --duration; give one");
      }
      for (const QString& set : opt.sets) {
        if (set.section(QLatin1Char('='), 0, 0).trimmed() == key) {
          throw BatchInputError("--sweep " + k + ": also given as --set " + set.toStdString() +
                                "; give one");
        }
      }
    }
    return sweep;
  } catch (const SweepError& e) {
    throw BatchInputError(e.what());
  }
}

int parse_count(const QString& text, const char* option) {
  bool ok = false;
  const int n = text.toInt(&ok);
  if (!ok || n < 1) {
    throw BatchInputError(std::string(option) + " '" + text.toStdString() +
                          "': expected an integer >= 1");
  }
  return n;
}

std::vector<std::string> to_std(const QStringList& l) {
  std::vector<std::string> v;
  for (const QString& s : l) v.push_back(s.toStdString());
  return v;
}

// Everything a batch needs, checked before any trial runs.
struct Plan {
  std::vector<BatchScenario> scenarios;
  int trials = 1, jobs = 1;
  bool keep_all_logs = false;  // --keep-logs all
  std::uint64_t base_seed = 1;
  std::optional<Shard> shard;
  Sweep sweep;
  QStringList overrides;  // duration + --set, without the seed
  std::vector<PlannedTrial> trials_list;
  std::vector<Scenario> loaded;  // one per planned trial
};

Plan make_plan(const BatchOptions& opt, const BlockRegistry& registry) {
  Plan p;
  p.trials = parse_count(opt.trials, "--trials");
  p.jobs = opt.jobs.isEmpty() ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                              : parse_count(opt.jobs, "--jobs");
  if (opt.base_seed) {
    bool ok = false;
    p.base_seed = opt.base_seed->toULongLong(&ok);
    if (!ok)
      throw BatchInputError("--seed '" + opt.base_seed->toStdString() +
                            "': expected a non-negative integer (the base seed)");
  }
  for (const QString& s : opt.sets) {
    if (s.trimmed().startsWith(QStringLiteral("seed="))) {
      throw BatchInputError("--set " + s.toStdString() +
                            ": in batch mode trial k runs with seed BASE + k; use --seed BASE");
    }
  }
  if (!opt.shard.isEmpty()) p.shard = parse_shard(opt.shard);
  p.sweep = parse_sweep_options(opt);
  if (opt.keep_logs == QStringLiteral("all")) {
    p.keep_all_logs = true;
  } else if (!opt.keep_logs.isEmpty() && opt.keep_logs != QStringLiteral("reduced")) {
    throw BatchInputError("--keep-logs '" + opt.keep_logs.toStdString() +
                          "': expected reduced or all");
  }
  p.scenarios = resolve_scenario_list(opt.scenarios);
  p.overrides = run_overrides(std::nullopt, opt.duration, opt.sets);
  // Each scenario as given, then with each point's values, so that errors name the option.
  for (const BatchScenario& s : p.scenarios) {
    for (int point = -1; point < (p.sweep.active() ? p.sweep.point_count() : 0); ++point) {
      QStringList o = run_overrides(QString::number(p.base_seed), opt.duration, opt.sets);
      if (point >= 0) {
        for (const std::string& x : p.sweep.overrides(point)) o << QString::fromStdString(x);
      }
      try {
        load_scenario(s.path.toStdString(), to_std(o), registry);
      } catch (const std::exception& e) {
        if (point < 0) throw BatchInputError(e.what());
        throw BatchInputError("--sweep point " + std::to_string(point) + " (" +
                              p.sweep.describe(point) + "): " + e.what());
      }
    }
  }
  p.trials_list = plan_trials(static_cast<int>(p.scenarios.size()), p.trials, p.base_seed,
                              p.shard.value_or(Shard{}), p.sweep.point_count());
  // Every trial's scenario, loaded exactly as `--headless --scenario F --seed S --set ...`
  // would load it (the point's values are the last overrides).
  try {
    for (const PlannedTrial& t : p.trials_list) {
      QStringList o = run_overrides(QString::number(t.seed), opt.duration, opt.sets);
      for (const std::string& x : p.sweep.overrides(t.point)) o << QString::fromStdString(x);
      p.loaded.push_back(
          load_scenario(p.scenarios[static_cast<size_t>(t.scenario_index)].path.toStdString(),
                        to_std(o), registry));
    }
  } catch (const std::exception& e) {
    throw BatchInputError(e.what());
  }
  return p;
}

void run_trial(const Scenario& scenario, const BlockRegistry& registry,
               const std::string& resource_dir, const std::string& dir, LogOptions logs,
               TrialResult& r) {
  std::error_code ec;
  fs::remove_all(dir, ec);  // no stale files from an earlier batch in the same folder
  try {
    Session session(scenario, registry, resource_dir);
    RunWriter writer(dir, scenario, logs);
    r.wall_seconds = run_session(session, writer, /*async=*/false);
    r.outcome = to_string(session.outcome());  // in memory: metrics.json is for users and --merge
    r.metrics = metric_entries(writer.metrics());
  } catch (const std::exception& e) {
    r.outcome = "error";
    r.error = e.what();
    r.metrics.clear();
    r.wall_seconds.reset();
    fs::create_directories(dir, ec);
    try {
      write_text_file(dir + "/error.txt", r.error + "\n");
    } catch (const std::exception&) {  // the message is in summary.json anyway
    }
  }
}

std::optional<double> metric(const TrialResult& r, const std::string& key) {
  for (const auto& [k, v] : r.metrics) {
    if (k == key) return v;
  }
  return std::nullopt;
}

}  // namespace

void print_console_error(const QString& text) {
  std::fprintf(stderr, "teleop-console: %s\n", qPrintable(text));
}

std::vector<ClaimSet> find_claims(const QString& option, const std::vector<std::string>& stems) {
  if (option == QStringLiteral("none")) return {};
  const QDir installed(host::resource_dir() + QStringLiteral("/claims"));
  std::vector<ClaimSet> out;
  if (!option.isEmpty()) {
    QString path = option;
    if (!QFileInfo::exists(path) && !option.contains(QLatin1Char('/'))) {
      path =
          installed.filePath(option.endsWith(QStringLiteral(".yaml")) ? option : option + ".yaml");
    }
    if (!QFileInfo::exists(path)) {
      throw BatchInputError("--claims '" + option.toStdString() + "': no such file (looked in " +
                            installed.absolutePath().toStdString() + ")");
    }
    out.push_back(load_claims(path.toStdString()));
    if (!claims_apply(out.back(), stems)) {
      std::string missing;
      for (const auto& [name, stem] : out.back().scenarios)
        if (std::find(stems.begin(), stems.end(), stem) == stems.end()) missing += " " + stem;
      throw BatchInputError("--claims '" + option.toStdString() + "': the batch does not run" +
                            missing);
    }
    return out;
  }
  for (const QFileInfo& f :
       installed.entryInfoList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name)) {
    ClaimSet set = load_claims(f.absoluteFilePath().toStdString());
    if (claims_apply(set, stems)) out.push_back(std::move(set));
  }
  return out;
}

QString trial_folder(const QString& out, const Sweep& sweep, int point, const QString& stem,
                     std::uint64_t seed) {
  QString rel = QString::fromStdString(point_folder(sweep, point));
  if (!rel.isEmpty()) rel += QLatin1Char('/');
  return QDir(out).filePath(rel + QStringLiteral("trials/%1/seed-%2").arg(stem).arg(seed));
}

namespace {

// The claims of `claims` on `results`: the summary.json entries, and the console lines.
std::vector<std::string> check_claims(const std::vector<ClaimSet>& claims,
                                      const std::vector<TrialResult>& results,
                                      const std::string& prefix, std::string& lines) {
  std::vector<std::string> entries;
  for (const ClaimSet& set : claims) {
    const std::vector<ClaimResult> r = evaluate_claims(set, results);
    entries.push_back(claims_json(set, r));
    const auto met = std::count_if(r.begin(), r.end(), [](const ClaimResult& c) { return c.met; });
    lines += "claims     " + prefix + set.name + ": " + std::to_string(met) + " of " +
             std::to_string(r.size()) + " met\n" + claims_text(r);
  }
  return entries;
}

}  // namespace

void write_batch_tables(const QString& dir, const BatchInfo& info,
                        std::vector<TrialResult>& results, const std::vector<ClaimSet>& claims,
                        bool quiet, const Sweep& sweep) {
  sort_results(results);
  const std::string d = dir.toStdString();
  std::string claim_lines;
  write_text_file(d + "/results.csv", results_csv(results, sweep));
  write_text_file(d + "/timing.csv", timing_csv(results, sweep));
  if (!sweep.active()) {
    const auto entries = check_claims(claims, results, "", claim_lines);
    write_text_file(d + "/summary.json", summary_json(info, results, entries));
  } else {
    std::vector<std::vector<std::string>> entries;
    for (int p = 0; p < sweep.point_count(); ++p) {
      std::vector<TrialResult> at;
      for (const TrialResult& r : results) {
        if (r.point == p) at.push_back(r);
      }
      entries.push_back(check_claims(
          claims, at, "point " + std::to_string(p) + " (" + sweep.describe(p) + ") ", claim_lines));
      const std::string pd = d + "/" + point_folder(sweep, p);
      std::error_code ec;
      fs::create_directories(pd, ec);
      write_text_file(pd + "/results.csv", results_csv(at));
      write_text_file(pd + "/timing.csv", timing_csv(at));
      write_text_file(pd + "/summary.json", summary_json(info, at, entries.back()));
    }
    write_text_file(d + "/summary.json", sweep_summary_json(info, sweep, results, entries));
  }
  if (!quiet) {
    std::fputs(claim_lines.c_str(), stdout);
    std::fflush(stdout);  // before the report tool writes to the same terminal
  }
}

void make_report(const QString& dir, bool quiet) {
  QString why;
  if (!run_report_tool(dir, quiet, why)) {
    if (!quiet) print_console_error(QStringLiteral("warning: no report: ") + why);
  } else if (!quiet) {
    std::printf("report     %s\n", qPrintable(QDir(dir).filePath(QStringLiteral("report.html"))));
  }
}

size_t validate_batch(const BatchOptions& opt) {
  host::PluginHost host;
  BlockRegistry registry;
  load_plugins(host, registry, opt.plugin_dirs, false);
  BatchOptions whole = opt;
  whole.shard.clear();
  const Plan plan = make_plan(whole, registry);
  std::vector<std::string> stems;
  for (const auto& s : plan.scenarios) stems.push_back(s.stem.toStdString());
  find_claims(opt.claims, stems);
  return plan.trials_list.size();
}

int run_batch(const BatchOptions& opt) {
  host::PluginHost host;
  BlockRegistry registry;
  Plan plan;
  std::vector<ManifestScenario> described;
  std::vector<ClaimSet> claims;
  const QString out = opt.out_dir.isEmpty() ? QStringLiteral("results/batch") : opt.out_dir;
  try {
    load_plugins(host, registry, opt.plugin_dirs, !opt.quiet);
    plan = make_plan(opt, registry);
    for (const auto& s : plan.scenarios) described.push_back(describe_scenario(s));
    std::vector<std::string> stems;
    for (const auto& s : plan.scenarios) stems.push_back(s.stem.toStdString());
    claims = find_claims(opt.claims, stems);
    if (!QDir().mkpath(out)) throw BatchInputError((out + ": cannot create").toStdString());
  } catch (const std::exception& e) {
    print_console_error(QStringLiteral("error: ") + QString::fromStdString(e.what()));
    return 2;
  }

  const std::string resource_dir = host::resource_dir().toStdString();
  const size_t n = plan.trials_list.size();
  std::vector<TrialResult> trial_results(n);
  std::vector<char> done(n, 0);
  std::atomic<size_t> next{0};
  Progress progress(static_cast<int>(n), Progress::auto_mode(opt.quiet));
  LogOptions logs;
  if (!plan.keep_all_logs) logs.decimation = kReducedLogDecimation;
  install_interrupt_handler();
  auto worker = [&] {
    for (;;) {
      if (interrupt_requested()) return;
      const size_t i = next.fetch_add(1);
      if (i >= n) return;
      const PlannedTrial& t = plan.trials_list[i];
      const BatchScenario& s = plan.scenarios[static_cast<size_t>(t.scenario_index)];
      TrialResult& r = trial_results[i];
      r.scenario_index = t.scenario_index;
      r.point = t.point;
      r.scenario = s.stem.toStdString();
      r.trial = t.trial;
      r.seed = t.seed;
      run_trial(plan.loaded[i], registry, resource_dir,
                trial_folder(out, plan.sweep, t.point, s.stem, t.seed).toStdString(), logs, r);
      done[i] = 1;
      const std::string at = plan.sweep.active() ? " point " + std::to_string(t.point) : "";
      if (r.outcome == "error")
        progress.message("trial " + r.scenario + at + " seed " + std::to_string(r.seed) +
                         ": error: " + r.error);
      progress.trial_done(s.token.toStdString() + at, t.seed, r.outcome, metric(r, "md_N"),
                          metric(r, "sim_seconds").value_or(0.0));
    }
  };
  std::vector<std::thread> threads;
  const int jobs = std::min<int>(plan.jobs, static_cast<int>(std::max<size_t>(n, 1)));
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& th : threads) th.join();
  progress.finish();

  std::vector<TrialResult> results;
  bool failed = false;
  for (size_t i = 0; i < n; ++i) {
    if (!done[i]) continue;
    failed =
        failed || trial_results[i].outcome == "error" || trial_results[i].outcome == "interrupted";
    results.push_back(std::move(trial_results[i]));
  }
  const bool interrupted = interrupt_requested() || results.size() < n;

  BatchInfo info;
  for (const auto& s : plan.scenarios) info.scenarios.push_back(s.stem.toStdString());
  info.trials = plan.trials;
  info.base_seed = plan.base_seed;
  if (plan.shard)
    info.shard = std::to_string(plan.shard->index) + "/" + std::to_string(plan.shard->count);
  info.version = QCoreApplication::applicationVersion().toStdString();

  Manifest m;
  m.command = opt.command;
  m.version = QCoreApplication::applicationVersion();
  m.scenarios = described;
  m.trials = plan.trials;
  m.base_seed = plan.base_seed;
  if (info.shard) m.shard = QString::fromStdString(*info.shard);
  m.jobs = plan.jobs;
  m.logs = plan.keep_all_logs ? QStringLiteral("all") : QStringLiteral("reduced");
  m.overrides = plan.overrides;
  m.sweep = plan.sweep;
  for (size_t i = 0; i < n; ++i) {
    if (done[i]) m.trial_list.push_back(plan.trials_list[i]);
  }
  try {
    write_batch_tables(out, info, results, claims, opt.quiet, plan.sweep);
    write_manifest(QDir(out).filePath(QStringLiteral("batch.json")), m);
  } catch (const std::exception& e) {
    print_console_error(QStringLiteral("error: ") + QString::fromStdString(e.what()));
    return 2;
  }
  if (!opt.quiet) {
    std::printf("batch      %zu of %zu trial(s)%s\nresults    %s\n", results.size(), n,
                interrupted ? " (interrupted)" : "",
                qPrintable(QFileInfo(QDir(out).filePath("results.csv")).absoluteFilePath()));
  }
  if (interrupted) {
    print_console_error(QStringLiteral("interrupted: %1 of %2 trial(s) written, no report")
                            .arg(results.size())
                            .arg(n));
  } else if (opt.report) {
    make_report(out, opt.quiet);
  }
  return failed || interrupted ? 1 : 0;
}

}  // namespace teleop::app
