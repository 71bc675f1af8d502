// teleop-remote: the robot side of a networked teleoperation, a long-running server. Loads the
// plugins and the scenario like teleop-console, then runs the controller, safety check and
// remote robot in real time, serving the master over DDS (docs/network.md).
//
//   teleop-remote --scenario FILE [--set key=value]... [--out DIR] [--seconds S] (--help)
//
// Exit codes: 0 stopped (SIGINT/SIGTERM or --seconds), 2 bad input or DDS setup failure.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>
#include <atomic>
#include <csignal>
#include <cstdio>

#include "teleop/engine/scenario.h"
#include "teleop/host/plugin_host.h"
#include "teleop/host/run_options.h"
#include "teleop/host/scenario_paths.h"
#include "teleop/net/dds.h"

#ifndef TELEOP_VERSION
#define TELEOP_VERSION "0"
#endif

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("teleop-remote"));
  QCoreApplication::setApplicationVersion(QStringLiteral(TELEOP_VERSION));
  QCommandLineParser cli;
  cli.setApplicationDescription(QStringLiteral(
      "Teleop Console's robot side: runs the admittance controller, the remote safety checks and\n"
      "the robot (or its simulation) of a scenario with transport: { plugin: dds }, in real time,\n"
      "serving a teleop-console master over Cyclone DDS (docs/network.md). It serves one master\n"
      "at a time; with transport.dds.security: { keystore: DIR, identity: remote } only\n"
      "participants with a certificate of that keystore take part, encrypted (teleop-console\n"
      "keystore). Runs until SIGINT or SIGTERM, or --seconds. Exit codes: 0 stopped, 2 bad\n"
      "input, DDS setup failure or a missing, expired or mismatched keystore."));
  cli.addHelpOption();
  cli.addVersionOption();
  // The options it shares with teleop-console, declared once (teleop/host/run_options.h).
  const teleop::host::RunOptions run;
  const QCommandLineOption& scenario_opt = run.scenario;
  const QCommandLineOption& set_opt = run.set;
  const QCommandLineOption& plugin_opt = run.plugin_path;
  QCommandLineOption out_opt = run.out;
  out_opt.setDescription(QStringLiteral("Write remote_log.csv and remote_events.jsonl here."));
  QCommandLineOption quiet_opt = run.quiet;
  quiet_opt.setDescription(QStringLiteral("No start and summary lines."));
  const QCommandLineOption seconds_opt(QStringLiteral("seconds"),
                                       QStringLiteral("Stop after S seconds (default: never)."),
                                       QStringLiteral("S"));
  cli.addOptions({scenario_opt, set_opt, out_opt, seconds_opt, plugin_opt, quiet_opt});
  if (!cli.parse(app.arguments())) {
    std::fprintf(stderr, "teleop-remote: %s (see --help)\n", qPrintable(cli.errorText()));
    return 2;
  }
  if (cli.isSet(QStringLiteral("help"))) cli.showHelp(0);
  if (cli.isSet(QStringLiteral("version"))) cli.showVersion();
  if (!cli.positionalArguments().isEmpty()) {
    std::fprintf(stderr, "teleop-remote: unexpected argument '%s' (see --help)\n",
                 qPrintable(cli.positionalArguments().first()));
    return 2;
  }
  const QString scenario = cli.value(scenario_opt);
  const QStringList plugin_dirs = cli.values(plugin_opt);
  std::vector<std::string> sets;
  for (const QString& v : cli.values(set_opt)) sets.push_back(v.toStdString());
  teleop::net::RemoteServerOptions opt;
  opt.out_dir = cli.value(out_opt).toStdString();
  opt.quiet = cli.isSet(quiet_opt);
  if (cli.isSet(seconds_opt)) {
    bool ok = false;
    opt.max_seconds = cli.value(seconds_opt).toDouble(&ok);
    if (!ok || !(opt.max_seconds > 0.0)) {
      std::fprintf(stderr, "teleop-remote: --seconds: expected a positive number, got '%s'\n",
                   qPrintable(cli.value(seconds_opt)));
      return 2;
    }
  }
  if (scenario.isEmpty()) {
    std::fprintf(stderr, "teleop-remote: --scenario FILE is required (see --help)\n");
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  opt.stop = &g_stop;
  try {
    teleop::host::PluginHost host;
    teleop::BlockRegistry registry;
    host.load_all(teleop::host::PluginHost::search_path(plugin_dirs), registry);
    // The server is the other end of `dds`: it knows the transport without its plugin.
    registry.add(teleop::net::dds_transport_info(),
                 teleop::TransportFactoryFn(teleop::net::make_dds_link));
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
