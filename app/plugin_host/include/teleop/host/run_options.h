#pragma once
/// \file The command-line options the GUI and the headless console share, declared once so a GUI
/// run and a headless run of the same command line are the same trial.
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QStringList>
#include <optional>

namespace teleop::host {

/// --scenario, --seed, --duration, --set, --plugin-path, --out, --quiet and --record.
struct RunOptions {
  QCommandLineOption scenario, seed, duration, set, plugin_path, out, quiet, record;

  RunOptions();
  /// Adds every shared option to `cli`.
  void add_to(QCommandLineParser& cli) const;
  /// The scenario overrides of a single run, in the order they apply: "seed=<--seed>",
  /// "duration=<--duration>" (each if given), then every --set.
  QStringList overrides(const QCommandLineParser& cli) const;
};

/// The GUI's own options: --screenshot, --run-for, --episode, --at. The headless console lists
/// them in its --help (the GUI has no help of its own: --help always runs headless) and refuses
/// them in headless mode.
struct GuiOptions {
  QCommandLineOption screenshot, run_for, episode, at;

  GuiOptions();
  /// Adds every GUI option to `cli`.
  void add_to(QCommandLineParser& cli) const;
  /// The first GUI option set on `cli` ("" when none), for the headless refusal.
  QString first_set(const QCommandLineParser& cli) const;
};

/// The override list of a run: "seed=<seed>" (if given), "duration=<duration>" (if given), then
/// every entry of `sets` (what RunOptions::overrides() and each batch trial apply).
QStringList run_overrides(const std::optional<QString>& seed,
                          const std::optional<QString>& duration, const QStringList& sets);

}  // namespace teleop::host
