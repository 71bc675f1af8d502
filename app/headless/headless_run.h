#pragma once
/// \file Headless mode: run one scenario as fast as possible and write its output directory.
#include <QString>
#include <QStringList>

#include "teleop/engine/registry.h"

namespace teleop {
class BlockRegistry;
namespace host {
class PluginHost;
}
}  // namespace teleop

namespace teleop::app {

/// Options of a headless run (from the command line).
struct HeadlessOptions {
  QString scenario;         ///< scenario file; empty: the embedded default scenario
  QString out_dir;          ///< output directory; empty: results/<scenario name>
  QStringList sets;         ///< "key.path=value" overrides, in order
  QStringList plugin_dirs;  ///< extra plugin folders (--plugin-path)
  bool quiet = false;
  QString record;                   ///< --record: HDF5 episode to write (empty: none)
  QString record_rate;              ///< --record-rate (Hz) of the ACT datasets; empty: 50
  QString replay_device;            ///< --replay-device: episode whose stylus replaces the device
  bool register_alignment = false;  ///< --register-alignment: print the registration and exit
};

/// `--export-csv EPISODE --out CSV`: writes the episode's /raw/ streams as CSV. Returns 0, or 2
/// with the error (naming the file and dataset) on stderr.
int export_episode_csv(const QString& episode, const QString& csv, bool quiet);

/// Runs the scenario. Returns the process exit code: 0 success, 1 the task failed (safety stop,
/// broken chalk, interrupted), 2 bad input (the error is printed on stderr).
int run_headless(const HeadlessOptions& options);

/// Loads every plugin of the search path (host::PluginHost::search_path(`dirs`)) into
/// `registry`; with `report`, prints a warning on stderr for each plugin that was skipped.
void load_plugins(host::PluginHost& host, BlockRegistry& registry, const QStringList& dirs,
                  bool report);

/// Prints every plugin found on the search path with its load status; returns 0.
int list_plugins(const QStringList& plugin_dirs);

/// Prints the scenario schema (every section and parameter, from the blocks' parameter tables)
/// as Markdown; docs/scenarios.md embeds this output. Returns 0.
int print_parameter_reference(const QStringList& plugin_dirs);

/// Name of the embedded default scenario (":/scenarios/<name>.yaml"): the paper's proposal
/// (scenario C) when `registry` has the blocks it needs (the Simbody arm and the simulated
/// operator), else the ideal-wall demo. Without a registry: the preferred name.
QString default_scenario_name(const BlockRegistry* registry = nullptr);

}  // namespace teleop::app
