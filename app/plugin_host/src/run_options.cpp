#include "teleop/host/run_options.h"

namespace teleop::host {

RunOptions::RunOptions()
    : scenario(QStringLiteral("scenario"),
               QStringLiteral("Scenario YAML file, or a bare name (no slash, .yaml optional) "
                              "looked up in $XDG_DATA_HOME/teleop-console/scenarios, then the "
                              "installed scenarios."),
               QStringLiteral("FILE|NAME")),
      seed(QStringLiteral("seed"),
           QStringLiteral("Override the seed (batch: the base seed BASE, trial k runs with "
                          "BASE+k)."),
           QStringLiteral("N")),
      duration(QStringLiteral("duration"), QStringLiteral("Override the duration (s)."),
               QStringLiteral("S")),
      set(QStringLiteral("set"),
          QStringLiteral("Override a scenario key, e.g. controller.stiffness=[500,500,500]. "
                         "Repeatable."),
          QStringLiteral("KEY=VALUE")),
      plugin_path(QStringLiteral("plugin-path"), QStringLiteral("Extra plugin folder. Repeatable."),
                  QStringLiteral("DIR")),
      out(QStringLiteral("out"),
          QStringLiteral("Output directory (default: results/<scenario>; batch: results/batch; "
                         "ignored by the GUI)."),
          QStringLiteral("DIR")),
      quiet(QStringLiteral("quiet"), QStringLiteral("Print errors only.")),
      record(QStringLiteral("record"),
             QStringLiteral("Record the run from its start as an HDF5 episode (ALOHA/ACT "
                            "layout + /raw/; docs/recording.md)."),
             QStringLiteral("FILE.h5")) {}

void RunOptions::add_to(QCommandLineParser& cli) const {
  cli.addOptions({scenario, seed, duration, set, plugin_path, out, quiet, record});
}

QStringList RunOptions::overrides(const QCommandLineParser& cli) const {
  const auto value = [&](const QCommandLineOption& o) {
    return cli.isSet(o) ? std::optional<QString>(cli.value(o)) : std::nullopt;
  };
  return run_overrides(value(seed), value(duration), cli.values(set));
}

GuiOptions::GuiOptions()
    : screenshot(QStringLiteral("screenshot"),
                 QStringLiteral("GUI: run, save a PNG of the window, exit."),
                 QStringLiteral("FILE")),
      run_for(QStringLiteral("run-for"),
              QStringLiteral("GUI, with --screenshot: seconds of real-time running (default 5)."),
              QStringLiteral("S"), QStringLiteral("5")),
      episode(QStringLiteral("episode"),
              QStringLiteral("GUI: open an HDF5 episode in the timeline."),
              QStringLiteral("FILE.h5")),
      at(QStringLiteral("at"),
         QStringLiteral("GUI, with --episode: show the episode at this time (s)."),
         QStringLiteral("S"), QStringLiteral("0")) {}

void GuiOptions::add_to(QCommandLineParser& cli) const {
  cli.addOptions({screenshot, run_for, episode, at});
}

QString GuiOptions::first_set(const QCommandLineParser& cli) const {
  for (const QCommandLineOption* o : {&screenshot, &run_for, &episode, &at}) {
    if (cli.isSet(*o)) return o->names().first();
  }
  return {};
}

QStringList run_overrides(const std::optional<QString>& seed,
                          const std::optional<QString>& duration, const QStringList& sets) {
  QStringList out;
  if (seed) out << QStringLiteral("seed=") + *seed;
  if (duration) out << QStringLiteral("duration=") + *duration;
  out << sets;
  return out;
}

}  // namespace teleop::host
