// The spacemouse Device: the error without a daemon, and a run against a scripted fake spacenavd
// (libspnav's protocol v0: 8 int32 per event) on a private socket named by $SPNAV_SOCKET.
#include "teleop/spacemouse/spacemouse_device.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <string>
#include <thread>

namespace teleop::spacemouse {
namespace {

bool system_daemon_present() { return std::filesystem::exists("/var/run/spnav.sock"); }

TEST(SpaceMouseDevice, WithoutADaemonTheFactoryFailsClearly) {
  if (system_daemon_present()) GTEST_SKIP() << "a spacenavd is running on this machine";
  ::setenv("SPNAV_SOCKET", "/nonexistent/teleop-spnav.sock", 1);
  for (int attempt = 0; attempt < 2; ++attempt) {  // a failed open leaves nothing behind
    try {
      create_device({}, BlockContext{});
      FAIL() << "expected ConfigError";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(
                    "device.spacemouse: cannot connect to spacenavd (is it running?"),
                std::string::npos)
          << e.what();
    }
  }
  ::unsetenv("SPNAV_SOCKET");
}

TEST(SpaceMouseDevice, RejectsBadParametersByName) {
  ParamValues v;
  v.set_scalar("deadband", 2.0);
  try {
    create_device(v, BlockContext{});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'deadband'"), std::string::npos) << e.what();
  }
}

/// A fake spacenavd: accepts one client, sends `frames`, keeps the connection until disconnect().
class FakeDaemon {
 public:
  FakeDaemon() {
    dir_ = std::filesystem::temp_directory_path() / ("teleop-spnav-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "spnav.sock").string();
    listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.copy(addr.sun_path, sizeof addr.sun_path - 1);
    ::unlink(path_.c_str());
    EXPECT_EQ(::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(::listen(listen_fd_, 1), 0);
  }
  ~FakeDaemon() {
    if (thread_.joinable()) thread_.join();
    if (client_fd_ >= 0) ::close(client_fd_);
    ::close(listen_fd_);
    std::filesystem::remove_all(dir_);
  }
  const std::string& path() const { return path_; }

  /// Accepts the client and sends the frames; `sent` is set once they are all written.
  void serve(std::vector<std::array<std::int32_t, 8>> frames, std::promise<void> sent) {
    thread_ = std::thread([this, frames = std::move(frames), sent = std::move(sent)]() mutable {
      client_fd_ = ::accept(listen_fd_, nullptr, nullptr);
      // libspnav opens with a protocol-change request and waits for one int: answer protocol 0.
      std::int32_t request = 0, protocol0 = 0;
      (void)!::read(client_fd_, &request, sizeof request);
      (void)!::write(client_fd_, &protocol0, sizeof protocol0);
      for (const auto& f : frames) (void)!::write(client_fd_, f.data(), sizeof f);
      sent.set_value();
    });
  }
  void disconnect() {
    if (thread_.joinable()) thread_.join();
    ::shutdown(client_fd_, SHUT_RDWR);
  }

 private:
  std::filesystem::path dir_;
  std::string path_;
  int listen_fd_ = -1, client_fd_ = -1;
  std::thread thread_;
};

TEST(SpaceMouseDevice, FollowsTheRatesOfAScriptedDaemon) {
  FakeDaemon daemon;
  ::setenv("SPNAV_SOCKET", daemon.path().c_str(), 1);
  std::promise<void> sent;
  auto sent_f = sent.get_future();
  // UEV_MOTION (0): full right + full towards the screen; UEV_PRESS (1) of button 0.
  daemon.serve({{0, 350, 0, 350, 0, 0, 0, 16}, {1, 0, 0, 0, 0, 0, 0, 0}}, std::move(sent));
  ParamValues v;
  v.set_scalar("deadband", 0.0);
  auto dev = create_device(v, BlockContext{});  // rate 1 kHz
  ::unsetenv("SPNAV_SOCKET");
  ASSERT_EQ(sent_f.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(dev->force_limit(), 0.0);  // no force feedback
  DeviceSample s;
  dev->read(0, s);  // drains both events
  ASSERT_TRUE(s.valid);
  ASSERT_TRUE(s.engaged);
  for (std::int64_t k = 1; k <= 1000; ++k) dev->read(k, s);
  EXPECT_NEAR(s.stylus.p.x(), 0.05, 1e-9);   // 0.05 m/s for 1 s
  EXPECT_NEAR(s.stylus.p.z(), -0.05, 1e-9);  // libspnav +z (away) = H_b -z
  daemon.disconnect();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  dev->read(1001, s);
  EXPECT_FALSE(s.valid);    // daemon gone
  EXPECT_FALSE(s.engaged);  // and the clutch drops
  dev->read(2000, s);
  EXPECT_NEAR(s.stylus.p.x(), 0.05, 1e-9);  // nothing moves after the loss
  dev.reset();
  // The single libspnav connection is free again.
  if (!system_daemon_present()) {
    ::setenv("SPNAV_SOCKET", "/nonexistent/teleop-spnav.sock", 1);
    EXPECT_THROW(create_device({}, BlockContext{}), ConfigError);
    ::unsetenv("SPNAV_SOCKET");
  }
}

}  // namespace
}  // namespace teleop::spacemouse
