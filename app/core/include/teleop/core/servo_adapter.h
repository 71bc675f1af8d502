#pragma once
/// \file What every haptic SDK adapter built on ServoLink shares (device_openhaptics,
/// device_dhd): the common parameters (engage mode, the servo-sample and command timeouts) as
/// fields of the adapter's settings struct, the ServoLinkedDevice configuration they make, and
/// the one open connection of the process that its Devices share.
#include <memory>
#include <mutex>
#include <string>

#include "teleop/core/param_fields.h"
#include "teleop/core/servo_link.h"

namespace teleop {

/// `engage_mode`: "toggle" (true) or "hold" (false).
template <class P>
ParamField<P> engage_mode_field(bool P::*toggle) {
  return choice_field("engage_mode", toggle, {{"toggle", true}, {"hold", false}},
                      "toggle: each press engages/disengages; hold: engaged while pressed");
}

/// `stale_timeout` (s): the ServoLinkedDevice's sample age limit.
template <class P>
ParamField<P> stale_timeout_field(double P::*member) {
  return field("stale_timeout", "s", member, 0.001, 0.1,
               "A servo sample older than this is invalid (the servo loop stalled)");
}

/// `command_timeout` (s): the ServoLink's command watchdog.
template <class P>
ParamField<P> command_timeout_field(double P::*member) {
  return field("command_timeout", "s", member, 0.002, 1.0,
               "No force command for longer (the console stalled): the force ramps to zero");
}

/// `ramp_time` (s): the watchdog's ramp to zero.
template <class P>
ParamField<P> ramp_time_field(double P::*member) {
  return field("ramp_time", "s", member, 0.0, 1.0, "Duration of that ramp to zero");
}

/// The Device side of an adapter: the `force_limit` parameter (0: none of its own) never above
/// the device's own `device_limit`, and the ButtonClutch bits (-1: none).
ServoLinkedDevice::Config servo_device_config(double force_limit, double device_limit,
                                              double stale_timeout, int engage_bit, int clutch_bit,
                                              bool toggle) noexcept;

/// The open connection of an adapter to its device, one per process, shared by every Device made
/// while it lives (the GUI builds a new Session before it drops the old one). Factories only: it
/// locks and may open the device.
template <class Connection>
class SharedConnection {
 public:
  /// The open connection when `same(it)`; when it was opened with other settings, throws
  /// ConfigError(busy(it)); when none is open, the one `open()` returns (nothing stays open when
  /// it throws).
  template <class Same, class Busy, class Open>
  std::shared_ptr<Connection> get(Same same, Busy busy, Open open) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<Connection> c = open_.lock();
    if (c && !same(*c)) throw ConfigError(busy(*c));
    if (!c) {
      c = open();
      open_ = c;
    }
    return c;
  }

 private:
  std::mutex mutex_;
  std::weak_ptr<Connection> open_;
};

/// The ConfigError text of a factory finding its device open with other settings: "<block>: the
/// <device> is already open in this process with other settings (<keys>); close the other
/// scenario first".
std::string already_open_message(const std::string& block, const std::string& device,
                                 const char* keys);

/// Waits (at most 1 s) for the first sample of a servo loop that was just started; throws
/// ConfigError "<block>: the servo <loop> did not run within 1 s" or "<block>: <device>: <the
/// SDK's error text>".
ServoSample first_servo_sample(ServoLink& link, const std::string& block, const char* loop,
                               const std::string& device);

}  // namespace teleop
