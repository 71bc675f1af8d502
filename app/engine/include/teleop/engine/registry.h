#pragma once
/// \file The set of block implementations a session can instantiate, keyed by kind and id.
/// Qt-free: the plugin host fills it from loaded plugins, tests fill it from linked libraries.
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "teleop/core/plugin_info.h"

namespace teleop {

/// Registry of block factories with their metadata.
class BlockRegistry {
 public:
  /// Any of the four factory kinds.
  using Factory =
      std::variant<DeviceFactoryFn, ControllerFactoryFn, FeedbackFactoryFn, RemoteFactoryFn>;
  /// One registered implementation.
  struct Entry {
    BlockInfo info;
    Factory factory;
    std::string origin;  ///< plugin file path, or "built-in"
  };

  /// Registers an implementation; a later registration of the same kind/id replaces it.
  void add(BlockInfo info, Factory factory, std::string origin = "built-in");
  /// The entry for `kind`/`id`, or nullptr.
  const Entry* find(BlockKind kind, const std::string& id) const;
  /// Ids registered for `kind`, sorted.
  std::vector<std::string> ids(BlockKind kind) const;
  /// Every entry, sorted by kind then id.
  std::vector<const Entry*> entries() const;

 private:
  std::map<std::pair<int, std::string>, Entry> entries_;
};

}  // namespace teleop
