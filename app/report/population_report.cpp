#include "population_report.h"

#include <QStringList>
#include <algorithm>
#include <map>
#include <set>

#include "figure_style.h"

namespace teleop::report {
namespace {

/// How a metric is named in the population figures.
struct MetricNames {
  QString name;   ///< in titles: "MD"
  QString axis;   ///< on the value axis: "MD [N]"
  QString title;  ///< above a panel
};

MetricNames metric_names(const std::string& metric) {
  if (metric == "md_N") {
    return {QStringLiteral("MD"), QStringLiteral("MD [N]"), QStringLiteral("mean deviation MD")};
  }
  if (metric == "delta_fmax_N") {
    return {QStringLiteral("Δf̄"), QStringLiteral("Δf̄ [N]"), QStringLiteral("peak deviation Δf̄")};
  }
  if (metric == "peak_force_N") {
    return {QStringLiteral("peak f_e,z"), QStringLiteral("peak f_e,z [N]"),
            QStringLiteral("peak board-normal force f_e,z")};
  }
  if (metric == "mean_force_N") {
    return {QStringLiteral("mean f_e,z"), QStringLiteral("mean f_e,z [N]"),
            QStringLiteral("mean board-normal force f_e,z")};
  }
  const QString m = QString::fromStdString(metric);
  return {m, m, m};
}

/// The built-in paper values (figure_style.h), for batches without claims.
std::optional<double> builtin_reference(const std::string& stem, const std::string& metric) {
  if (stem == "freehand") {
    if (metric == "mean_force_N") return kPaperHumanMeanN;
    if (metric == "peak_force_N") return kPaperHumanPeakN;
    if (metric == "md_N" || metric == "delta_fmax_N") return 0.0;
    return std::nullopt;
  }
  const auto paper = paper_values(stem);
  if (!paper) return std::nullopt;
  if (metric == "md_N") return paper->md_N;
  if (metric == "delta_fmax_N") return paper->delta_fmax_N;
  if (metric == "peak_force_N") return kPaperHumanPeakN - paper->delta_fmax_N;
  return std::nullopt;
}

/// "Over the operators: one point per trial (20 operators)" (the count when every scenario has
/// the same number of trials).
QString distribution_title(const Batch& batch) {
  std::set<size_t> counts;
  for (const std::string& stem : batch.scenario_order()) {
    if (const size_t n = batch.trials_of(stem).size()) counts.insert(n);
  }
  QString title = QStringLiteral("Over the operators: one point per trial");
  if (counts.size() == 1) {
    const size_t n = *counts.begin();
    title += n == 1 ? QStringLiteral(" (one operator)") : QStringLiteral(" (%1 operators)").arg(n);
  }
  return title;
}

}  // namespace

QString population_label(const Batch& batch, const std::string& stem) {
  for (const ClaimSet& set : batch.claims) {
    const auto name = set.short_name(stem);
    if (!name) continue;
    const bool prefix = stem == *name || stem.rfind(*name + "-", 0) == 0;
    if (!prefix && stem.size() <= 12) return QString::fromStdString(stem);
    return QString::fromStdString(*name);
  }
  if (const char letter = scenario_letter(stem)) {
    const auto stems = batch.scenario_order();
    const auto same = std::count_if(stems.begin(), stems.end(), [&](const std::string& s) {
      return scenario_letter(s) == letter;
    });
    if (same == 1) return QString(QChar(letter));
  }
  // The stem, broken after '-' into lines of at most 12 characters.
  QStringList lines;
  QString line;
  for (const QString& part : QString::fromStdString(stem).split('-')) {
    const QString piece = line.isEmpty() ? part : line + '-' + part;
    if (!line.isEmpty() && piece.size() > 12) {
      lines << line + '-';
      line = part;
    } else {
      line = piece;
    }
  }
  lines << line;
  return lines.join('\n');
}

QString label_key(const Batch& batch) {
  QStringList pairs;
  for (const std::string& stem : batch.scenario_order()) {
    const QString label = population_label(batch, stem);
    if (QString(label).remove('\n') != QString::fromStdString(stem)) {
      pairs << label + QStringLiteral(" = ") + QString::fromStdString(stem);
    }
  }
  return pairs.isEmpty() ? QString()
                         : QStringLiteral(" Scenarios: ") + pairs.join(QStringLiteral(", ")) + '.';
}

std::optional<double> paper_reference(const Batch& batch, const std::string& stem,
                                      const std::string& metric) {
  if (const auto r = batch.reference(stem, metric)) return r;
  return builtin_reference(stem, metric);
}

std::vector<StripPanel> distribution_panels(const Batch& batch) {
  std::vector<StripPanel> panels;
  for (const std::string metric : {"md_N", "delta_fmax_N", "peak_force_N"}) {
    const MetricNames names = metric_names(metric);
    StripPanel panel{names.title, names.axis, {}};
    bool any = false;
    for (const std::string& stem : batch.scenario_order()) {
      const auto trials = batch.trials_of(stem);
      if (trials.empty()) continue;
      StripColumn column{population_label(batch, stem), {}, paper_reference(batch, stem, metric)};
      for (const TrialResult* r : trials) {
        if (const auto v = r->metric(metric); v && std::isfinite(*v)) {
          column.points.push_back({*v, r->outcome});
        }
      }
      any = any || !column.points.empty();
      panel.columns.push_back(std::move(column));
    }
    if (any) panels.push_back(std::move(panel));
  }
  return panels;
}

PairedView paired_view(const Batch& batch, const PairedComparison& c) {
  const MetricNames names = metric_names(c.metric);
  PairedView view{population_label(batch, c.other),
                  population_label(batch, c.scenario),
                  names.axis,
                  names.name,
                  {}};
  // Multi-line labels (no claims short name) would break the title: use one line.
  view.left_label.replace('\n', ' ');
  view.right_label.replace('\n', ' ');
  std::map<long long, double> left;
  for (const TrialResult* r : batch.trials_of(c.other)) {
    if (const auto v = r->metric(c.metric); v && std::isfinite(*v)) left.emplace(r->seed, *v);
  }
  for (const TrialResult* r : batch.trials_of(c.scenario)) {
    const auto l = left.find(r->seed);
    const auto v = r->metric(c.metric);
    if (l != left.end() && v && std::isfinite(*v)) view.points.push_back({r->seed, l->second, *v});
  }
  return view;
}

std::vector<PairedComparison> paired_comparisons(const Batch& batch) {
  std::vector<PairedComparison> out;
  for (const ClaimSet& set : batch.claims) {
    for (const PairedComparison& p : set.paired) {
      const bool seen = std::any_of(out.begin(), out.end(), [&](const PairedComparison& q) {
        return q.scenario == p.scenario && q.other == p.other && q.metric == p.metric;
      });
      if (!seen) out.push_back(p);
    }
  }
  return out;
}

void write_population_figures(const Batch& batch, ReportFigures& out) {
  if (batch.results.empty()) return;
  const QString figures = QString::fromStdString(batch.dir) + QStringLiteral("/figures/");
  const auto save = [&](const QString& name, bool ok, const QString& title,
                        const QString& caption) {
    if (ok) {
      out.figures.push_back({QStringLiteral("figures/") + name, title, caption});
    } else {
      out.missing.push_back(title + QStringLiteral(": could not write figures/") + name);
    }
  };
  const QString reference_source =
      batch.claims.empty() ? QStringLiteral("the paper's table")
                           : QStringLiteral("the \"reference\" of the claims file \"%1\"")
                                 .arg(QString::fromStdString(batch.claims.front().name));
  const std::vector<StripPanel> panels = distribution_panels(batch);
  if (panels.empty()) {
    out.missing.push_back(
        QStringLiteral("distributions over the operators: no trial has MD, Δf̄ or peak force"));
  } else {
    save(QStringLiteral("population-distributions.png"),
         write_distribution_figure(panels, distribution_title(batch),
                                   figures + QStringLiteral("population-distributions.png")),
         QStringLiteral("Distributions over the operators"),
         QStringLiteral("MD, Δf̄ and the peak board-normal force f_e,z of every trial (trial k "
                        "of each scenario is operator k), jittered sideways and coloured by "
                        "outcome; box: first quartile, median, third quartile; whiskers: "
                        "smallest and largest value. Red diamond: the paper's value (its single "
                        "human, one attempt per scenario), from %1. A trial that ended early "
                        "(safety stop, broken chalk) shows the metrics of the part it ran.%2")
             .arg(reference_source, label_key(batch)));
  }
  for (const PairedComparison& c : paired_comparisons(batch)) {
    const PairedView view = paired_view(batch, c);
    const QString what = QStringLiteral("%1: %2 vs %3 per operator")
                             .arg(view.metric_name, view.right_label, view.left_label);
    if (view.points.empty()) {
      out.missing.push_back(what + QStringLiteral(": no operator (seed) has %1 in both %2 and %3")
                                       .arg(QString::fromStdString(c.metric),
                                            QString::fromStdString(c.scenario),
                                            QString::fromStdString(c.other)));
      continue;
    }
    const QString file = QStringLiteral("paired-%1-%2-vs-%3.png")
                             .arg(file_safe(c.metric), file_safe(c.scenario), file_safe(c.other));
    save(file, write_paired_figure(view, figures + file), what,
         QStringLiteral("%1 of each operator (trials paired by seed: the same simulated person) "
                        "in %2 (%3) and %4 (%5). Left: a line per operator; blue where %2's "
                        "value is below %4's, red where it is not. Right: %2 against %4, the "
                        "dashed diagonal is equal values; operators above it are labelled by "
                        "seed. Compared by the claims file's paired claim.")
             .arg(view.metric_name, view.right_label, QString::fromStdString(c.scenario),
                  view.left_label, QString::fromStdString(c.other)));
  }
  std::vector<OutcomeColumn> outcomes;
  for (const std::string& stem : batch.scenario_order()) {
    OutcomeColumn column{population_label(batch, stem), {}};
    for (const std::string& outcome : kOutcomes) {
      column.counts[outcome_group(outcome)] += batch.outcome_count(stem, outcome);
    }
    outcomes.push_back(std::move(column));
  }
  save(QStringLiteral("outcome-counts.png"),
       write_outcome_figure(outcomes, figures + QStringLiteral("outcome-counts.png")),
       QStringLiteral("Outcomes per scenario"),
       QStringLiteral("How the trials of each scenario ended: success, safety stop (a "
                      "safety check, e.g. the sensed force above safety.force_limit, held the "
                      "robot), chalk broken, or interrupted or failed to run.%1")
           .arg(label_key(batch)));
}

}  // namespace teleop::report
