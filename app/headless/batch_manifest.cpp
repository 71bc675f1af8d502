#include "batch_manifest.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

namespace teleop::app {

ManifestScenario describe_scenario(const BatchScenario& s) {
  QFile f(s.path);
  if (!f.open(QIODevice::ReadOnly)) {
    throw BatchInputError((s.path + ": cannot open").toStdString());
  }
  const QByteArray bytes = f.readAll();
  return {s.stem, s.token, QFileInfo(s.path).absoluteFilePath(), bytes.size(),
          QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex())};
}

void write_manifest(const QString& path, const Manifest& m) {
  QJsonObject o;
  o[QStringLiteral("kind")] = m.kind;
  o[QStringLiteral("command")] = QJsonArray::fromStringList(m.command);
  o[QStringLiteral("version")] = m.version;
  QJsonArray scenarios;
  for (const auto& s : m.scenarios) {
    scenarios.append(QJsonObject{{QStringLiteral("stem"), s.stem},
                                 {QStringLiteral("token"), s.token},
                                 {QStringLiteral("path"), s.path},
                                 {QStringLiteral("size"), s.size},
                                 {QStringLiteral("sha256"), s.sha256}});
  }
  o[QStringLiteral("scenarios")] = scenarios;
  o[QStringLiteral("trials")] = m.trials;
  o[QStringLiteral("base_seed")] = QString::number(m.base_seed);  // exact for any uint64
  o[QStringLiteral("shard")] = m.shard ? QJsonValue(*m.shard) : QJsonValue(QJsonValue::Null);
  o[QStringLiteral("jobs")] = m.jobs;
  o[QStringLiteral("logs")] = m.logs;
  o[QStringLiteral("overrides")] = QJsonArray::fromStringList(m.overrides);
  if (m.sweep.active()) {
    QJsonArray keys, points;
    for (const auto& k : m.sweep.keys) keys.append(QString::fromStdString(k));
    for (const auto& point : m.sweep.points) {
      QJsonArray values;
      for (const auto& v : point) values.append(QString::fromStdString(v));
      points.append(values);
    }
    o[QStringLiteral("sweep")] =
        QJsonObject{{QStringLiteral("mode"), m.sweep.zip ? QStringLiteral("zip") : "product"},
                    {QStringLiteral("keys"), keys},
                    {QStringLiteral("points"), points}};
  }
  QJsonArray trials;
  for (const auto& t : m.trial_list) {
    QJsonObject e{{QStringLiteral("scenario"), m.scenarios[t.scenario_index].stem},
                  {QStringLiteral("trial"), t.trial},
                  {QStringLiteral("seed"), QString::number(t.seed)}};
    if (m.sweep.active()) e[QStringLiteral("point")] = t.point;
    trials.append(e);
  }
  o[QStringLiteral("trial_list")] = trials;
  if (!m.merged_from.isEmpty())
    o[QStringLiteral("merged_from")] = QJsonArray::fromStringList(m.merged_from);
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      f.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0) {
    throw std::runtime_error((path + ": cannot write").toStdString());
  }
}

Manifest read_manifest(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throw BatchInputError((path + ": cannot open").toStdString());
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
  const QJsonObject o = doc.object();
  if (doc.isNull() || !o.contains(QStringLiteral("scenarios")) ||
      !o.contains(QStringLiteral("trial_list"))) {
    throw BatchInputError(
        (path + ": not a batch manifest" + (doc.isNull() ? ": " + err.errorString() : QString()))
            .toStdString());
  }
  Manifest m;
  m.kind = o[QStringLiteral("kind")].toString();
  for (const auto& v : o[QStringLiteral("command")].toArray()) m.command << v.toString();
  m.version = o[QStringLiteral("version")].toString();
  QStringList stems;
  for (const auto& v : o[QStringLiteral("scenarios")].toArray()) {
    const QJsonObject s = v.toObject();
    m.scenarios.push_back({s[QStringLiteral("stem")].toString(),
                           s[QStringLiteral("token")].toString(),
                           s[QStringLiteral("path")].toString(),
                           static_cast<qint64>(s[QStringLiteral("size")].toDouble()),
                           s[QStringLiteral("sha256")].toString()});
    stems << m.scenarios.back().stem;
  }
  m.trials = o[QStringLiteral("trials")].toInt();
  m.base_seed = o[QStringLiteral("base_seed")].toString().toULongLong();
  if (o[QStringLiteral("shard")].isString()) m.shard = o[QStringLiteral("shard")].toString();
  m.jobs = o[QStringLiteral("jobs")].toInt();
  m.logs = o[QStringLiteral("logs")].toString(QStringLiteral("all"));  // older folders: all
  for (const auto& v : o[QStringLiteral("overrides")].toArray()) m.overrides << v.toString();
  if (o[QStringLiteral("sweep")].isObject()) {
    const QJsonObject sw = o[QStringLiteral("sweep")].toObject();
    m.sweep.zip = sw[QStringLiteral("mode")].toString() == QStringLiteral("zip");
    for (const auto& k : sw[QStringLiteral("keys")].toArray())
      m.sweep.keys.push_back(k.toString().toStdString());
    for (const auto& point : sw[QStringLiteral("points")].toArray()) {
      std::vector<std::string> values;
      for (const auto& v : point.toArray()) values.push_back(v.toString().toStdString());
      if (values.size() != m.sweep.keys.size())
        throw BatchInputError(
            (path + ": sweep point with the wrong number of values").toStdString());
      m.sweep.points.push_back(values);
    }
    if (m.sweep.points.empty() && m.sweep.active())
      throw BatchInputError((path + ": sweep without points").toStdString());
  }
  for (const auto& v : o[QStringLiteral("trial_list")].toArray()) {
    const QJsonObject t = v.toObject();
    const int idx = static_cast<int>(stems.indexOf(t[QStringLiteral("scenario")].toString()));
    if (idx < 0) throw BatchInputError((path + ": trial of an unknown scenario").toStdString());
    m.trial_list.push_back({idx, t[QStringLiteral("trial")].toInt(),
                            t[QStringLiteral("seed")].toString().toULongLong(), 0,
                            t[QStringLiteral("point")].toInt()});
  }
  for (const auto& v : o[QStringLiteral("merged_from")].toArray()) m.merged_from << v.toString();
  return m;
}

}  // namespace teleop::app
