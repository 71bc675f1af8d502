// The fake OpenHaptics HD API (see fake_openhaptics/include/HD/hd.h and fake_hd_control.h).
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "fake_hd_control.h"

namespace fake_hd {
namespace {

struct Callback {
  HDSchedulerCallback fn;
  void* user;
  HDSchedulerHandle handle;
};

std::recursive_mutex g_mutex;  // recursive: callbacks call the API while a cycle holds it
Script g_script;
Observed g_seen;
std::deque<HDErrorInfo> g_errors;
std::vector<Callback> g_callbacks;
HDSchedulerHandle g_next_handle = 1;
bool g_in_frame = false;
std::thread g_thread;
std::atomic<bool> g_stop{false};

void push_error(HDerror code, int internal = 0) { g_errors.push_back({code, internal, 1}); }

void cycle_locked() {
  for (size_t i = 0; i < g_callbacks.size();) {
    const Callback c = g_callbacks[i];
    if (c.fn(c.user) == HD_CALLBACK_DONE) {
      g_callbacks.erase(g_callbacks.begin() + static_cast<long>(i));
      --g_seen.scheduled;
    } else {
      ++i;
    }
  }
}

void thread_main() {
  auto next = std::chrono::steady_clock::now();
  while (!g_stop.load()) {
    double rate;
    {
      std::lock_guard<std::recursive_mutex> lock(g_mutex);
      rate = g_script.rate_hz;
      if (!g_script.stalled) cycle_locked();
    }
    next += std::chrono::nanoseconds(static_cast<long long>(1e9 / rate));
    std::this_thread::sleep_until(next);
  }
}

void stop_thread() {
  g_stop.store(true);
  if (g_thread.joinable()) g_thread.join();
  g_stop.store(false);
}

bool current_param(HDenum p) {
  return p == HD_CURRENT_BUTTONS || p == HD_CURRENT_POSITION || p == HD_CURRENT_TRANSFORM ||
         p == HD_CURRENT_FORCE;
}

}  // namespace

void reset() {
  stop_thread();
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  g_script = Script{};
  g_seen = Observed{};
  g_errors.clear();
  g_callbacks.clear();
  g_in_frame = false;
}

Observed observed() {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  return g_seen;
}

void run_cycles(int n) {
  for (int i = 0; i < n; ++i) {
    std::lock_guard<std::recursive_mutex> lock(g_mutex);
    cycle_locked();
  }
}

void set_position_mm(double x, double y, double z) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  g_script.transform[12] = x;
  g_script.transform[13] = y;
  g_script.transform[14] = z;
}

void edit(const std::function<void(Script&)>& f) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  f(g_script);
}

}  // namespace fake_hd

using namespace fake_hd;

extern "C" {

HHD hdInitDevice(HDstring) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (!g_script.present) {
    push_error(HD_COMM_CONFIG_ERROR, 11);
    return HD_INVALID_HANDLE;
  }
  if (g_seen.initialized && !g_seen.disabled) {
    push_error(HD_DEVICE_ALREADY_INITIATED);
    return HD_INVALID_HANDLE;
  }
  g_seen.initialized = true;
  g_seen.disabled = false;
  return 1;
}

void hdDisableDevice(HHD) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  g_seen.disabled = true;
}

void hdMakeCurrentDevice(HHD h) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (h != 1) push_error(HD_BAD_HANDLE);
}

void hdBeginFrame(HHD) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (g_in_frame) push_error(HD_ILLEGAL_BEGIN);
  g_in_frame = true;
}

void hdEndFrame(HHD) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (!g_in_frame) push_error(HD_ILLEGAL_END);
  g_in_frame = false;
  ++g_seen.frames;
  if (g_script.frame_error != HD_SUCCESS)
    push_error(g_script.frame_error, g_script.frame_error_internal);
}

void hdEnable(HDenum cap) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (cap == HD_FORCE_OUTPUT) g_seen.force_output = true;
  if (cap == HD_MAX_FORCE_CLAMPING) g_seen.clamping = true;
}

void hdDisable(HDenum cap) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (cap == HD_FORCE_OUTPUT) g_seen.force_output = false;
  if (cap == HD_MAX_FORCE_CLAMPING) g_seen.clamping = false;
}

HDboolean hdIsEnabled(HDenum cap) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  return cap == HD_FORCE_OUTPUT ? g_seen.force_output
                                : cap == HD_MAX_FORCE_CLAMPING && g_seen.clamping;
}

void hdGetIntegerv(HDenum p, HDint* v) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (current_param(p) && !g_in_frame) ++g_seen.calls_outside_frame;
  if (p == HD_CURRENT_BUTTONS) {
    *v = g_script.buttons;
  } else if (p == HD_CALIBRATION_STYLE) {
    *v = g_script.calibration_styles;
  } else {
    push_error(HD_INVALID_ENUM);
  }
}

void hdGetDoublev(HDenum p, HDdouble* v) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (current_param(p) && !g_in_frame) ++g_seen.calls_outside_frame;
  switch (p) {
    case HD_CURRENT_TRANSFORM:
      for (int i = 0; i < 16; ++i) v[i] = g_script.transform[static_cast<size_t>(i)];
      break;
    case HD_CURRENT_POSITION:
      for (int i = 0; i < 3; ++i) v[i] = g_script.transform[static_cast<size_t>(12 + i)];
      break;
    case HD_NOMINAL_MAX_FORCE:
      *v = g_script.max_force;
      break;
    case HD_NOMINAL_MAX_CONTINUOUS_FORCE:
      *v = g_script.max_continuous_force;
      break;
    default:
      push_error(HD_INVALID_ENUM);
  }
}

HDstring hdGetString(HDenum p) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (p != HD_DEVICE_MODEL_TYPE) {
    push_error(HD_INVALID_ENUM);
    return nullptr;
  }
  return g_script.model.c_str();
}

void hdSetDoublev(HDenum p, const HDdouble* v) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (p != HD_CURRENT_FORCE) {
    push_error(HD_INVALID_ENUM);
    return;
  }
  if (!g_in_frame) {
    ++g_seen.calls_outside_frame;
    push_error(HD_INVALID_OPERATION);
    return;
  }
  for (int i = 0; i < 3; ++i) g_seen.force[static_cast<size_t>(i)] = v[i];
  g_seen.max_force_norm =
      std::max(g_seen.max_force_norm, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
}

HDErrorInfo hdGetError(void) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (g_errors.empty()) return {HD_SUCCESS, 0, 1};
  const HDErrorInfo e = g_errors.front();
  g_errors.pop_front();
  return e;
}

HDstring hdGetErrorString(HDerror code) {
  switch (code) {
    case HD_SUCCESS:
      return "fake HD: no error";
    case HD_COMM_ERROR:
      return "fake HD: communication error (device unplugged?)";
    case HD_COMM_CONFIG_ERROR:
      return "fake HD: no device configured or found";
    case HD_DEVICE_FAULT:
      return "fake HD: device fault";
    case HD_DEVICE_ALREADY_INITIATED:
      return "fake HD: device already initiated";
    case HD_WARM_MOTORS:
      return "fake HD: motors overheated";
    case HD_EXCEEDED_MAX_FORCE:
      return "fake HD: exceeded the maximum force";
    case HD_ILLEGAL_BEGIN:
      return "fake HD: illegal begin frame";
    case HD_ILLEGAL_END:
      return "fake HD: illegal end frame";
    case HD_INVALID_OPERATION:
      return "fake HD: invalid operation";
    default:
      return "fake HD: error";
  }
}

HDenum hdCheckCalibration(void) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  return g_script.calibration;
}

void hdUpdateCalibration(HDenum style) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  ++g_seen.calibration_updates;
  if ((g_script.calibration_styles & static_cast<int>(style)) != 0 &&
      g_script.calibration == HD_CALIBRATION_NEEDS_UPDATE) {
    g_script.calibration = HD_CALIBRATION_OK;
  }
}

void hdStartScheduler(void) {
  bool manual;
  {
    std::lock_guard<std::recursive_mutex> lock(g_mutex);
    if (g_seen.scheduler_running) return;
    g_seen.scheduler_running = true;
    manual = g_script.manual;
    if (manual) cycle_locked();  // one cycle, so a factory waiting for the first sample sees it
  }
  if (!manual) g_thread = std::thread(thread_main);
}

void hdStopScheduler(void) {
  stop_thread();
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  g_seen.scheduler_running = false;
}

HDSchedulerHandle hdScheduleAsynchronous(HDSchedulerCallback fn, void* user, HDushort) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  const HDSchedulerHandle h = g_next_handle++;
  g_callbacks.push_back({fn, user, h});
  ++g_seen.scheduled;
  return h;
}

void hdUnschedule(HDSchedulerHandle h) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  for (size_t i = 0; i < g_callbacks.size(); ++i) {
    if (g_callbacks[i].handle == h) {
      g_callbacks.erase(g_callbacks.begin() + static_cast<long>(i));
      --g_seen.scheduled;
      return;
    }
  }
  push_error(HD_INVALID_OPERATION);
}

}  // extern "C"
