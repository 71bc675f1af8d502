#include "report_figures.h"

#include <QDir>
#include <QFileInfo>
#include <cmath>
#include <optional>

#include "bars_figure.h"
#include "chalk_figure.h"
#include "device_force_figure.h"
#include "figure_style.h"
#include "force_figure.h"
#include "passivity_figure.h"
#include "population_report.h"
#include "report_error.h"
#include "trial_data.h"

namespace teleop::report {
namespace {

QString trial_label(const TrialResult& r) {
  return QStringLiteral("seed %1, %2").arg(r.seed).arg(QString::fromStdString(r.outcome));
}

/// Loads one file of a trial folder with `read`, recording why it failed.
template <typename T, typename Read>
std::optional<T> load(const Batch& batch, const TrialResult& r, const char* file, Read read,
                      ReportFigures& out) {
  if (!QFileInfo(QString::fromStdString(batch.dir + "/trials")).isDir()) return std::nullopt;
  const std::string path = batch.dir + "/" + r.folder() + "/" + file;
  if (!QFileInfo::exists(QString::fromStdString(path))) {
    out.problems.push_back(QString::fromStdString(path) + QStringLiteral(": missing"));
    return std::nullopt;
  }
  try {
    return read(path);
  } catch (const ReportError& e) {
    out.problems.push_back(QString::fromUtf8(e.what()));
    return std::nullopt;
  }
}

std::string letters_of(const std::vector<std::string>& stems) {
  std::string s;
  for (const std::string& stem : stems) s += scenario_letter(stem);
  return s;
}

}  // namespace

QString file_safe(const std::string& text) {
  QString out;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? QChar(c) : QChar('_');
  }
  return out;
}

const TrialResult* choose_representative(const Batch& batch, const std::string& stem) {
  const auto trials = batch.trials_of(stem);
  if (trials.empty()) return nullptr;
  const auto stats = batch.stats(stem, "md_N");
  const TrialResult* best = nullptr;
  double best_distance = INFINITY;
  for (const TrialResult* r : trials) {
    const auto md = r->metric("md_N");
    if (r->outcome != "success" || !md || !stats) continue;
    const double d = std::fabs(*md - stats->median);
    if (d < best_distance) {
      best = r;
      best_distance = d;
    }
  }
  return best ? best : trials.front();
}

ReportFigures write_figures(const Batch& batch) {
  ReportFigures out;
  const QString dir = QString::fromStdString(batch.dir);
  if (!QDir(dir).mkpath(QStringLiteral("figures"))) {
    throw ReportError(batch.dir + "/figures", 0, "cannot create the figures folder");
  }
  const auto save = [&](const QString& name, bool ok, const QString& title,
                        const QString& caption) {
    const QString file = QStringLiteral("figures/") + name;
    if (ok) {
      out.figures.push_back({file, title, caption});
    } else {
      out.missing.push_back(title + QStringLiteral(": could not write ") + file);
    }
  };
  if (!QFileInfo(dir + QStringLiteral("/trials")).isDir()) {
    out.problems.push_back(dir + QStringLiteral("/trials: missing, no figure from the trial logs"));
  }
  // The population figures first: they need results.csv only.
  write_population_figures(batch, out);
  std::vector<ScenarioForces> forces;
  std::vector<ChalkPanel> chalk;
  std::vector<ScenarioBars> bars;
  for (const std::string& stem : batch.scenario_order()) {
    const QString label = scenario_label(stem);
    const TrialResult* rep = choose_representative(batch, stem);
    if (!rep) {
      out.missing.push_back(label + QStringLiteral(": no trials in results.csv, no figures"));
      continue;
    }
    out.representative[stem] = rep;
    // Forces: every trial's log, the representative one bold.
    ScenarioForces f;
    f.stem = stem;
    f.representative_label = trial_label(*rep) + QStringLiteral(" (representative)");
    bool have_rep = false;
    for (const TrialResult* r : batch.trials_of(stem)) {
      auto log = load<TrialLog>(batch, *r, "log.csv", read_trial_log, out);
      if (!log) continue;
      if (r == rep) {
        f.representative = std::move(*log);
        have_rep = true;
      } else {
        f.others.push_back(std::move(*log));
      }
    }
    const QString name = file_safe(stem);
    if (have_rep) {
      save(QStringLiteral("force-%1.png").arg(name),
           write_force_figure(f, dir + "/figures/force-" + name + ".png"),
           label + QStringLiteral(": board-normal force"),
           QStringLiteral("Board-normal end-effector force f_e,z vs time. Bold: the representative "
                          "trial (%1; the success whose MD is closest to the scenario median). "
                          "Thin grey: the other %2 trials. Grey band: the paper's freehand human "
                          "reference, mean −7.25 N to peak −12.16 N. Orange: reference "
                          "saturation active in the representative trial.")
               .arg(trial_label(*rep))
               .arg(f.others.size()));
      // A figure of the representative trial's log, `<prefix>-<name>.png`.
      const auto trial_figure = [&](const char* prefix, auto write, const QString& what,
                                    const QString& caption) {
        const QString file = QStringLiteral("%1-%2.png").arg(QLatin1String(prefix), name);
        save(file, write(stem, trial_label(*rep), f.representative, dir + "/figures/" + file),
             label + what, caption.arg(trial_label(*rep)));
      };
      if (scenario_letter(stem) == 'C' || scenario_letter(stem) == 'D') {
        trial_figure("device-force", write_device_force_figure,
                     QStringLiteral(": force rendered on the device"),
                     QStringLiteral("Force rendered on the haptic device f_h (device frame), "
                                    "components and magnitude, representative trial (%1); "
                                    "dashed: the device's 3.3 N force limit; orange: saturation "
                                    "active."));
      }
      if (has_passivity(f.representative)) {
        trial_figure("passivity", write_passivity_figure, QStringLiteral(": passivity energies"),
                     QStringLiteral("Time-domain passivity at the master port, representative "
                                    "trial (%1): energy the operator put into the loop (E_in) and "
                                    "got back (E_out), the observer energy E_obs (budget minus "
                                    "output; >= 0 means the loop is passive seen from the "
                                    "operator) and the energy the passivity controller "
                                    "dissipated (E_diss)."));
      }
      f.others.clear();  // the stacked figure shows the representative trials only
      f.others.shrink_to_fit();
      forces.push_back(std::move(f));
    } else {
      out.missing.push_back(label + QStringLiteral(": force figure (no readable log.csv of the "
                                                   "representative trial %1)")
                                        .arg(QString::fromStdString(rep->folder())));
      if (scenario_letter(stem) == 'C' || scenario_letter(stem) == 'D') {
        out.missing.push_back(label + QStringLiteral(": rendered-force figure (same reason)"));
      }
    }
    // Chalk: the representative trial's trace.
    if (auto strokes = load<Strokes>(batch, *rep, "trace.csv", read_trace, out)) {
      chalk.push_back(
          {stem, label + QStringLiteral(" — ") + trial_label(*rep), std::move(*strokes)});
    } else {
      out.missing.push_back(label + QStringLiteral(": chalk trace (no readable trace.csv in %1)")
                                        .arg(QString::fromStdString(rep->folder())));
    }
    // Bars: from the statistics, whatever the trial folders.
    ScenarioBars b;
    b.stem = stem;
    for (auto [metric, value] :
         {std::pair{"md_N", &b.md}, std::pair{"delta_fmax_N", &b.delta_fmax}}) {
      if (const auto s = batch.stats(stem, metric)) {
        value->median = s->median;
        value->q1 = s->q1;
        value->q3 = s->q3;
      }
    }
    if (const auto paper = paper_values(stem)) {
      b.md.paper = paper->md_N;
      b.delta_fmax.paper = paper->delta_fmax_N;
    }
    bars.push_back(b);
  }
  // The stacked A/B/C force figure.
  std::vector<const ScenarioForces*> stack;
  std::vector<std::string> stacked;
  for (const char letter : {'A', 'B', 'C', 'D'}) {
    for (const ScenarioForces& f : forces) {
      if (scenario_letter(f.stem) == letter) {
        stack.push_back(&f);
        stacked.push_back(f.stem);
        break;
      }
    }
  }
  if (!stack.empty()) {
    const QString letters = QString::fromStdString(letters_of(stacked));
    save(QStringLiteral("stacked-force-%1.png").arg(letters),
         write_force_stack(stack, dir + "/figures/stacked-force-" + letters + ".png"),
         QStringLiteral("Scenarios %1: board-normal force").arg(letters),
         QStringLiteral("Board-normal force of the representative trials of scenarios %1, one "
                        "time axis and one force range (as the paper's force figures). Grey "
                        "band: freehand reference; orange: saturation active.")
             .arg(letters));
  } else {
    out.missing.push_back(
        QStringLiteral("stacked A/B/C force figure: no A, B or C scenario with "
                       "a readable log"));
  }
  // Chalk boards at a common scale.
  std::vector<const ChalkPanel*> boards;
  for (const ChalkPanel& c : chalk) boards.push_back(&c);
  for (const ChalkPanel& c : chalk) {
    const QString file = QStringLiteral("chalk-%1.png").arg(file_safe(c.stem));
    save(file, write_chalk_figure(c, chalk_extent({&c}), dir + "/figures/" + file),
         scenario_label(c.stem) + QStringLiteral(": what was written"),
         QStringLiteral("Chalk trace of the representative trial (%1) in the board-surface frame, "
                        "equal scale in x and y; a new stroke starts "
                        "where the chalk left the board; width and opacity follow the normal "
                        "force.")
             .arg(c.label));
  }
  if (boards.size() > 1) {
    save(QStringLiteral("side-by-side-chalk.png"),
         write_chalk_composite(boards, dir + "/figures/side-by-side-chalk.png"),
         QStringLiteral("All scenarios: what was written"),
         QStringLiteral("The chalk traces of the representative trials side by side, at one "
                        "scale (like the paper's photos of the three outcomes)."));
  }
  if (!bars.empty()) {
    save(QStringLiteral("deviation-bars.png"),
         write_bars_figure(bars, dir + "/figures/deviation-bars.png"),
         QStringLiteral("MD and Δf̄: ours vs the paper"),
         QStringLiteral("Median MD and Δf̄ per scenario over all trials (whiskers: interquartile "
                        "range), next to the paper's values (hatched; A 48.32 / 80.40 N, B "
                        "54.88 / 137.21 N, C 1.40 / 14.22 N)."));
  }
  return out;
}

}  // namespace teleop::report
