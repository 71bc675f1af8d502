// teleop-console: the console's entry point. Headless mode needs QtCore only; the GUI (when
// built) lives in a separate library so that headless runs never load Widgets or OpenGL.
#include <dlfcn.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QProcess>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string_view>

#include "batch_run.h"
#include "batch_slurm.h"
#include "headless_run.h"
#include "keystore_command.h"
#include "run_loop.h"

#ifndef TELEOP_GUI_LIBDIR
#define TELEOP_GUI_LIBDIR "lib/teleop-console"
#endif

namespace {

// GUI mode (no --headless/--list-*/--help/--version, a display present): loads
// <exe dir>/../lib/teleop-console/libteleop-gui.so (a private library, not on the linker path)
// before any QCoreApplication exists and runs it. Returns -1
// (after saying why) when the console should run headless instead.
int run_gui(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--headless" || a.starts_with("--list-") || a == "--help" || a == "-h" ||
        a == "--batch" || a == "--merge" || a == "--help-all" || a == "--version" || a == "-v" ||
        a == "--export-csv") {
      return -1;
    }
  }
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return -1;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string lib =
      (exe.parent_path() / ".." / TELEOP_GUI_LIBDIR / "libteleop-gui.so").string();
  void* handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  using Entry = int (*)(int, char**);
  const auto entry = handle ? reinterpret_cast<Entry>(dlsym(handle, "teleop_gui_main")) : nullptr;
  if (!entry) {
    std::fprintf(stderr, "teleop-console: GUI unavailable (%s); running headless\n", dlerror());
    return -1;
  }
  return entry(argc, argv);
}

// A command-line option --<name>, taking a value shown as `value` in --help when given.
QCommandLineOption option(const char* name, const char* description, const char* value = nullptr) {
  QCommandLineOption o(QString::fromUtf8(name), QString::fromUtf8(description));
  if (value != nullptr) o.setValueName(QString::fromUtf8(value));
  return o;
}

// Prints "teleop-console: error: <message>" on stderr; returns the usage-error exit code, 2.
int usage_error(const QString& message) {
  std::fprintf(stderr, "teleop-console: error: %s\n", qPrintable(message));
  return 2;
}

// The usage error "--<option> needs --<needed> (see --help)" for the first of `options` set on
// `cli` while `needed` is not; 0 when there is none.
int needs(const QCommandLineParser& cli, std::initializer_list<const QCommandLineOption*> options,
          const char* needed, bool needed_set) {
  if (needed_set) return 0;
  for (const QCommandLineOption* o : options) {
    if (cli.isSet(*o)) {
      return usage_error(QStringLiteral("--%1 needs --%2 (see --help)")
                             .arg(o->names().first(), QString::fromUtf8(needed)));
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (teleop::app::is_keystore_command(argc, argv))  // docs/network.md#security
    return teleop::app::run_keystore_command(argc, argv);
  if (const int rc = run_gui(argc, argv); rc >= 0) return rc;
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("teleop-console"));
  QCoreApplication::setApplicationVersion(QStringLiteral(TELEOP_VERSION));

  QCommandLineParser cli;
  cli.setApplicationDescription(
      QStringLiteral(
          "Teleop Console: haptic bilateral teleoperation of admittance-controlled robots.\n"
          "Without --scenario it runs the embedded default scenario (%1; the ideal-wall demo\n"
          "when the Simbody arm plugin is missing).\n\n"
          "Batch mode (docs/batch.md):\n"
          "  teleop-console --headless --batch --scenarios A,B,C[,freehand] --trials N --jobs J\n"
          "                 --out DIR [--shard i/n] [--seed BASE] [--duration S] [--set k=v ...]\n"
          "  runs N trials per scenario (seed BASE+k, BASE default 1) on J threads and writes\n"
          "  DIR/results.csv, timing.csv, summary.json, batch.json, trials/<scenario>/seed-<s>/.\n"
          "  teleop-console --merge DIR1 DIR2 ... --out OUT  combines shard folders.\n"
          "  --sweep KEY=V1,V2,... runs every trial at every point of a grid; --slurm submits\n"
          "  the batch to a Slurm cluster as a job array and a merge job.\n\n"
          "DDS Security keystore (docs/network.md; teleop-console keystore --help):\n"
          "  teleop-console keystore create DIR | add-identity NAME --keystore DIR | check ...")
          .arg(teleop::app::default_scenario_name()));
  cli.addHelpOption();
  cli.addVersionOption();
  const QCommandLineOption headless = option("headless", "Run without a GUI, as fast as possible.");
  const QCommandLineOption list =
      option("list-plugins", "List plugins with their load status and exit.");
  const QCommandLineOption params =
      option("list-parameters", "Print every scenario key (Markdown) and exit.");
  const QCommandLineOption batch = option("batch", "Batch mode: seeded trials of --scenarios.");
  const QCommandLineOption scenarios =
      option("scenarios",
             "Batch: comma-separated scenarios (files, names, or a unique stem prefix "
             "before '-', e.g. A for A-measured-feedback).",
             "A,B,...");
  const QCommandLineOption trials =
      option("trials", "Batch: trials per scenario (default 1).", "N");
  const QCommandLineOption jobs =
      option("jobs", "Batch: worker threads (default: one per core).", "J");
  const QCommandLineOption shard =
      option("shard", "Batch: run only slice i of n of the trial list.", "i/n");
  const QCommandLineOption claims =
      option("claims",
             "Batch/merge: check the claims of FILE (a path or a name in the installed "
             "claims folder), or none; default: every installed claims file whose "
             "scenarios the batch runs (docs/batch.md).",
             "FILE");
  const QCommandLineOption sweep =
      option("sweep",
             "Batch: run every trial with each value of scenario KEY (repeatable: the "
             "grid is the product of the lists; vectors as [x,y,z]).",
             "KEY=V1,V2,...");
  const QCommandLineOption sweep_zip = option(
      "sweep-zip", "Batch: pair the --sweep lists (i-th value of each) instead of their product.");
  const QCommandLineOption slurm =
      option("slurm",
             "Batch: submit to Slurm: a job array (one task per shard) and a merge job "
             "that writes OUT's tables and report.");
  const QCommandLineOption slurm_opt =
      option("slurm-opt",
             "Batch --slurm: extra sbatch options, e.g. \"--partition=x --time=1:00:00\".", "OPTS");
  const QCommandLineOption slurm_shards =
      option("slurm-shards",
             "Batch --slurm: number of shards (array tasks); default min(trials, 16).", "N");
  const QCommandLineOption slurm_dry_run =
      option("slurm-dry-run", "Batch: print the Slurm job scripts; write and submit nothing.");
  const QCommandLineOption no_report =
      option("no-report", "Batch/merge: write the tables only, do not run teleop-report.");
  const QCommandLineOption keep_logs =
      option("keep-logs",
             "Batch: per-trial log.csv/trace.csv at every 10th tick (reduced, default, "
             "~1 MB per 30 s trial) or every tick (all).",
             "reduced|all");
  const QCommandLineOption merge =
      option("merge", "Merge the batch folders given as arguments into --out.");
  const QCommandLineOption record_rate =
      option("record-rate",
             "Rate of the episode's ACT datasets; divides the control rate (default 50).", "HZ");
  const QCommandLineOption replay_device =
      option("replay-device",
             "Counterfactual re-run: replace the scenario's device by device_replay of an "
             "episode's recorded stylus (open loop on the operator side).",
             "EP.h5");
  const QCommandLineOption export_csv =
      option("export-csv",
             "Write the episode's /raw/ streams to --out as CSV (one column per signal) "
             "and exit.",
             "EP.h5");
  const QCommandLineOption register_alignment =
      option("register-alignment",
             "Print the teleop.tool_rotation that registers the device's first stylus "
             "orientation to the robot's initial one (the alignment gate's reference; hold the "
             "stylus in its home pose) and exit.");
  const teleop::host::RunOptions run;  // shared with the GUI
  const auto& [scenario, seed, duration, set, plugin_path, out, quiet, record] = run;
  cli.addOption(headless);
  run.add_to(cli);
  cli.addOptions({list,          params,        batch,
                  scenarios,     trials,        jobs,
                  shard,         claims,        sweep,
                  sweep_zip,     slurm,         slurm_opt,
                  slurm_shards,  slurm_dry_run, no_report,
                  keep_logs,     merge,         record_rate,
                  replay_device, export_csv,    register_alignment});
  const teleop::host::GuiOptions gui;  // listed in --help, refused below
  gui.add_to(cli);
  if (!cli.parse(QCoreApplication::arguments())) {
    return usage_error(cli.errorText() + QStringLiteral("\n(see --help)"));
  }
  if (cli.isSet(QStringLiteral("help"))) cli.showHelp(0);
  if (cli.isSet(QStringLiteral("version"))) {  // help2man format: "name version", then notices
    std::printf("teleop-console %s\nCopyright (C) 2026 The Teleop Console developers.\n",
                TELEOP_VERSION);
    return 0;
  }
  if (const QString g = gui.first_set(cli); !g.isEmpty()) {
    return usage_error(QStringLiteral("--%1 is a GUI option; run without --headless with a "
                                      "display (e.g. under xvfb-run)")
                           .arg(g));
  }
  QStringList command;
  for (int i = 0; i < argc; ++i) command << QString::fromLocal8Bit(argv[i]);
  if (cli.isSet(merge)) {
    teleop::app::MergeOptions mo;
    mo.inputs = cli.positionalArguments();
    mo.out_dir = cli.value(out);
    mo.claims = cli.value(claims);
    mo.quiet = cli.isSet(quiet);
    mo.report = !cli.isSet(no_report);
    mo.command = command;
    return teleop::app::run_merge(mo);
  }
  if (const int rc = needs(cli,
                           {&scenarios, &trials, &jobs, &shard, &claims, &sweep, &sweep_zip, &slurm,
                            &slurm_opt, &slurm_shards, &slurm_dry_run, &no_report, &keep_logs},
                           "batch", cli.isSet(batch))) {
    return rc;
  }
  if (!cli.positionalArguments().isEmpty()) {
    return usage_error(QStringLiteral("unexpected argument '%1' (see --help)")
                           .arg(cli.positionalArguments().first()));
  }
  if (cli.isSet(export_csv)) {
    return teleop::app::export_episode_csv(cli.value(export_csv), cli.value(out), cli.isSet(quiet));
  }
  if (const int rc = needs(cli, {&record_rate}, "record", cli.isSet(record))) return rc;
  if (cli.isSet(batch) && (cli.isSet(record) || cli.isSet(replay_device))) {
    return usage_error(
        QStringLiteral("--record and --replay-device take a single run, not --batch"));
  }
  if (cli.isSet(list)) return teleop::app::list_plugins(cli.values(plugin_path));
  if (cli.isSet(params)) return teleop::app::print_parameter_reference(cli.values(plugin_path));

  const auto optional_value = [&](const QCommandLineOption& o) {
    return cli.isSet(o) ? std::optional<QString>(cli.value(o)) : std::nullopt;
  };
  if (cli.isSet(batch)) {
    teleop::app::BatchOptions bo;
    bo.scenarios = cli.value(scenarios);
    if (cli.isSet(trials)) bo.trials = cli.value(trials);
    bo.jobs = cli.value(jobs);
    bo.out_dir = cli.value(out);
    bo.shard = cli.value(shard);
    bo.base_seed = optional_value(seed);
    bo.duration = optional_value(duration);
    bo.sets = cli.values(set);
    bo.sweeps = cli.values(sweep);
    bo.sweep_zip = cli.isSet(sweep_zip);
    bo.plugin_dirs = cli.values(plugin_path);
    bo.claims = cli.value(claims);
    bo.keep_logs = cli.value(keep_logs);
    bo.quiet = cli.isSet(quiet);
    bo.report = !cli.isSet(no_report);
    bo.command = command;
    if (cli.isSet(scenario)) {
      return usage_error(QStringLiteral("--batch takes --scenarios, not --scenario"));
    }
    if (cli.isSet(slurm) || cli.isSet(slurm_dry_run)) {
      teleop::app::SlurmOptions so;
      so.shards = cli.value(slurm_shards);
      so.dry_run = cli.isSet(slurm_dry_run);
      for (const QString& o : cli.values(slurm_opt)) so.sbatch << QProcess::splitCommand(o);
      return teleop::app::run_slurm_batch(bo, so);
    }
    if (const int rc = needs(cli, {&slurm_opt, &slurm_shards}, "slurm", false)) return rc;
    return teleop::app::run_batch(bo);
  }

  teleop::app::HeadlessOptions opt;
  opt.scenario = cli.value(scenario);
  opt.out_dir = cli.value(out);
  opt.sets = run.overrides(cli);
  opt.plugin_dirs = cli.values(plugin_path);
  opt.quiet = cli.isSet(quiet);
  opt.record = cli.value(record);
  opt.record_rate = cli.value(record_rate);
  opt.replay_device = cli.value(replay_device);
  opt.register_alignment = cli.isSet(register_alignment);

  return teleop::app::run_headless(opt);
}
