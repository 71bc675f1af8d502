#pragma once
/// \file The set of block implementations a session can instantiate, keyed by kind and id.
/// Qt-free: the plugin host fills it from loaded plugins, tests fill it from linked libraries.
/// Transports (the master <-> remote link) are entries like any other kind; `local` is built in.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "teleop/core/plugin_info.h"

namespace teleop {

class BlockRegistry;
class RemoteLink;
struct Scenario;

/// What a transport factory may use besides the scenario.
struct TransportContext {
  const BlockRegistry* registry = nullptr;  ///< to build the remote's blocks in process
  std::string resource_dir;                 ///< resolves the remote's relative resource paths
};

/// Creates the link of a scenario whose `transport.plugin` is the entry's id; throws
/// ScenarioError naming the transport key on bad settings or an unreachable remote.
using TransportFactoryFn =
    std::function<std::unique_ptr<RemoteLink>(const Scenario&, const TransportContext&)>;

/// Registry of block factories with their metadata.
class BlockRegistry {
 public:
  /// Any of the five factory kinds.
  using Factory = std::variant<DeviceFactoryFn, ControllerFactoryFn, FeedbackFactoryFn,
                               RemoteFactoryFn, TransportFactoryFn>;
  /// One registered implementation.
  struct Entry {
    BlockInfo info;
    Factory factory;
    std::string origin;  ///< plugin file path, or "built-in"
  };

  /// A registry holding the built-in `local` transport (local_link.h).
  BlockRegistry();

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
