// The fake Force Dimension DHD/DRD API (see fake_dhd/include/*.h and fake_dhd_control.h).
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>

#include "fake_dhd_control.h"

namespace fake_dhd {
namespace {
std::mutex g_mutex;
std::condition_variable g_changed;
Script g_script;
Observed g_seen;
int g_error = DHD_NO_ERROR;
double g_limit = -1.0;

/// Fails the call (-1) when the script says the device is gone.
bool failing_locked() {
  if (g_script.fail == DHD_NO_ERROR) return false;
  g_error = g_script.fail;
  return true;
}
}  // namespace

void reset() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_script = Script{};
  g_seen = Observed{};
  g_error = DHD_NO_ERROR;
  g_limit = -1.0;
  g_changed.notify_all();
}

Observed observed() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_seen;
}

void edit(const std::function<void(Script&)>& f) {
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    f(g_script);
  }
  g_changed.notify_all();
}

}  // namespace fake_dhd

using namespace fake_dhd;

extern "C" {

int drdOpen(void) { return drdOpenID(0); }

int drdOpenID(char id) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_script.present || id != 0) {
    g_error = DHD_ERROR_NO_DEVICE_FOUND;
    return -1;
  }
  if (g_seen.open) {
    g_error = DHD_ERROR_DEVICE_IN_USE;
    return -1;
  }
  g_seen.open = true;
  g_seen.closed = false;
  g_limit = g_script.max_force;
  return 0;
}

int dhdOpen(void) { return drdOpen(); }
int dhdOpenID(char id) { return drdOpenID(id); }

int drdClose(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_seen.open = false;
  g_seen.closed = true;
  return 0;
}
int dhdClose(char id) { return drdClose(id); }

bool drdIsSupported(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_script.supported;
}

bool drdIsInitialized(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_script.initialized;
}

int drdAutoInit(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_seen.auto_init_called = true;
  if (g_script.auto_init_fails) {
    g_error = DHD_ERROR_TIMEOUT;
    return -1;
  }
  g_script.initialized = true;
  return 0;
}

int drdStop(bool, char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_seen.regulation_stopped = true;
  return 0;
}

int dhdGetSystemType(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_script.type;
}

const char* dhdGetSystemName(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_script.name.c_str();
}

bool dhdHasWrist(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_script.wrist;
}

int dhdEnableForce(unsigned char val, char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (failing_locked()) return -1;
  g_seen.forces_enabled = val == DHD_ON;
  return 0;
}

double dhdGetMaxForce(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_limit;
}

int dhdSetMaxForce(double f, char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_seen.max_force_set = f;
  g_limit = f;
  return 0;
}

int dhdGetPosition(double* px, double* py, double* pz, char) {
  std::unique_lock<std::mutex> lock(g_mutex);
  ++g_seen.position_calls;
  g_changed.wait(lock, [] { return !g_script.stalled; });
  if (failing_locked()) return -1;
  *px = g_script.position[0];
  *py = g_script.position[1];
  *pz = g_script.position[2];
  return 0;
}

int dhdGetOrientationFrame(double m[3][3], char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (failing_locked()) return -1;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      m[r][c] = g_script.frame[static_cast<size_t>(r)][static_cast<size_t>(c)];
  return 0;
}

unsigned int dhdGetButtonMask(char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_script.fail == DHD_NO_ERROR ? g_script.buttons : 0u;
}

int dhdSetForce(double fx, double fy, double fz, char) {
  std::lock_guard<std::mutex> lock(g_mutex);
  ++g_seen.set_force_calls;
  if (failing_locked()) return -1;
  g_seen.force = {fx, fy, fz};
  g_seen.max_force_norm = std::max(g_seen.max_force_norm, std::sqrt(fx * fx + fy * fy + fz * fz));
  return g_script.saturate ? DHD_MOTOR_SATURATED : 0;
}

int dhdErrorGetLast(void) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_error;
}

const char* dhdErrorGetStr(int error) {
  switch (error) {
    case DHD_NO_ERROR:
      return "fake DHD: no error";
    case DHD_ERROR_COM:
      return "fake DHD: USB communication error";
    case DHD_ERROR_NO_DEVICE_FOUND:
      return "fake DHD: no device found";
    case DHD_ERROR_TIMEOUT:
      return "fake DHD: timeout";
    case DHD_ERROR_DEVICE_IN_USE:
      return "fake DHD: device in use";
    default:
      return "fake DHD: error";
  }
}

const char* dhdErrorGetLastStr(void) { return dhdErrorGetStr(dhdErrorGetLast()); }

}  // extern "C"
