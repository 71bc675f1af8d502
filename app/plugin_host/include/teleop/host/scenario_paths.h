#pragma once
/// \file Where scenarios are looked up (QtCore): `--scenario NAME` with a bare name (no slash,
/// `.yaml` optional) is searched in the user's scenario folder, then in the installed ones.
#include <QString>
#include <QStringList>

namespace teleop::host {

/// The user's scenario folder: $XDG_DATA_HOME/teleop-console/scenarios
/// (default ~/.local/share/teleop-console/scenarios). It need not exist.
QString user_scenario_dir();

/// The installed scenarios: resource_dir() + "/scenarios" (share/teleop-console/scenarios next
/// to the executable, or the source tree's resources/scenarios from a build tree).
QString installed_scenario_dir();

/// The folders a bare scenario name is searched in, in order: user, then installed.
QStringList scenario_search_path();

/// Scenario names (file stems) the console opens by default, most preferred first: the paper's
/// proposal (scenario C), then the ideal-wall demo (no Simbody needed). Both are also embedded in
/// the executable for headless runs without --scenario.
QStringList default_scenario_preference();

/// Resolves the --scenario argument. An empty argument stays empty (the embedded default). A
/// path with a slash, or an existing file named as given, is returned unchanged. Otherwise
/// `arg` is a bare name: `<dir>/<arg>` and `<dir>/<arg>.yaml` are tried in every folder of
/// scenario_search_path(); the first existing file wins. Throws std::runtime_error listing the
/// folders searched when a bare name is found nowhere.
QString resolve_scenario(const QString& arg);

}  // namespace teleop::host
