#include "teleop/spacemouse/spacemouse_device.h"

#include <poll.h>
#include <spnav.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "block_identity.h"

namespace teleop::spacemouse {

namespace {

std::atomic<bool> g_open{false};  // libspnav keeps a single, process-wide connection

/// Device over an open libspnav connection. read() drains the pending events with
/// spnav_poll_event() (non-blocking; it reads into a stack event, no allocation as long as
/// spnav_remove_events() is never called) and integrates the rates.
class SpaceMouseDevice final : public Device {
 public:
  SpaceMouseDevice(const RateParams& p, int rate_hz) : rate_(p), dt_(1.0 / rate_hz) {
    fd_ = spnav_fd();
  }
  ~SpaceMouseDevice() override {
    spnav_close();
    g_open.store(false);
  }

  void read(std::int64_t tick, DeviceSample& out) noexcept override {
    if (connected_ && connection_lost()) {
      connected_ = false;  // daemon gone: stop moving, drop the clutch, report invalid
      rate_.on_motion({0, 0, 0, 0, 0, 0});
    }
    if (connected_) drain();
    const std::int64_t steps =
        last_tick_ < 0 ? 0 : std::clamp<std::int64_t>(tick - last_tick_, 0, 1000);
    last_tick_ = tick;
    rate_.advance(static_cast<double>(steps) * dt_);
    out.stylus = rate_.pose();
    out.engaged = connected_ && rate_.engaged();
    out.valid = connected_;
  }
  void write(const Vec3&) noexcept override {}  // no actuators
  double force_limit() const noexcept override { return 0.0; }

 private:
  void drain() noexcept {
    spnav_event ev;
    for (int i = 0; i < 256 && spnav_poll_event(&ev) != 0; ++i) {
      if (ev.type == SPNAV_EVENT_MOTION) {
        rate_.on_motion(
            {ev.motion.x, ev.motion.y, ev.motion.z, ev.motion.rx, ev.motion.ry, ev.motion.rz});
      } else if (ev.type == SPNAV_EVENT_BUTTON) {
        rate_.on_button(ev.button.bnum, ev.button.press != 0);
      }
    }
  }
  /// True once the daemon closed the socket (EOF or hang-up); poll/recv, no allocation.
  bool connection_lost() const noexcept {
    if (fd_ < 0) return true;
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, 0) <= 0) return false;
    if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) return true;
    char c;
    return ::recv(fd_, &c, 1, MSG_PEEK | MSG_DONTWAIT) == 0;
  }

  RateInput rate_;
  double dt_;
  int fd_ = -1;
  bool connected_ = true;
  std::int64_t last_tick_ = -1;
};

}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(rate_fields())); }

std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx) {
  const RateParams p = read_params("device.spacemouse", rate_fields(), values);
  if (ctx.rate_hz <= 0) throw ConfigError("device.spacemouse: control rate must be positive");
  if (g_open.exchange(true)) {
    throw ConfigError(
        "device.spacemouse: already open in this process (libspnav allows one connection)");
  }
  if (spnav_open() == -1) {
    // Nothing to close: a failed spnav_open() leaves no socket, and spnav_close() would return -1
    // without freeing the 48 bytes libspnav 1.0 keeps from it (tests/sanitizers/lsan.supp).
    g_open.store(false);
    throw ConfigError(
        "device.spacemouse: cannot connect to spacenavd (is it running? start it with "
        "'systemctl start spacenavd'; socket /var/run/spnav.sock or $SPNAV_SOCKET)");
  }
  return std::make_unique<SpaceMouseDevice>(p, ctx.rate_hz);
}

}  // namespace teleop::spacemouse
