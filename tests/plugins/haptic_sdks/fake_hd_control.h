#pragma once
/// \file Scripting and inspection of the fake OpenHaptics HD API (fake_openhaptics/). The fake
/// models one device: hdInitDevice succeeds when it is present, the scheduler calls the
/// scheduled callbacks at `rate_hz` on its own thread (or, in manual mode, once in
/// hdStartScheduler and then only from run_cycles()), HD_CURRENT_TRANSFORM is in mm, forces in
/// N, errors stack up for hdGetError. Everything is guarded by one mutex inside the fake.
#include <HD/hd.h>

#include <array>
#include <functional>
#include <string>

namespace fake_hd {

/// The fake device's scripted state (what the "hardware" does).
struct Script {
  bool present = true;                 ///< hdInitDevice fails with HD_COMM_CONFIG_ERROR if not
  std::string model = "Touch";         ///< HD_DEVICE_MODEL_TYPE
  double max_force = 3.3;              ///< HD_NOMINAL_MAX_FORCE (N)
  double max_continuous_force = 0.88;  ///< HD_NOMINAL_MAX_CONTINUOUS_FORCE (N)
  std::array<double, 16> transform{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  ///< mm
  int buttons = 0;                                  ///< HD_CURRENT_BUTTONS
  HDenum calibration = HD_CALIBRATION_OK;           ///< hdCheckCalibration
  int calibration_styles = HD_CALIBRATION_INKWELL;  ///< HD_CALIBRATION_STYLE
  double rate_hz = 1000.0;                          ///< scheduler rate (threaded mode)
  bool manual = false;                              ///< no scheduler thread: run_cycles() drives it
  bool stalled = false;              ///< the scheduler thread stops calling callbacks
  HDerror frame_error = HD_SUCCESS;  ///< raised at every hdEndFrame while set (unplugged)
  int frame_error_internal = 0;
};

/// What the adapter did to the fake device.
struct Observed {
  std::array<double, 3> force{};  ///< last HD_CURRENT_FORCE set inside a frame (N)
  double max_force_norm = 0.0;    ///< largest force norm ever set
  long frames = 0;                ///< completed hdEndFrame calls
  long calls_outside_frame = 0;   ///< HD_CURRENT_* get/set outside hdBeginFrame/hdEndFrame
  bool initialized = false, disabled = false, force_output = false, clamping = false;
  bool scheduler_running = false;
  int scheduled = 0;            ///< callbacks scheduled and not yet done/unscheduled
  int calibration_updates = 0;  ///< hdUpdateCalibration calls
};

/// Restores the default script (a present, calibrated Touch) and clears the observations.
/// Stops a running scheduler first.
void reset();
/// Changes the script under the fake's lock: `f` gets the current script.
void edit(const std::function<void(Script&)>& f);
/// A copy of the current observations.
Observed observed();
/// Manual mode: runs `n` scheduler cycles on the caller's thread.
void run_cycles(int n);
/// Sets the script's stylus position (mm) keeping the rotation.
void set_position_mm(double x, double y, double z);

}  // namespace fake_hd
