#include "teleop/openhaptics/openhaptics_device.h"

#include <HD/hd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "block_identity.h"
#include "teleop/core/servo_adapter.h"

namespace teleop::openhaptics {

namespace {

constexpr const char* kBlock = "device.openhaptics";

/// "<the SDK's text> (HD error 0x0302, internal 5)"; never allocates (servo thread).
void describe(const HDErrorInfo& e, std::array<char, 160>& out) noexcept {
  const char* text = hdGetErrorString(e.errorCode);
  std::snprintf(out.data(), out.size(), "%s (HD error 0x%04x, internal %d)",
                text != nullptr && text[0] != '\0' ? text : "unknown HD error",
                static_cast<unsigned>(e.errorCode), e.internalErrorCode);
}

std::string describe(const HDErrorInfo& e) {
  std::array<char, 160> buf{};
  describe(e, buf);
  return buf.data();
}

/// Settings that belong to the open device, shared by every Device of the process.
struct ConnectionKey {
  std::string device_name;
  double command_timeout = 0.0;
  double ramp_time = 0.0;
  bool operator==(const ConnectionKey&) const = default;
};

/// The open device: the handle, the scheduled servo callback and its ServoLink.
class Connection {
 public:
  Connection(const ConnectionKey& key, const ServoLinkParams& lp, ServoLink::Clock clock)
      : key_(key), link_(lp, clock) {}
  ~Connection() { close(); }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// hdInitDevice ... hdStartScheduler; throws ConfigError with the SDK's text.
  void open();
  /// Zero force, then hdStopScheduler, hdUnschedule, hdDisableDevice.
  void close() noexcept;
  /// One servo cycle, on the SDK's scheduler thread.
  HDCallbackCode cycle() noexcept;

  const ConnectionKey& key() const { return key_; }
  ServoLink& link() { return link_; }
  double peak_force() const { return peak_; }
  const std::string& model() const { return model_; }

 private:
  ConnectionKey key_;
  ServoLink link_;
  HHD hhd_ = HD_INVALID_HANDLE;
  HDSchedulerHandle handle_ = 0;
  std::atomic<bool> scheduled_{false};  ///< the servo callback runs (false after DONE)
  double peak_ = 0.0;
  std::string model_ = "haptic device";
  HDint auto_style_ = 0;  ///< a calibration style that needs no operator action, or 0
};

HDCallbackCode HDCALLBACK servo_callback(void* user) {
  return static_cast<Connection*>(user)->cycle();
}

void Connection::open() {
  const char* name = key_.device_name.empty() ? HD_DEFAULT_DEVICE : key_.device_name.c_str();
  const std::string label =
      key_.device_name.empty() ? "the default device" : "device '" + key_.device_name + "'";
  hhd_ = hdInitDevice(name);
  HDErrorInfo e = hdGetError();
  if (HD_DEVICE_ERROR(e) || hhd_ == HD_INVALID_HANDLE) {
    hhd_ = HD_INVALID_HANDLE;
    throw ConfigError(std::string(kBlock) + ": cannot open " + label + ": " + describe(e) +
                      " (is it plugged in, powered and configured with Touch Setup?)");
  }
  hdMakeCurrentDevice(hhd_);
  if (const HDstring m = hdGetString(HD_DEVICE_MODEL_TYPE); m != nullptr && m[0] != '\0')
    model_ = m;
  hdGetDoublev(HD_NOMINAL_MAX_FORCE, &peak_);
  HDint styles = 0;
  hdGetIntegerv(HD_CALIBRATION_STYLE, &styles);
  if (styles & HD_CALIBRATION_AUTO) auto_style_ = HD_CALIBRATION_AUTO;
  hdEnable(HD_FORCE_OUTPUT);
  hdEnable(HD_MAX_FORCE_CLAMPING);  // the SDK's own clamp at the nominal peak, besides ours
  e = hdGetError();
  if (HD_DEVICE_ERROR(e))
    throw ConfigError(std::string(kBlock) + ": " + model_ + ": " + describe(e));
  if (!(peak_ > 0.0 && std::isfinite(peak_))) {
    throw ConfigError(std::string(kBlock) + ": " + model_ +
                      " reports no usable HD_NOMINAL_MAX_FORCE (" + std::to_string(peak_) + ")");
  }
  link_.set_force_limit(peak_);  // the hardware clamp on the servo side
  handle_ = hdScheduleAsynchronous(&servo_callback, this, HD_MAX_SCHEDULER_PRIORITY);
  scheduled_ = true;
  hdStartScheduler();
  e = hdGetError();
  if (HD_DEVICE_ERROR(e)) {
    throw ConfigError(std::string(kBlock) + ": " + model_ +
                      ": cannot start the servo loop: " + describe(e));
  }
}

void Connection::close() noexcept {
  if (hhd_ == HD_INVALID_HANDLE) return;
  link_.shutdown();
  // Let the servo render one zero-force frame before the scheduler stops (bounded wait).
  for (int i = 0; i < 100 && scheduled_ && !link_.zero_rendered(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  hdStopScheduler();
  if (scheduled_) hdUnschedule(handle_);
  hdDisableDevice(hhd_);
  while (HD_DEVICE_ERROR(hdGetError())) {
  }
  hhd_ = HD_INVALID_HANDLE;
}

HDCallbackCode Connection::cycle() noexcept {
  hdBeginFrame(hhd_);
  hdMakeCurrentDevice(hhd_);
  HDdouble m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  hdGetDoublev(HD_CURRENT_TRANSFORM, m);
  HDint buttons = 0;
  hdGetIntegerv(HD_CURRENT_BUTTONS, &buttons);
  HDenum calibration = hdCheckCalibration();
  if (calibration == HD_CALIBRATION_NEEDS_UPDATE && auto_style_ != 0) {
    hdUpdateCalibration(static_cast<HDenum>(auto_style_));  // no operator action needed
    calibration = hdCheckCalibration();
  }
  const Vec3 f = link_.force_to_render();
  const HDdouble force[3] = {f.x(), f.y(), f.z()};
  hdSetDoublev(HD_CURRENT_FORCE, force);
  hdEndFrame(hhd_);
  const HDErrorInfo e = hdGetError();
  if (HD_DEVICE_ERROR(e)) {
    std::array<char, 160> text{};
    describe(e, text);
    link_.publish_error(text.data());
    // Try to leave the motors at zero, then stop this callback (the device stays off until the
    // Session is rebuilt: a new Device opens it again).
    hdBeginFrame(hhd_);
    const HDdouble zero[3] = {0, 0, 0};
    hdSetDoublev(HD_CURRENT_FORCE, zero);
    hdEndFrame(hhd_);
    for (int i = 0; i < 16 && HD_DEVICE_ERROR(hdGetError()); ++i) {
    }
    scheduled_ = false;
    return HD_CALLBACK_DONE;
  }
  ServoSample s;
  s.set_pose(pose_from_hd_transform(m));
  s.buttons = static_cast<std::uint32_t>(buttons);
  s.calibrated = calibration == HD_CALIBRATION_OK;
  if (!s.calibrated) {
    copy_text(s.text, calibration == HD_CALIBRATION_NEEDS_MANUAL_INPUT
                          ? "calibration needed: put the stylus into the inkwell (or calibrate "
                            "with Touch Diagnostic)"
                          : "calibration needs an update: move the stylus through the workspace");
  }
  link_.publish(s);
  return HD_CALLBACK_CONTINUE;
}

SharedConnection<Connection> g_connection;  // the process's open device, shared by its Devices

/// Waits (at most 0.5 s) for an automatic calibration update after the first sample; manual
/// input will not come. Throws ConfigError with the SDK's error or the calibration hint.
void wait_calibrated(Connection& c, ServoSample first) {
  for (int i = 0; i < 500 && !first.error && !first.calibrated; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    c.link().latest(first, 1e300);
  }
  if (first.error)
    throw ConfigError(std::string(kBlock) + ": " + c.model() + ": " + first.text.data());
  if (!first.calibrated) {
    throw ConfigError(std::string(kBlock) + ": the " + c.model() +
                      " is not calibrated: " + first.text.data() + "; then start again");
  }
}

/// The block's parameters.
struct Settings {
  std::string device_name;
  double force_limit = 0.0;
  int engage_button = 1;
  int clutch_button = 2;
  bool toggle = true;
  double stale_timeout = 0.005;
  double command_timeout = 0.02;
  double ramp_time = 0.01;
};

ParamFields<Settings> fields() {
  using S = Settings;
  return {
      field("device_name", &S::device_name, {},
            "Device name from Touch Setup (empty: the default device)"),
      field("force_limit", "N", &S::force_limit, 0.0, 50.0,
            "Force clamp (0: the device's own HD_NOMINAL_MAX_FORCE; never above it)"),
      field("engage_button", "", &S::engage_button, 1, 4,
            "Stylus button that engages teleoperation (1: HD_DEVICE_BUTTON_1)"),
      field("clutch_button", "", &S::clutch_button, 0, 4,
            "Stylus button that disengages while held, to reposition (0: none)"),
      engage_mode_field(&S::toggle),
      stale_timeout_field(&S::stale_timeout),
      command_timeout_field(&S::command_timeout),
      ramp_time_field(&S::ramp_time),
  };
}

}  // namespace

Pose pose_from_hd_transform(const double m[16]) noexcept {
  Mat3 r;
  r << m[0], m[4], m[8], m[1], m[5], m[9], m[2], m[6], m[10];
  Pose pose;
  pose.p = Vec3(m[12], m[13], m[14]) * 1e-3;
  pose.q = Quat(r).normalized();
  return pose;
}

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext&,
                                      const Hooks& hooks) {
  const Settings s = read_params(kBlock, fields(), values);
  const ConnectionKey key{s.device_name, s.command_timeout, s.ramp_time};
  std::shared_ptr<Connection> c = g_connection.get(
      [&](const Connection& open) { return open.key() == key; },
      [](const Connection& open) {
        return already_open_message(kBlock, open.model(),
                                    "device_name, command_timeout, ramp_time");
      },
      [&] {
        auto fresh = std::make_shared<Connection>(
            key, ServoLinkParams{0.0, key.command_timeout, key.ramp_time}, hooks.clock);
        fresh->open();  // on a throw the Connection's destructor closes it again
        wait_calibrated(*fresh, first_servo_sample(fresh->link(), kBlock, "loop", fresh->model()));
        return fresh;
      });
  // HD_DEVICE_BUTTON_n is bit n - 1.
  const ServoLinkedDevice::Config dc =
      servo_device_config(s.force_limit, c->peak_force(), s.stale_timeout, s.engage_button - 1,
                          s.clutch_button - 1, s.toggle);
  ServoLink& link = c->link();
  return std::make_unique<ServoLinkedDevice>(std::move(c), link, dc);
}

}  // namespace teleop::openhaptics
