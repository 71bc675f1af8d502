#pragma once
/// \file The plugin SDK: Qt plugin interfaces (QtCore only) through which the console creates
/// blocks. A plugin is a thin QObject that implements one of these and forwards to a Qt-free
/// library; its JSON metadata (generated from the library's BlockInfo) is read before loading.
#include <QtPlugin>
#include <memory>
#include <string_view>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/remote_link.h"

namespace teleop::sdk {

/// Creates Device blocks.
class DevicePlugin {
 public:
  virtual ~DevicePlugin() = default;
  /// Validates `values` (throws ConfigError with a user-facing message) and builds the block.
  virtual std::unique_ptr<Device> create(const ParamValues& values,
                                         const BlockContext& ctx) const = 0;
};

/// Creates Controller blocks.
class ControllerPlugin {
 public:
  virtual ~ControllerPlugin() = default;
  /// Validates `values` (throws ConfigError) and builds the block.
  virtual std::unique_ptr<Controller> create(const ParamValues& values,
                                             const BlockContext& ctx) const = 0;
};

/// Creates Feedback blocks.
class FeedbackPlugin {
 public:
  virtual ~FeedbackPlugin() = default;
  /// Validates `values` (throws ConfigError) and builds the block.
  virtual std::unique_ptr<Feedback> create(const ParamValues& values,
                                           const BlockContext& ctx) const = 0;
};

/// Creates Remote blocks.
class RemotePlugin {
 public:
  virtual ~RemotePlugin() = default;
  /// Validates `values` (throws ConfigError) and builds the block.
  virtual std::unique_ptr<Remote> create(const ParamValues& values,
                                         const BlockContext& ctx) const = 0;
};

/// Creates the master's link to the remote for a scenario whose `transport.plugin` is the
/// plugin's id (e.g. `dds`).
class TransportPlugin {
 public:
  virtual ~TransportPlugin() = default;
  /// Validates the scenario's `transport:` section (throws ScenarioError naming the key) and
  /// opens the link.
  virtual std::unique_ptr<RemoteLink> create(const Scenario& scenario,
                                             const TransportContext& ctx) const = 0;
};

}  // namespace teleop::sdk

// The IIDs carry the block API version (teleop::kBlockApiVersion); the loader compares them
// with the metadata before it instantiates anything.
#define TELEOP_DEVICE_PLUGIN_IID "org.teleop-console.DevicePlugin/4"
#define TELEOP_CONTROLLER_PLUGIN_IID "org.teleop-console.ControllerPlugin/4"
#define TELEOP_FEEDBACK_PLUGIN_IID "org.teleop-console.FeedbackPlugin/4"
#define TELEOP_REMOTE_PLUGIN_IID "org.teleop-console.RemotePlugin/4"
#define TELEOP_TRANSPORT_PLUGIN_IID "org.teleop-console.TransportPlugin/4"

Q_DECLARE_INTERFACE(teleop::sdk::DevicePlugin, TELEOP_DEVICE_PLUGIN_IID)
Q_DECLARE_INTERFACE(teleop::sdk::ControllerPlugin, TELEOP_CONTROLLER_PLUGIN_IID)
Q_DECLARE_INTERFACE(teleop::sdk::FeedbackPlugin, TELEOP_FEEDBACK_PLUGIN_IID)
Q_DECLARE_INTERFACE(teleop::sdk::RemotePlugin, TELEOP_REMOTE_PLUGIN_IID)
Q_DECLARE_INTERFACE(teleop::sdk::TransportPlugin, TELEOP_TRANSPORT_PLUGIN_IID)

static_assert(std::string_view(TELEOP_CONTROLLER_PLUGIN_IID).ends_with("/4") &&
                  teleop::kBlockApiVersion == 4,
              "bump the IIDs together with teleop::kBlockApiVersion");
