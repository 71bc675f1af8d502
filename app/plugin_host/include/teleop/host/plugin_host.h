#pragma once
/// \file Discovers and loads plugins (QtCore). Metadata is read and checked before a plugin is
/// instantiated (like KDE's KPluginMetaData); every failure is recorded with its reason and
/// the console carries on with the plugins that did load.
#include <QString>
#include <QStringList>
#include <memory>
#include <string>
#include <vector>

#include "teleop/engine/registry.h"

class QObject;
class QPluginLoader;

namespace teleop::host {

/// What happened to one plugin file.
struct PluginRecord {
  QString path;
  QString id;  ///< from metadata ("" when unreadable)
  QString kind;
  QString version;
  bool loaded = false;
  QString error;  ///< why it was rejected (empty when loaded)
  /// False for a plugin this build left out (its SDK was not found): `path` is its
  /// `<plugin>.unavailable.json` marker and `error` says what is missing.
  bool built = true;
};

/// Plugin search and loading. Loaded plugins stay mapped until the process ends.
class PluginHost {
 public:
  /// In ASan/LSan builds the first host also makes sure that every library mapped when the
  /// QCoreApplication is destroyed stays mapped until LeakSanitizer's check at exit.
  PluginHost();
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  /// The search path: the build tree's plugin folder (only when the executable runs from the
  /// build tree), the install folder relative to the
  /// executable (bin/../lib/teleop-console/plugins), TELEOP_PLUGIN_PATH entries, then
  /// `user_dirs`. Never the current directory (empty path entries are ignored). Duplicates
  /// (same canonical folder) are listed once.
  static QStringList search_path(const QStringList& user_dirs);

  /// Loads every plugin file (*.so) in `dirs`, in order; a later plugin with the same kind and
  /// id replaces an earlier one. Loaded plugins are registered in `registry`. The markers of
  /// plugins the build left out (`*.unavailable.json`, written by teleop_plugin_unavailable())
  /// become records with built = false, unless a plugin of that kind and id did load.
  void load_all(const QStringList& dirs, BlockRegistry& registry);
  /// Loads one file; returns its record (also kept in records()).
  PluginRecord load_file(const QString& path, BlockRegistry& registry);

  const std::vector<PluginRecord>& records() const { return records_; }

  /// The plugin object that provides `kind`/`id` (the one the registry uses: the last loaded),
  /// or nullptr. The GUI qobject_casts it to optional extensions such as sdk::GuiPanelPlugin.
  QObject* instance(BlockKind kind, const std::string& id) const;

 private:
  struct Instance {
    BlockKind kind;
    std::string id;
    QObject* object;
  };
  std::vector<std::unique_ptr<QPluginLoader>> loaders_;  // keeps libraries loaded
  std::vector<Instance> instances_;                      // in load order
  std::vector<PluginRecord> records_;
};

/// The record of a plugin the build left out, from its `<plugin>.unavailable.json` marker
/// ({"id", "kind", "reason"}): built = false, `error` = the reason.
PluginRecord read_unavailable_marker(const QString& path);

/// The folder holding installed resources (scenarios, robots, models): bin/../share/teleop-console
/// when it exists, otherwise the source tree's resources/ (running from a build tree).
QString resource_dir();

}  // namespace teleop::host
