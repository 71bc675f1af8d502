#include "teleop/core/servo_link.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <utility>

#include "teleop/core/servo_adapter.h"

namespace teleop {

double ServoLink::steady_seconds() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // vDSO: no system call, safe on both loops
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

ServoLink::ServoLink(const ServoLinkParams& p, Clock clock) noexcept
    : p_(p), clock_(clock != nullptr ? clock : &steady_seconds) {}

void ServoLink::publish(ServoSample s) noexcept {
  s.cycle = ++cycles_;
  s.time = clock_();
  if (error_) {
    s.error = true;
    s.text = last_.text;
  }
  last_ = s;
  sample_slot_.store(s);
}

void ServoLink::publish_error(const char* text) noexcept {
  if (!error_) {
    error_ = true;
    copy_text(last_.text, text);
  }
  ServoSample s = last_;
  s.error = true;
  publish(s);
}

Vec3 ServoLink::force_to_render() noexcept {
  Command c;
  if (command_slot_.load(c) && c.seq != seen_seq_) {
    seen_seq_ = c.seq;
    seen_at_ = clock_();
    held_ = Vec3(c.force[0], c.force[1], c.force[2]);
    const double n = held_.norm();
    if (!std::isfinite(n)) {
      held_.setZero();
    } else if (n > p_.force_limit) {
      held_ = p_.force_limit > 0.0 ? Vec3(held_ * (p_.force_limit / n)) : Vec3::Zero();
    }
  }
  if (error_ || shutdown_.load(std::memory_order_acquire)) {
    zero_rendered_.store(true, std::memory_order_release);
    return Vec3::Zero();
  }
  if (seen_seq_ == 0) return Vec3::Zero();  // nothing commanded yet
  // Watchdog: the console stopped or stalled. Ramp instead of holding the last force.
  const double late = clock_() - seen_at_ - p_.command_timeout;
  if (late <= 0.0) return held_;
  const double scale = p_.ramp_time > 0.0 ? std::clamp(1.0 - late / p_.ramp_time, 0.0, 1.0) : 0.0;
  return held_ * scale;
}

ServoState ServoLink::latest(ServoSample& out, double stale_timeout) noexcept {
  sample_slot_.load(copy_);  // on a busy slot the previous copy stays: its age tells
  out = copy_;
  if (copy_.error) return ServoState::kError;
  if (copy_.cycle == 0) return ServoState::kNoSample;
  if (!(clock_() - copy_.time <= stale_timeout)) return ServoState::kStale;
  if (!copy_.calibrated) return ServoState::kUncalibrated;
  return ServoState::kOk;
}

bool ServoLink::wait_first_sample(ServoSample& out, double timeout_s) noexcept {
  const double until = steady_seconds() + timeout_s;
  for (;;) {
    latest(out, 1e300);
    if (out.cycle > 0) return true;
    if (steady_seconds() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void ServoLink::command(const Vec3& force) noexcept {
  command_slot_.store(Command{{force.x(), force.y(), force.z()}, ++next_seq_});
}

bool ButtonClutch::step(std::uint32_t buttons) noexcept {
  const bool pressed = bit(buttons, engage_bit_);
  if (toggle_) {
    if (pressed && !was_pressed_) on_ = !on_;
  } else {
    on_ = pressed;
  }
  was_pressed_ = pressed;
  return on_ && !bit(buttons, clutch_bit_);
}

ServoLinkedDevice::ServoLinkedDevice(std::shared_ptr<void> owner, ServoLink& link, const Config& c)
    : owner_(std::move(owner)),
      link_(link),
      c_(c),
      clutch_(c.engage_bit, c.clutch_bit, c.toggle),
      stale_text_("servo loop stalled: no sample from the device for more than " +
                  std::to_string(static_cast<int>(c.stale_timeout * 1000.0 + 0.5)) + " ms") {}

void ServoLinkedDevice::read(std::int64_t, DeviceSample& out) noexcept {
  const ServoState st = link_.latest(sample_, c_.stale_timeout);
  out.stylus = sample_.cycle > 0 ? sample_.pose() : Pose{};
  const bool finite = out.stylus.p.allFinite() && out.stylus.q.coeffs().allFinite();
  out.valid = st == ServoState::kOk && finite;
  switch (st) {
    case ServoState::kOk:
      error_ = finite ? nullptr : "non-finite pose from the device";
      break;
    case ServoState::kNoSample:
      error_ = "servo loop has not published a sample yet";
      break;
    case ServoState::kStale:
      error_ = stale_text_.c_str();
      break;
    case ServoState::kUncalibrated:
    case ServoState::kError:
      error_ = sample_.text.data();
      break;
  }
  if (out.valid) {
    out.engaged = clutch_.step(sample_.buttons);
  } else {
    clutch_.release();  // after any fault the operator engages again
    out.engaged = false;
  }
}

void ServoLinkedDevice::write(const Vec3& force) noexcept {
  Vec3 f = force.allFinite() ? force : Vec3::Zero();
  const double n = f.norm();
  if (n > c_.force_limit) f = c_.force_limit > 0.0 ? Vec3(f * (c_.force_limit / n)) : Vec3::Zero();
  link_.command(f);
}

void copy_text(std::array<char, 160>& dst, const char* src) noexcept {
  dst.fill('\0');
  if (src == nullptr) return;
  std::strncpy(dst.data(), src, dst.size() - 1);
}

ServoLinkedDevice::Config servo_device_config(double force_limit, double device_limit,
                                              double stale_timeout, int engage_bit, int clutch_bit,
                                              bool toggle) noexcept {
  ServoLinkedDevice::Config c;
  c.force_limit = force_limit > 0.0 && force_limit < device_limit ? force_limit : device_limit;
  c.stale_timeout = stale_timeout;
  c.engage_bit = engage_bit;
  c.clutch_bit = clutch_bit;
  c.toggle = toggle;
  return c;
}

std::string already_open_message(const std::string& block, const std::string& device,
                                 const char* keys) {
  return block + ": the " + device + " is already open in this process with other settings (" +
         keys + "); close the other scenario first";
}

ServoSample first_servo_sample(ServoLink& link, const std::string& block, const char* loop,
                               const std::string& device) {
  ServoSample first;
  if (!link.wait_first_sample(first, 1.0)) {
    throw ConfigError(block + ": the servo " + loop + " did not run within 1 s");
  }
  if (first.error) throw ConfigError(block + ": " + device + ": " + first.text.data());
  return first;
}

}  // namespace teleop
