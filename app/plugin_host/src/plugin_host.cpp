#include "teleop/host/plugin_host.h"

#include <dlfcn.h>
#include <link.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPluginLoader>
#include <algorithm>
#include <string>
#include <vector>

#include "teleop/engine/remote_link.h"
#include "teleop/sdk/metadata.h"
#include "teleop/sdk/plugin.h"

// ASan (GCC, clang) or LSan (clang): the leak check runs at exit.
#if defined(__SANITIZE_ADDRESS__)
#define TELEOP_LEAK_CHECKED_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(leak_sanitizer)
#define TELEOP_LEAK_CHECKED_BUILD 1
#endif
#endif

namespace teleop::host {

namespace {

#ifdef TELEOP_LEAK_CHECKED_BUILD
// LeakSanitizer runs after the process's destructors and reads only the globals of libraries still
// mapped then. Libraries unloaded at exit (Mesa's GL driver: libglvnd dlclose()s it when Qt
// closes the X display) turn what their globals hold into "leaks" from "<unknown module>".
// Marking every mapped library RTLD_NODELETE keeps them all until the leak check.
void keep_libraries_mapped() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && info->dlpi_name[0] != '\0') {
          static_cast<std::vector<std::string>*>(out)->emplace_back(info->dlpi_name);
        }
        return 0;
      },
      &names);
  for (const std::string& n : names) dlopen(n.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
}
#endif

}  // namespace

PluginHost::PluginHost() {
#ifdef TELEOP_LEAK_CHECKED_BUILD
  // Post routines run first in ~QGuiApplication / ~QCoreApplication, before the platform
  // integration (and with it the GL driver) is torn down.
  static const bool registered = (qAddPostRoutine(keep_libraries_mapped), true);
  (void)registered;
#endif
}
PluginHost::~PluginHost() = default;

namespace {

QString exe_dir() {
  const QString dir = QCoreApplication::applicationDirPath();
  return dir.isEmpty() ? QString() : dir;
}

template <typename Iface, typename Fn>
BlockRegistry::Factory make_factory(Iface* plugin) {
  return Fn([plugin](const ParamValues& v, const BlockContext& c) { return plugin->create(v, c); });
}

}  // namespace

// True when the executable runs from this build tree (not from an installed or unpacked copy,
// which must never pick up plugins from the build tree it was packaged from).
static bool running_from_build_tree() {
  const QString build = QFileInfo(QStringLiteral(TELEOP_BUILD_TREE_DIR)).canonicalFilePath();
  const QString exe = QFileInfo(exe_dir()).canonicalFilePath();
  return !build.isEmpty() && !exe.isEmpty() &&
         (exe + QLatin1Char('/')).startsWith(build + QLatin1Char('/'));
}

QStringList PluginHost::search_path(const QStringList& user_dirs) {
  QStringList candidates;
  if (running_from_build_tree()) candidates << QStringLiteral(TELEOP_BUILD_PLUGIN_DIR);
  if (!exe_dir().isEmpty()) {
    candidates << QDir(exe_dir()).filePath(QStringLiteral("../" TELEOP_PLUGIN_SUBDIR));
  }
  const QString env = qEnvironmentVariable("TELEOP_PLUGIN_PATH");
  candidates << env.split(QLatin1Char(':'), Qt::SkipEmptyParts);
  candidates << user_dirs;
  QStringList out;
  QStringList canonical;
  for (const QString& c : candidates) {
    if (c.trimmed().isEmpty()) continue;
    const QString canon = QFileInfo(c).canonicalFilePath();
    if (canon.isEmpty() || canonical.contains(canon)) continue;  // missing or already listed
    canonical << canon;
    out << canon;
  }
  return out;
}

void PluginHost::load_all(const QStringList& dirs, BlockRegistry& registry) {
  std::vector<PluginRecord> unbuilt;
  for (const QString& d : dirs) {
    const QFileInfoList files =
        QDir(d).entryInfoList({QStringLiteral("*.so")}, QDir::Files | QDir::Readable, QDir::Name);
    for (const QFileInfo& f : files) load_file(f.absoluteFilePath(), registry);
    const QFileInfoList markers = QDir(d).entryInfoList({QStringLiteral("*.unavailable.json")},
                                                        QDir::Files | QDir::Readable, QDir::Name);
    for (const QFileInfo& f : markers)
      unbuilt.push_back(read_unavailable_marker(f.absoluteFilePath()));
  }
  for (PluginRecord& u : unbuilt) {
    const bool found = std::any_of(records_.begin(), records_.end(), [&](const PluginRecord& r) {
      return r.loaded && r.id == u.id && r.kind == u.kind;
    });
    const bool listed = std::any_of(records_.begin(), records_.end(), [&](const PluginRecord& r) {
      return !r.built && r.id == u.id && r.kind == u.kind;
    });
    if (!found && !listed) records_.push_back(std::move(u));  // once, from the first folder
  }
}

PluginRecord read_unavailable_marker(const QString& path) {
  PluginRecord rec;
  rec.path = path;
  rec.built = false;
  QFile f(path);
  const QJsonObject o =
      f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
  rec.id = o.value(QStringLiteral("id")).toString();
  rec.kind = o.value(QStringLiteral("kind")).toString();
  rec.error = o.value(QStringLiteral("reason")).toString();
  if (rec.error.isEmpty()) rec.error = QStringLiteral("not built (unreadable marker)");
  return rec;
}

PluginRecord PluginHost::load_file(const QString& path, BlockRegistry& registry) {
  PluginRecord rec;
  rec.path = path;
  auto loader = std::make_unique<QPluginLoader>(path);
  // Loaded plugins stay mapped until the process ends (RTLD_NODELETE), as Qt's own plugins do:
  // blocks, panels and factories point into them, and LeakSanitizer names their frames at exit.
  loader->setLoadHints(QLibrary::PreventUnloadHint);
  auto reject = [&](const QString& why) {
    rec.error = why;
    records_.push_back(rec);
    return rec;
  };
  const QJsonObject meta = loader->metaData();  // reads the file; does not run plugin code
  if (meta.isEmpty()) return reject(QStringLiteral("not a Qt plugin (no plugin metadata found)"));
  const QJsonObject md = meta.value(QStringLiteral("MetaData")).toObject();
  if (md.isEmpty())
    return reject(QStringLiteral("plugin has no Teleop Console metadata (MetaData)"));
  BlockInfo info;
  int api = -1;
  try {
    info = sdk::block_info_from_json(md, &api);
  } catch (const ConfigError& e) {
    return reject(QString::fromStdString(e.what()));
  }
  rec.id = QString::fromStdString(info.id);
  rec.kind = QString::fromLatin1(to_string(info.kind));
  rec.version = QString::fromStdString(info.version);
  if (api != kBlockApiVersion) {
    return reject(QStringLiteral("API version mismatch: plugin built for block API %1, this "
                                 "console provides %2")
                      .arg(api)
                      .arg(kBlockApiVersion));
  }
  const QString iid = meta.value(QStringLiteral("IID")).toString();
  if (iid != sdk::expected_iid(info.kind)) {
    return reject(QStringLiteral("interface id '%1' does not match a %2 plugin of API %3 "
                                 "(expected '%4')")
                      .arg(iid, rec.kind)
                      .arg(kBlockApiVersion)
                      .arg(sdk::expected_iid(info.kind)));
  }
  QObject* obj = loader->instance();
  if (!obj) return reject(QStringLiteral("cannot load: ") + loader->errorString());
  BlockRegistry::Factory factory;
  switch (info.kind) {
    case BlockKind::kDevice:
      if (auto* p = qobject_cast<sdk::DevicePlugin*>(obj))
        factory = make_factory<sdk::DevicePlugin, DeviceFactoryFn>(p);
      break;
    case BlockKind::kController:
      if (auto* p = qobject_cast<sdk::ControllerPlugin*>(obj))
        factory = make_factory<sdk::ControllerPlugin, ControllerFactoryFn>(p);
      break;
    case BlockKind::kFeedback:
      if (auto* p = qobject_cast<sdk::FeedbackPlugin*>(obj))
        factory = make_factory<sdk::FeedbackPlugin, FeedbackFactoryFn>(p);
      break;
    case BlockKind::kTransport:
      if (auto* p = qobject_cast<sdk::TransportPlugin*>(obj)) {
        factory = TransportFactoryFn(
            [p](const Scenario& sc, const TransportContext& c) { return p->create(sc, c); });
      }
      break;
    case BlockKind::kRemote:
      if (auto* p = qobject_cast<sdk::RemotePlugin*>(obj))
        factory = make_factory<sdk::RemotePlugin, RemoteFactoryFn>(p);
      break;
  }
  const bool ok = std::visit([](const auto& f) { return static_cast<bool>(f); }, factory);
  if (!ok) {
    loader->unload();
    return reject(
        QStringLiteral("plugin object does not implement the %1 interface").arg(rec.kind));
  }
  instances_.push_back({info.kind, info.id, obj});
  registry.add(std::move(info), std::move(factory), path.toStdString());
  rec.loaded = true;
  loaders_.push_back(std::move(loader));
  records_.push_back(rec);
  return rec;
}

QObject* PluginHost::instance(BlockKind kind, const std::string& id) const {
  for (auto it = instances_.rbegin(); it != instances_.rend(); ++it) {
    if (it->kind == kind && it->id == id) return it->object;
  }
  return nullptr;
}

QString resource_dir() {
  const QString installed = QDir(exe_dir()).filePath(QStringLiteral("../" TELEOP_DATA_SUBDIR));
  if (!exe_dir().isEmpty() && QFileInfo(installed).isDir())
    return QFileInfo(installed).canonicalFilePath();
  return QStringLiteral(TELEOP_SOURCE_RESOURCE_DIR);
}

}  // namespace teleop::host
