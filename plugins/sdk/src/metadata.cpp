#include "teleop/sdk/metadata.h"

#include <QJsonArray>

#include "teleop/core/param.h"
#include "teleop/sdk/plugin.h"

namespace teleop::sdk {

QString expected_iid(BlockKind kind) {
  switch (kind) {
    case BlockKind::kDevice:
      return QStringLiteral(TELEOP_DEVICE_PLUGIN_IID);
    case BlockKind::kController:
      return QStringLiteral(TELEOP_CONTROLLER_PLUGIN_IID);
    case BlockKind::kFeedback:
      return QStringLiteral(TELEOP_FEEDBACK_PLUGIN_IID);
    case BlockKind::kRemote:
      return QStringLiteral(TELEOP_REMOTE_PLUGIN_IID);
    case BlockKind::kTransport:
      return QStringLiteral(TELEOP_TRANSPORT_PLUGIN_IID);
  }
  return {};
}

namespace {

QJsonArray numbers_to_json(const std::vector<double>& v) {
  QJsonArray a;
  for (double x : v) a.append(x);
  return a;
}

QString required_string(const QJsonObject& o, const char* key, const QString& where) {
  const QJsonValue v = o.value(QLatin1String(key));
  if (!v.isString()) {
    throw ConfigError(
        (where + ": metadata key '" + key + "' is missing or not a string").toStdString());
  }
  return v.toString();
}

}  // namespace

QJsonObject to_json(const BlockInfo& info) {
  QJsonObject o;
  o["id"] = QString::fromStdString(info.id);
  o["kind"] = QString::fromLatin1(to_string(info.kind));
  o["version"] = QString::fromStdString(info.version);
  o["api"] = kBlockApiVersion;
  o["description"] = QString::fromStdString(info.description);
  QJsonArray params;
  for (const ParamSpec& s : info.params) {
    QJsonObject p;
    p["name"] = QString::fromStdString(s.name);
    p["type"] = QString::fromLatin1(to_string(s.type));
    p["unit"] = QString::fromStdString(s.unit);
    p["min"] = s.min;
    p["max"] = s.max;
    if (s.element_count() > 0) {
      p["default"] = numbers_to_json(s.default_numbers);
    } else {
      p["default"] = QString::fromStdString(s.default_text);
    }
    p["description"] = QString::fromStdString(s.description);
    if (!s.choices.empty()) {
      QJsonArray c;
      for (const auto& x : s.choices) c.append(QString::fromStdString(x));
      p["choices"] = c;
    }
    if (s.live) p["live"] = true;  // absent (false) for most: older metadata stays valid
    params.append(p);
  }
  o["parameters"] = params;
  if (!info.capabilities.empty()) {
    QJsonObject caps;
    for (const auto& [key, value] : info.capabilities) {
      caps[QString::fromStdString(key)] = QString::fromStdString(value);
    }
    o["capabilities"] = caps;
  }
  return o;
}

BlockInfo block_info_from_json(const QJsonObject& meta, int* api) {
  BlockInfo info;
  const QString where = QStringLiteral("plugin metadata");
  info.id = required_string(meta, "id", where).toStdString();
  const QString here = where + " of '" + QString::fromStdString(info.id) + "'";
  try {
    info.kind = block_kind_from_string(required_string(meta, "kind", here).toStdString());
  } catch (const std::invalid_argument&) {
    throw ConfigError((here + ": 'kind' must be device, controller, feedback, remote or transport")
                          .toStdString());
  }
  info.version = required_string(meta, "version", here).toStdString();
  info.description = meta.value("description").toString().toStdString();
  const QJsonValue api_v = meta.value("api");
  if (!api_v.isDouble()) {
    throw ConfigError((here + ": metadata key 'api' is missing or not a number").toStdString());
  }
  if (api) *api = api_v.toInt();
  const QJsonValue params_v = meta.value("parameters");
  if (!params_v.isArray()) {
    throw ConfigError(
        (here + ": metadata key 'parameters' is missing or not an array").toStdString());
  }
  for (const QJsonValue& pv : params_v.toArray()) {
    const QJsonObject p = pv.toObject();
    ParamSpec s;
    s.name = required_string(p, "name", here).toStdString();
    try {
      s.type = param_type_from_string(required_string(p, "type", here).toStdString());
    } catch (const std::invalid_argument&) {
      throw ConfigError(
          (here + ": parameter '" + QString::fromStdString(s.name) + "' has an unknown type")
              .toStdString());
    }
    s.unit = p.value("unit").toString().toStdString();
    s.min = p.value("min").toDouble(-1e300);
    s.max = p.value("max").toDouble(1e300);
    s.description = p.value("description").toString().toStdString();
    if (s.element_count() > 0) {
      for (const QJsonValue& d : p.value("default").toArray())
        s.default_numbers.push_back(d.toDouble());
      if (static_cast<int>(s.default_numbers.size()) != s.element_count()) {
        throw ConfigError((here + ": parameter '" + QString::fromStdString(s.name) +
                           "' has a default of the wrong size")
                              .toStdString());
      }
    } else {
      s.default_text = p.value("default").toString().toStdString();
    }
    for (const QJsonValue& c : p.value("choices").toArray())
      s.choices.push_back(c.toString().toStdString());
    s.live = p.value("live").toBool(false);
    info.params.push_back(std::move(s));
  }
  const QJsonValue caps_v = meta.value("capabilities");
  if (!caps_v.isUndefined() && !caps_v.isObject()) {
    throw ConfigError((here + ": metadata key 'capabilities' is not an object").toStdString());
  }
  const QJsonObject caps = caps_v.toObject();
  for (auto it = caps.begin(); it != caps.end(); ++it) {
    if (!it.value().isString()) {
      throw ConfigError((here + ": capability '" + it.key() + "' is not a string").toStdString());
    }
    info.capabilities[it.key().toStdString()] = it.value().toString().toStdString();
  }
  return info;
}

}  // namespace teleop::sdk
