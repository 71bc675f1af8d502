#include "batch_plan.h"

#include <QDir>
#include <QFileInfo>
#include <set>

#include "teleop/host/scenario_paths.h"

namespace teleop::app {

namespace {
QString stem_of(const QString& path) {
  QString name = QFileInfo(path).fileName();
  if (name.endsWith(QStringLiteral(".yaml"))) name.chop(5);
  return name;
}

BatchInputError unknown(const QString& token, const QString& why) {
  return BatchInputError(QStringLiteral("scenario '%1': %2; available scenarios: %3")
                             .arg(token, why, available_scenario_stems().join(QStringLiteral(", ")))
                             .toStdString());
}
}  // namespace

QStringList available_scenario_stems() {
  QStringList stems;
  for (const QString& d : host::scenario_search_path()) {
    for (const QString& f : QDir(d).entryList({QStringLiteral("*.yaml")}, QDir::Files)) {
      if (!stems.contains(stem_of(f))) stems << stem_of(f);
    }
  }
  stems.sort();
  return stems;
}

BatchScenario resolve_scenario_token(const QString& token) {
  BatchScenario s{token, {}, {}};
  try {
    s.path = host::resolve_scenario(token);
  } catch (const std::runtime_error&) {
    s.path.clear();
  }
  if (!s.path.isEmpty() && QFileInfo(s.path).isFile()) {
    s.stem = stem_of(s.path);
    return s;
  }
  if (token.contains(QLatin1Char('/'))) throw unknown(token, QStringLiteral("no such file"));
  QStringList matches;
  for (const QString& stem : available_scenario_stems()) {
    if (stem.startsWith(token + QLatin1Char('-'))) matches << stem;
  }
  if (matches.isEmpty()) throw unknown(token, QStringLiteral("no such scenario"));
  if (matches.size() > 1) {
    throw unknown(token, QStringLiteral("ambiguous prefix (%1)").arg(matches.join(", ")));
  }
  s.path = host::resolve_scenario(matches.first());
  s.stem = matches.first();
  return s;
}

std::vector<BatchScenario> resolve_scenario_list(const QString& list) {
  if (list.trimmed().isEmpty()) throw BatchInputError("--batch needs --scenarios A,B,...");
  std::vector<BatchScenario> out;
  std::set<QString> stems;
  for (const QString& raw : list.split(QLatin1Char(','))) {
    const QString token = raw.trimmed();
    if (token.isEmpty())
      throw BatchInputError("--scenarios: empty scenario name in '" + list.toStdString() + "'");
    BatchScenario s = resolve_scenario_token(token);
    if (!stems.insert(s.stem).second) {
      throw BatchInputError(
          ("--scenarios: scenario '" + s.stem + "' is listed twice").toStdString());
    }
    out.push_back(s);
  }
  return out;
}

Shard parse_shard(const QString& text) {
  const QStringList parts = text.split(QLatin1Char('/'));
  bool ok_i = false, ok_n = false;
  Shard s;
  if (parts.size() == 2) {
    s.index = parts[0].toInt(&ok_i);
    s.count = parts[1].toInt(&ok_n);
  }
  if (!ok_i || !ok_n || s.count < 1 || s.index < 1 || s.index > s.count) {
    throw BatchInputError(
        ("--shard '" + text + "': expected i/n with 1 <= i <= n (e.g. --shard 1/2)").toStdString());
  }
  return s;
}

std::vector<PlannedTrial> plan_trials(int scenario_count, int trials, std::uint64_t base_seed,
                                      const Shard& shard, int points) {
  std::vector<PlannedTrial> out;
  int g = 0;
  for (int p = 0; p < points; ++p) {
    for (int s = 0; s < scenario_count; ++s) {
      for (int k = 0; k < trials; ++k, ++g) {
        if (g % shard.count != shard.index - 1) continue;
        out.push_back({s, k, base_seed + static_cast<std::uint64_t>(k), g, p});
      }
    }
  }
  return out;
}

}  // namespace teleop::app
