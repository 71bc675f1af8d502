#pragma once
/// \file Live parameter changes ("parameters at a tick boundary", issue #18): the keys an edited
/// scenario changes against the running one, and, when every one of them is live
/// (ParamSpec::live), the new controller and feedback built off the loop thread. The session
/// swaps them in between two ticks (Session::apply_retune); anything else rebuilds the session.
#include <memory>
#include <string>
#include <vector>

#include "teleop/core/blocks.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"

namespace teleop {

/// A parameter change prepared for a running session.
struct Retune {
  /// True when apply_retune() can take it between two ticks; false: rebuild (see `reason`).
  bool live = false;
  /// Set by apply_retune(): a retune applies once.
  bool applied = false;
  /// Every key that differs, "controller.stiffness", "rate_hz", "feedback.plugin", ... (the
  /// `teleop:` section is left out: its modes change live through Session::set_teleop()).
  std::vector<std::string> changed;
  /// Why it is not live ("key 'rate_hz' is not live"), "" when it is or nothing changed.
  std::string reason;
  /// The edited scenario; after apply_retune() it holds the one it replaced.
  Scenario scenario;
  /// New blocks with the edited parameters (nullptr: that section is unchanged); after
  /// apply_retune() they hold the replaced ones, to be destroyed by the caller.
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Feedback> feedback;
  /// The changed keys and their new values as one line ("controller.stiffness = [600, 600,
  /// 600]; feedback.damping = [3, 3, 3]"), the text of the params_retuned event (kept up to
  /// EventLog::kTextLength - 1 bytes).
  std::string summary;
};

/// The keys `edited` changes against `running`, in file order (section table order), without
/// the `teleop:` section.
std::vector<std::string> changed_keys(const Scenario& running, const Scenario& edited);

/// Compares `edited` with `running` and, when every changed key is live (a live key of the
/// controller or the feedback plugin in use; the controller only with the `local` transport,
/// since over dds it runs in teleop-remote), builds the new controller and feedback through
/// their factories (they validate: a bad value throws ScenarioError naming the key, and nothing
/// changes). Off the loop thread: allocates, may throw.
Retune prepare_retune(const Scenario& running, const Scenario& edited,
                      const BlockRegistry& registry, const std::string& resource_dir = "");

}  // namespace teleop
