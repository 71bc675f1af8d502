#include "teleop/host/scenario_paths.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <stdexcept>

#include "teleop/host/plugin_host.h"

namespace teleop::host {

QString user_scenario_dir() {
  // GenericDataLocation's first entry is $XDG_DATA_HOME, or ~/.local/share when unset.
  const QString base = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
  if (base.isEmpty()) return {};
  return QDir(base).filePath(QStringLiteral("teleop-console/scenarios"));
}

QString installed_scenario_dir() {
  return QDir(resource_dir()).filePath(QStringLiteral("scenarios"));
}

QStringList scenario_search_path() {
  QStringList dirs;
  for (const QString& d : {user_scenario_dir(), installed_scenario_dir()}) {
    if (!d.isEmpty() && !dirs.contains(d)) dirs << d;
  }
  return dirs;
}

QString resolve_scenario(const QString& arg) {
  if (arg.isEmpty() || arg.contains(QLatin1Char('/')) || QFileInfo(arg).isFile()) return arg;
  QStringList names{arg};
  if (!arg.endsWith(QStringLiteral(".yaml"))) names << arg + QStringLiteral(".yaml");
  const QStringList dirs = scenario_search_path();
  for (const QString& d : dirs) {
    for (const QString& n : names) {
      const QString candidate = QDir(d).filePath(n);
      if (QFileInfo(candidate).isFile()) return candidate;
    }
  }
  throw std::runtime_error(("scenario '" + arg + "': no such file, and no " + names.last() +
                            " in " + dirs.join(QStringLiteral(" or ")))
                               .toStdString());
}

QStringList default_scenario_preference() {
  return {QStringLiteral("C-virtual-feedback-saturation"), QStringLiteral("ideal-wall-demo")};
}

}  // namespace teleop::host
