#pragma once
/// \file Scripting and inspection of the fake Force Dimension DHD/DRD API (fake_dhd/). The fake
/// models one device in DHD's base frame (x towards the user, y right, z up; m, N). Its calls
/// return -1 with dhdErrorGetLast() set once `fail` is set (an unplugged device); while
/// `stalled`, dhdGetPosition blocks (a hung USB transfer) until unstalled. One mutex guards it.
#include <drdc.h>

#include <array>
#include <functional>
#include <string>

namespace fake_dhd {

/// The fake device's scripted state.
struct Script {
  bool present = true;               ///< drdOpen fails with DHD_ERROR_NO_DEVICE_FOUND if not
  int type = DHD_DEVICE_OMEGA331;    ///< dhdGetSystemType
  std::string name = "omega.7";      ///< dhdGetSystemName
  bool wrist = true;                 ///< dhdHasWrist
  bool initialized = true;           ///< drdIsInitialized
  bool supported = true;             ///< drdIsSupported
  bool auto_init_fails = false;      ///< drdAutoInit fails with DHD_ERROR_TIMEOUT
  double max_force = -1.0;           ///< dhdGetMaxForce before any dhdSetMaxForce (-1: none)
  std::array<double, 3> position{};  ///< m, DHD frame
  std::array<std::array<double, 3>, 3> frame{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  unsigned buttons = 0;     ///< dhdGetButtonMask
  int fail = DHD_NO_ERROR;  ///< nonzero: every device call fails with this error
  bool stalled = false;     ///< dhdGetPosition blocks while set
  bool saturate = false;    ///< dhdSetForce returns DHD_MOTOR_SATURATED
};

/// What the adapter did.
struct Observed {
  std::array<double, 3> force{};  ///< last dhdSetForce (N, DHD frame)
  double max_force_norm = 0.0;
  long set_force_calls = 0;
  long position_calls = 0;
  bool open = false, forces_enabled = false, closed = false, auto_init_called = false;
  bool regulation_stopped = false;
  double max_force_set = -1.0;  ///< dhdSetMaxForce argument
};

/// Restores the default script (a calibrated omega.7) and clears the observations.
void reset();
/// A copy of the observations.
Observed observed();
/// Changes the script under the fake's lock: `f` gets the current script.
void edit(const std::function<void(Script&)>& f);

}  // namespace fake_dhd
