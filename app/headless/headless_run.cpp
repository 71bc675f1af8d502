#include "headless_run.h"

#include <malloc.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <cstdio>
#include <filesystem>

#include "alignment_registration.h"
#include "run_loop.h"
#include "teleop/engine/run_writer.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/scenario_sections.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"
#include "teleop/host/scenario_paths.h"
#include "teleop/recording/csv_export.h"
#include "teleop/recording/episode_info.h"
#include "teleop/recording/episode_recorder.h"

namespace teleop::app {

namespace {

void print_err(const QString& s) { std::fprintf(stderr, "teleop-console: %s\n", qPrintable(s)); }

// Copies the embedded default scenario and its data into `dir` and returns the YAML path, so
// the output directory holds the exact inputs of the run.
QString materialize_default(const QString& dir, const QString& name) {
  QDir().mkpath(dir);
  const QDir embedded(QStringLiteral(":/scenarios"));
  for (const QString& name : embedded.entryList(QDir::Files)) {
    const QString target = QDir(dir).filePath(name);
    QFile::remove(target);
    if (!QFile::copy(embedded.filePath(name), target)) {
      throw std::runtime_error(("cannot write " + target).toStdString());
    }
    QFile::setPermissions(
        target, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup | QFile::ReadOther);
  }
  return QDir(dir).filePath(name + ".yaml");
}

double record_rate(const HeadlessOptions& opt) {
  if (opt.record_rate.isEmpty()) return recording::kDefaultRecordRateHz;
  bool ok = false;
  const double hz = opt.record_rate.toDouble(&ok);
  if (!ok || !(hz > 0)) {
    throw std::invalid_argument("--record-rate '" + opt.record_rate.toStdString() +
                                "': expected a positive number (Hz)");
  }
  return hz;
}

recording::EpisodeInfo episode_info(const Scenario& sc, const BlockRegistry& registry,
                                    const HeadlessOptions& opt, const std::string& open_loop) {
  recording::EpisodeInfo info =
      recording::episode_info(sc, registry, record_rate(opt), TELEOP_VERSION);
  if (!open_loop.empty()) info.attributes.emplace_back("operator_side", open_loop);
  return info;
}

// --replay-device: the scenario's device becomes device_replay on the episode. Returns the
// open-loop note for metrics.json, events.jsonl and the episode.
std::string replace_device(Scenario& sc, const BlockRegistry& registry, const QString& episode) {
  const BlockRegistry::Entry* e = registry.find(BlockKind::kDevice, "replay");
  if (e == nullptr) {
    throw std::runtime_error(
        "--replay-device: the replay device plugin (device_replay) is not available");
  }
  const std::string file = QFileInfo(episode).absoluteFilePath().toStdString();
  const std::string was = sc.device.plugin;
  sc.device.plugin = "replay";
  sc.device.values = ParamValues::defaults(e->info.params);
  sc.device.values.set_text("file", file, ParamType::kPath);
  return "open loop: the device (" + was + ") is replaced by device_replay of " + file +
         "; the recorded operator input does not react to this run's feedback";
}

}  // namespace

int export_episode_csv(const QString& episode, const QString& csv, bool quiet) {
  try {
    if (csv.isEmpty()) throw std::runtime_error("--export-csv needs --out FILE.csv");
    const long long rows = h5::export_csv(episode.toStdString(), csv.toStdString());
    if (!quiet) std::printf("exported   %lld rows to %s\n", rows, qPrintable(csv));
    return 0;
  } catch (const std::exception& e) {
    print_err(QStringLiteral("error: ") + QString::fromStdString(e.what()));
  }
  return 2;
}

void load_plugins(host::PluginHost& host, BlockRegistry& registry, const QStringList& dirs,
                  bool report) {
  host.load_all(host::PluginHost::search_path(dirs), registry);
  if (!report) return;
  for (const auto& r : host.records()) {
    if (!r.loaded && r.built)
      print_err(QStringLiteral("warning: plugin %1 skipped: %2").arg(r.path, r.error));
  }
}

QString default_scenario_name(const BlockRegistry* registry) {
  const QStringList prefs = host::default_scenario_preference();
  if (registry == nullptr) return prefs.first();
  // The first embedded scenario whose blocks this build's plugins can all build (the scenario
  // loader asks the registry; no plugin id is named here).
  for (const QString& name : prefs) {
    QFile f(QStringLiteral(":/scenarios/") + name + QStringLiteral(".yaml"));
    if (!f.open(QIODevice::ReadOnly)) continue;
    try {
      load_scenario_text(f.readAll().toStdString(), name.toStdString(), ".", {}, *registry);
      return name;
    } catch (const std::exception&) {
      // a plugin it needs is missing: try the next one
    }
  }
  return prefs.last();
}

int list_plugins(const QStringList& plugin_dirs) {
  host::PluginHost host;
  BlockRegistry registry;
  const QStringList path = host::PluginHost::search_path(plugin_dirs);
  host.load_all(path, registry);
  std::printf("search path:\n");
  for (const QString& p : path) std::printf("  %s\n", qPrintable(p));
  std::printf("%-24s %-9s %-11s %-8s %s\n", "id", "version", "kind", "status", "path");
  for (const auto& r : host.records()) {
    std::printf("%-24s %-9s %-11s %-8s %s\n", qPrintable(r.id.isEmpty() ? "?" : r.id),
                qPrintable(r.version.isEmpty() ? "?" : r.version),
                qPrintable(r.kind.isEmpty() ? "?" : r.kind),
                r.loaded ? "loaded" : (r.built ? "FAILED" : "missing"), qPrintable(r.path));
    if (!r.loaded) std::printf("%-24s reason: %s\n", "", qPrintable(r.error));
  }
  for (const BlockRegistry::Entry* e : registry.entries()) {  // in the console itself
    if (e->origin != "built-in") continue;
    std::printf("%-24s %-9s %-11s %-8s %s\n", e->info.id.c_str(), e->info.version.c_str(),
                to_string(e->info.kind), "built-in", "(teleop-engine)");
  }
  return 0;
}

namespace {
void print_table(const std::string& title, const std::string& intro, const ParamTable& table) {
  std::printf("\n### %s\n\n%s\n\n", title.c_str(), intro.c_str());
  if (table.empty()) {
    std::printf("(no parameters)\n");
    return;
  }
  std::printf("| key | type | unit | default | range | description |\n|---|---|---|---|---|---|\n");
  for (const ParamSpec& s : table) {
    std::string def = s.default_text;
    if (s.element_count() > 0) {
      def.clear();
      for (size_t i = 0; i < s.default_numbers.size(); ++i) {
        def += (i ? ", " : "") + (s.type == ParamType::kBool
                                      ? std::string(s.default_numbers[i] ? "true" : "false")
                                      : format_double(s.default_numbers[i]));
      }
      if (s.type == ParamType::kMat3) {
        def.clear();
        for (int r = 0; r < 3; ++r) {
          def += r ? ", [" : "[";
          for (int c = 0; c < 3; ++c)
            def +=
                (c ? ", " : "") + format_double(s.default_numbers[static_cast<size_t>(3 * r + c)]);
          def += "]";
        }
      }
      if (s.default_numbers.size() > 1) def = "[" + def + "]";
    }
    std::string range;
    if (!s.choices.empty()) {
      for (const auto& c : s.choices) range += (range.empty() ? "" : ", ") + c;
    } else if (s.element_count() > 0 && s.type != ParamType::kBool &&
               (s.min > -1e299 || s.max < 1e299)) {
      range = format_double(s.min) + " .. " + format_double(s.max);
    }
    std::printf("| `%s` | %s | %s | %s | %s | %s |\n", s.name.c_str(), to_string(s.type),
                s.unit.c_str(), def.c_str(), range.c_str(),
                (s.description + (s.live ? " *Applies live.*" : "")).c_str());
  }
}
}  // namespace

int print_parameter_reference(const QStringList& plugin_dirs) {
  host::PluginHost host;
  BlockRegistry registry;
  host.load_all(host::PluginHost::search_path(plugin_dirs), registry);
  print_table("Top level", "Keys at the top of the file.", run_param_table());
  for (const ScenarioSection& sec : scenario_sections()) {
    if (sec.table != nullptr)
      print_table("`" + std::string(sec.name) + ":`", sec.summary, sec.table());
  }
  for (const auto* e : registry.entries()) {
    // Transports take their keys from the `transport:` table above; they are listed there.
    if (e->info.kind == BlockKind::kTransport) continue;
    print_table("`" + std::string(to_string(e->info.kind)) + ": { plugin: " + e->info.id + " }`",
                e->info.description + " (version " + e->info.version + ")", e->info.params);
  }
  return 0;
}

int run_headless(const HeadlessOptions& opt) {
  try {
    host::PluginHost host;
    BlockRegistry registry;
    load_plugins(host, registry, opt.plugin_dirs, !opt.quiet);

    std::vector<std::string> sets;
    for (const QString& s : opt.sets) sets.push_back(s.toStdString());

    QString out_dir = opt.out_dir;
    QString scenario_path =
        host::resolve_scenario(opt.scenario);  // bare name: user, then installed
    if (scenario_path.isEmpty()) {
      const QString name = default_scenario_name(&registry);
      if (out_dir.isEmpty()) out_dir = QStringLiteral("results/") + name;
      scenario_path = materialize_default(QDir(out_dir).filePath(QStringLiteral("inputs")), name);
    }
    Scenario scenario = load_scenario(scenario_path.toStdString(), sets, registry);
    if (out_dir.isEmpty()) {
      out_dir = QStringLiteral("results/") + QFileInfo(scenario_path).completeBaseName();
    }
    std::string open_loop;
    if (!opt.replay_device.isEmpty())
      open_loop = replace_device(scenario, registry, opt.replay_device);
    Session session(scenario, registry, host::resource_dir().toStdString());
    if (opt.register_alignment) {
      print_alignment_registration(session, stdout);
      return 0;
    }
    RunWriter writer(out_dir.toStdString(), scenario);
    if (const std::string peer = session.link().peer(); !peer.empty() && !opt.quiet)
      std::printf("connected  %s\n", peer.c_str());  // who is on the other side (dds)
    if (!open_loop.empty()) {
      writer.annotate("operator_side", open_loop);
      if (!opt.quiet) std::printf("operator   %s\n", open_loop.c_str());
    }
    std::unique_ptr<recording::EpisodeRecorder> recorder;
    if (!opt.record.isEmpty()) {
      // zlib allocates ~270 kB of deflate state per compressed chunk; with glibc's defaults the
      // heap top is trimmed after each free (thousands of brk calls: 0.5 s of system time per
      // 30 s of Simbody run). Keep up to 64 MiB of freed heap and serve blocks < 4 MiB from it.
      mallopt(M_TRIM_THRESHOLD, 64 << 20);
      mallopt(M_MMAP_THRESHOLD, 4 << 20);
      recorder = std::make_unique<recording::EpisodeRecorder>(
          opt.record.toStdString(), episode_info(scenario, registry, opt, open_loop));
      writer.attach(recorder.get());
    }

    install_interrupt_handler();
    const double wall = run_session(session, writer, /*async=*/true);
    if (recorder) {
      recorder->finish(to_string(session.outcome()));
      if (!opt.quiet) {
        std::printf("episode    %s (%lld ticks, %lld rows at %g Hz, %lld flushes)\n",
                    qPrintable(QFileInfo(opt.record).absoluteFilePath()), recorder->raw_rows(),
                    recorder->act_rows(), record_rate(opt), recorder->flushes());
      }
    }

    const MetricsSummary m = session.metrics().summary();
    if (!opt.quiet) {
      const double sim = static_cast<double>(session.ticks_done()) / scenario.rate_hz;
      std::printf(
          "scenario   %s\noutcome    %s\nsimulated  %.3f s in %.3f s wall (%.0fx real time)\n"
          "force      mean %.2f N, peak %.2f N (board normal, in contact)\n"
          "paper      MD %.2f N, delta f_max %.2f N; %d saturation activation(s)\n"
          "results    %s\n",
          scenario.name.c_str(), to_string(session.outcome()), sim, wall,
          wall > 0 ? sim / wall : 0.0, m.mean_force_N, m.peak_force_N, m.md_N, m.delta_fmax_N,
          m.saturation_activations, qPrintable(QFileInfo(out_dir).absoluteFilePath()));
      const LinkStats ls = session.link().stats();
      if (std::string(session.link().name()) != "local" ||
          ls.to_remote_lost + ls.to_master_lost > 0)
        std::printf(
            "link       %s: %lld commands sent, %lld feedback samples received, "
            "lost %lld / %lld (to remote / to master), %lld bad packets\n",
            session.link().name(), static_cast<long long>(ls.to_remote_sent),
            static_cast<long long>(ls.to_master_sent), static_cast<long long>(ls.to_remote_lost),
            static_cast<long long>(ls.to_master_lost),
            static_cast<long long>(ls.bad_packets + session.link_bad_packets()));
      if (ls.foreign + ls.replayed > 0)
        std::printf("           dropped: %lld from other remotes or sessions, %lld replayed\n",
                    static_cast<long long>(ls.foreign), static_cast<long long>(ls.replayed));
    }
    return session.outcome() == Outcome::kSuccess ? 0 : 1;
  } catch (const ScenarioError& e) {
    print_err(QStringLiteral("error: ") + QString::fromStdString(e.what()));
  } catch (const ConfigError& e) {
    print_err(QStringLiteral("error: ") + QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    print_err(QStringLiteral("error: ") + QString::fromStdString(e.what()));
  }
  return 2;
}

}  // namespace teleop::app
