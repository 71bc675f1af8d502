// teleop-remote: the robot side of a networked teleoperation, a long-running server. Loads the
// plugins and the scenario like teleop-console, then runs the controller, safety check and
// remote robot in real time, serving the master over DDS (docs/network.md).
//
//   teleop-remote --scenario FILE [--set key=value]... [--out DIR] [--seconds S]
//
// Exit codes: 0 stopped (SIGINT/SIGTERM or --seconds), 2 bad input or DDS setup failure.
#include <QCoreApplication>
#include <QStringList>
#include <atomic>
#include <csignal>
#include <cstdio>

#include "teleop/engine/scenario.h"
#include "teleop/host/plugin_host.h"
#include "teleop/host/scenario_paths.h"
#include "teleop/net/dds.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

int usage() {
  std::fprintf(stderr,
               "usage: teleop-remote --scenario FILE [--set key.path=value]... [--out DIR]\n"
               "                     [--seconds S] [--plugin-path DIR]... [--quiet]\n");
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QString scenario;
  QStringList plugin_dirs;
  std::vector<std::string> sets;
  teleop::net::RemoteServerOptions opt;
  const QStringList args = app.arguments();
  for (int i = 1; i < args.size(); ++i) {
    const QString& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--scenario" && has_value)
      scenario = args[++i];
    else if (a == "--set" && has_value)
      sets.push_back(args[++i].toStdString());
    else if (a == "--out" && has_value)
      opt.out_dir = args[++i].toStdString();
    else if (a == "--plugin-path" && has_value)
      plugin_dirs << args[++i];
    else if (a == "--seconds" && has_value)
      opt.max_seconds = args[++i].toDouble();
    else if (a == "--quiet")
      opt.quiet = true;
    else
      return usage();
  }
  if (scenario.isEmpty()) return usage();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  opt.stop = &g_stop;
  try {
    teleop::net::register_dds_transport();
    teleop::host::PluginHost host;
    teleop::BlockRegistry registry;
    host.load_all(teleop::host::PluginHost::search_path(plugin_dirs), registry);
    const QString path = teleop::host::resolve_scenario(scenario);
    teleop::Scenario sc = teleop::load_scenario(path.toStdString(), sets, registry);
    if (sc.transport.text("plugin") != "dds") {
      std::fprintf(stderr,
                   "teleop-remote: %s: key 'transport.plugin': the remote serves over "
                   "dds; set transport: { plugin: dds } (got '%s')\n",
                   sc.source_file.c_str(), sc.transport.text("plugin").c_str());
      return 2;
    }
    teleop::net::run_remote_server(sc, registry, teleop::host::resource_dir().toStdString(), opt);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-remote: error: %s\n", e.what());
    return 2;
  }
}
