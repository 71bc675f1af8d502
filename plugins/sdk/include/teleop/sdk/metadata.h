#pragma once
/// \file Plugin metadata JSON <-> BlockInfo. The same code writes the metadata at build time
/// and reads it in the loader, so the format has one definition.
#include <QJsonObject>
#include <QString>

#include "teleop/core/plugin_info.h"

namespace teleop::sdk {

/// The IID a plugin of `kind` must declare for the current API version.
QString expected_iid(BlockKind kind);

/// Serialises `info` (plus "api": kBlockApiVersion) to the metadata object.
QJsonObject to_json(const BlockInfo& info);

/// Parses a metadata object; throws ConfigError naming the missing or malformed key.
/// `api` receives the declared API version.
BlockInfo block_info_from_json(const QJsonObject& meta, int* api);

}  // namespace teleop::sdk
