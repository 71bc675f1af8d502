#include "teleop/dhd/dhd_device.h"

#include <drdc.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "block_identity.h"
#include "teleop/core/servo_adapter.h"

namespace teleop::dhd {

namespace {

constexpr const char* kBlock = "device.dhd";

std::string last_error() {
  const char* t = dhdErrorGetLastStr();
  return t != nullptr && t[0] != '\0' ? t : "unknown DHD error";
}

/// Settings that belong to the open device, shared by every Device of the process.
struct ConnectionKey {
  long long device_index = -1;
  std::string calibration;
  long long servo_rate = 0;
  bool realtime = true;
  double command_timeout = 0.0;
  double ramp_time = 0.0;
  bool operator==(const ConnectionKey&) const = default;
};

/// The open device, its servo thread and its ServoLink.
class Connection {
 public:
  Connection(const ConnectionKey& key, const ServoLinkParams& lp, const Hooks& hooks)
      : key_(key), link_(lp, hooks.clock), manual_(hooks.manual_servo) {}
  ~Connection() { close(); }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// Opens, checks the calibration, reads the limits; throws ConfigError with the SDK's text.
  void open(double force_limit);
  /// Starts the servo thread (or, manual, runs one cycle).
  void start();
  /// Stops the thread, zero force, forces off, closes.
  void close() noexcept;
  /// One servo cycle; false once an SDK error stopped the loop.
  bool cycle() noexcept;

  const ConnectionKey& key() const { return key_; }
  ServoLink& link() { return link_; }
  double limit() const { return limit_; }
  const std::string& name() const { return name_; }
  bool manual() const { return manual_; }

 private:
  void servo_main() noexcept;

  ConnectionKey key_;
  ServoLink link_;
  bool manual_;
  int id_ = -1;
  int type_ = DHD_DEVICE_NONE;
  bool wrist_ = false;
  double limit_ = 0.0;
  std::string name_ = "Force Dimension device";
  std::thread thread_;
  std::atomic<bool> stop_{false};
  bool failed_ = false;  // servo thread only
};

void Connection::open(double force_limit) {
  id_ = key_.device_index < 0 ? drdOpen() : drdOpenID(static_cast<char>(key_.device_index));
  if (id_ < 0) {
    const std::string which = key_.device_index < 0 ? std::string("a Force Dimension device")
                                                    : "device " + std::to_string(key_.device_index);
    throw ConfigError(std::string(kBlock) + ": cannot open " + which + ": " + last_error() +
                      " (is it plugged in and powered, and are the udev rules installed?)");
  }
  const char id = static_cast<char>(id_);
  type_ = dhdGetSystemType(id);
  if (const char* n = dhdGetSystemName(id); n != nullptr && n[0] != '\0') name_ = n;
  if (!drdIsInitialized(id)) {
    if (type_ == DHD_DEVICE_FALCON) {
      throw ConfigError(std::string(kBlock) + ": the " + name_ +
                        " is not homed: move its grip through the full range (all the way out, "
                        "then in) until it reports homed, then start again");
    }
    if (key_.calibration != "auto" || !drdIsSupported(id)) {
      throw ConfigError(std::string(kBlock) + ": the " + name_ +
                        " is not calibrated: calibrate it with Force Dimension's tools, or set "
                        "calibration: auto (the device then moves by itself through its "
                        "workspace: keep clear), then start again");
    }
    if (drdAutoInit(id) < 0)
      throw ConfigError(std::string(kBlock) + ": auto-calibration failed: " + last_error());
    drdStop(true, id);  // leave DRD's regulation; forces stay on for DHD
  }
  wrist_ = dhdHasWrist(id);
  // The device's limit: the SDK's (after lowering it to force_limit), else the datasheet value.
  double sdk_limit = dhdGetMaxForce(id);
  const double nominal = sdk_limit > 0.0 ? sdk_limit : nominal_force(type_);
  if (force_limit > 0.0 && (nominal <= 0.0 || force_limit < nominal)) {
    if (dhdSetMaxForce(force_limit, id) < 0)
      throw ConfigError(std::string(kBlock) + ": cannot set the force limit: " + last_error());
    sdk_limit = dhdGetMaxForce(id);
  }
  limit_ = sdk_limit > 0.0 ? sdk_limit : nominal;
  if (force_limit > 0.0 && force_limit < limit_) limit_ = force_limit;
  if (!(limit_ > 0.0 && std::isfinite(limit_))) {
    throw ConfigError(std::string(kBlock) + ": the " + name_ +
                      " reports no force limit and its type is unknown: set force_limit");
  }
  link_.set_force_limit(limit_);
}

void Connection::start() {
  if (dhdSetForce(0.0, 0.0, 0.0, static_cast<char>(id_)) < 0 ||
      dhdEnableForce(DHD_ON, static_cast<char>(id_)) < 0) {
    throw ConfigError(std::string(kBlock) + ": cannot enable forces on the " + name_ + ": " +
                      last_error());
  }
  if (manual_) {
    cycle();
    return;
  }
  thread_ = std::thread([this] { servo_main(); });
}

void Connection::close() noexcept {
  if (id_ < 0) return;
  link_.shutdown();
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  const char id = static_cast<char>(id_);
  dhdSetForce(0.0, 0.0, 0.0, id);
  dhdEnableForce(DHD_OFF, id);
  drdClose(id);
  id_ = -1;
}

bool Connection::cycle() noexcept {
  if (failed_) return false;
  const char id = static_cast<char>(id_);
  double p[3] = {0, 0, 0};
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int rc = dhdGetPosition(&p[0], &p[1], &p[2], id);
  if (rc >= 0 && wrist_) rc = dhdGetOrientationFrame(r, id);
  const unsigned buttons = rc >= 0 ? dhdGetButtonMask(id) : 0u;
  bool saturated = false;
  if (rc >= 0) {
    const Vec3 f = force_to_dhd(link_.force_to_render());
    rc = dhdSetForce(f.x(), f.y(), f.z(), id);
    saturated = rc == DHD_MOTOR_SATURATED;
  }
  if (rc < 0) {
    char text[160];
    const char* sdk = dhdErrorGetLastStr();
    std::snprintf(text, sizeof text, "%s (DHD error %d)",
                  sdk != nullptr && sdk[0] != '\0' ? sdk : "unknown DHD error", dhdErrorGetLast());
    link_.publish_error(text);
    dhdSetForce(0.0, 0.0, 0.0, id);  // best effort; the device may be gone
    failed_ = true;
    return false;
  }
  ServoSample s;
  s.set_pose(pose_from_dhd(p, r));
  s.buttons = buttons;
  s.saturated = saturated;
  link_.publish(s);
  return true;
}

void Connection::servo_main() noexcept {
  if (key_.realtime) {
    sched_param sp{};
    sp.sched_priority = 80;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);  // falls back to SCHED_OTHER
  }
  const long period_ns = 1000000000L / static_cast<long>(key_.servo_rate);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  while (!stop_.load(std::memory_order_acquire)) {
    if (!cycle()) return;  // the error is published; the Device reports it and goes invalid
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1000000000L) {
      next.tv_nsec -= 1000000000L;
      ++next.tv_sec;
    }
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec > next.tv_sec + 1) next = now;  // far behind (a stall): do not catch up
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
}

SharedConnection<Connection> g_connection;  // the process's open device, shared by its Devices

/// The ServoLinkedDevice of a connection that runs its servo cycles on the test's thread.
class ManualDevice final : public ServoLinkedDevice {
 public:
  ManualDevice(std::shared_ptr<Connection> c, const Config& dc)
      : ServoLinkedDevice(c, c->link(), dc), connection_(c.get()) {}
  void run(int n) {
    for (int i = 0; i < n; ++i) connection_->cycle();
  }

 private:
  Connection* connection_;
};

/// The block's parameters.
struct Settings {
  long long device_index = -1;
  std::string calibration = "require";
  double force_limit = 0.0;
  int engage_button = 0;
  int clutch_button = -1;
  bool toggle = true;
  long long servo_rate = 1000;
  bool realtime = true;
  double stale_timeout = 0.005;
  double command_timeout = 0.02;
  double ramp_time = 0.01;
};

ParamFields<Settings> fields() {
  using S = Settings;
  return {
      field("device_index", "", &S::device_index, -1, 15,
            "Device to open (-1: the first available one)"),
      field("calibration", &S::calibration, {"require", "auto"},
            "require: refuse an uncalibrated device; auto: let DRD calibrate it (the device moves "
            "by itself!)"),
      field("force_limit", "N", &S::force_limit, 0.0, 50.0,
            "Force clamp (0: the device's own limit, dhdGetMaxForce or the datasheet's)"),
      field("engage_button", "", &S::engage_button, 0, 31,
            "Button that engages teleoperation (0: the first)"),
      field("clutch_button", "", &S::clutch_button, -1, 31,
            "Button that disengages while held, to reposition (-1: none)"),
      engage_mode_field(&S::toggle),
      field("servo_rate", "Hz", &S::servo_rate, 200, 10000, "Rate of the adapter's servo thread"),
      field("realtime", &S::realtime, "Run the servo thread SCHED_FIFO when permitted"),
      stale_timeout_field(&S::stale_timeout),
      command_timeout_field(&S::command_timeout),
      ramp_time_field(&S::ramp_time),
  };
}

}  // namespace

Pose pose_from_dhd(const double p[3], const double r[3][3]) noexcept {
  Mat3 rd;
  rd << r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2];
  Mat3 perm;
  perm << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  Pose pose;
  pose.p = Vec3(p[1], p[2], p[0]);
  pose.q = Quat(Mat3(perm * rd * perm.transpose())).normalized();
  return pose;
}

Vec3 force_to_dhd(const Vec3& f) noexcept { return Vec3(f.z(), f.x(), f.y()); }

double nominal_force(int type) noexcept {
  switch (type) {
    case DHD_DEVICE_OMEGA3:
    case DHD_DEVICE_OMEGA33:
    case DHD_DEVICE_OMEGA33_LEFT:
    case DHD_DEVICE_OMEGA331:
    case DHD_DEVICE_OMEGA331_LEFT:
      return 12.0;
    case DHD_DEVICE_DELTA3:
    case DHD_DEVICE_SIGMA331:
    case DHD_DEVICE_SIGMA331_LEFT:
      return 20.0;
    case DHD_DEVICE_FALCON:
      return 9.0;
    default:
      return 0.0;
  }
}

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext&,
                                      const Hooks& hooks) {
  const Settings s = read_params(kBlock, fields(), values);
  const ConnectionKey key{s.device_index, s.calibration,     s.servo_rate,
                          s.realtime,     s.command_timeout, s.ramp_time};
  std::shared_ptr<Connection> c = g_connection.get(
      [&](const Connection& open) {
        return open.key() == key && open.manual() == hooks.manual_servo;
      },
      [](const Connection& open) {
        return already_open_message(kBlock, open.name(),
                                    "device_index, calibration, servo_rate, realtime, "
                                    "command_timeout, ramp_time");
      },
      [&] {
        auto fresh = std::make_shared<Connection>(
            key, ServoLinkParams{0.0, key.command_timeout, key.ramp_time}, hooks);
        fresh->open(s.force_limit);  // on a throw the Connection's destructor closes it again
        fresh->start();
        first_servo_sample(fresh->link(), kBlock, "thread", "the " + fresh->name());
        return fresh;
      });
  const ServoLinkedDevice::Config dc = servo_device_config(
      s.force_limit, c->limit(), s.stale_timeout, s.engage_button, s.clutch_button, s.toggle);
  if (c->manual()) return std::make_unique<ManualDevice>(std::move(c), dc);
  ServoLink& link = c->link();
  return std::make_unique<ServoLinkedDevice>(std::move(c), link, dc);
}

bool run_servo_cycles(Device& device, int n) {
  auto* d = dynamic_cast<ManualDevice*>(&device);
  if (d == nullptr) return false;
  d->run(n);
  return true;
}

}  // namespace teleop::dhd
