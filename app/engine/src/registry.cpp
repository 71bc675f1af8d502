#include "teleop/engine/registry.h"

#include "teleop/engine/local_link.h"

namespace teleop {

BlockRegistry::BlockRegistry() { add(local_transport_info(), TransportFactoryFn(make_local_link)); }

void BlockRegistry::add(BlockInfo info, Factory factory, std::string origin) {
  auto key = std::make_pair(static_cast<int>(info.kind), info.id);
  entries_[key] = Entry{std::move(info), std::move(factory), std::move(origin)};
}

const BlockRegistry::Entry* BlockRegistry::find(BlockKind kind, const std::string& id) const {
  auto it = entries_.find({static_cast<int>(kind), id});
  return it == entries_.end() ? nullptr : &it->second;
}

std::vector<std::string> BlockRegistry::ids(BlockKind kind) const {
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (key.first == static_cast<int>(kind)) out.push_back(key.second);
  return out;
}

std::vector<const BlockRegistry::Entry*> BlockRegistry::entries() const {
  std::vector<const Entry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

}  // namespace teleop
