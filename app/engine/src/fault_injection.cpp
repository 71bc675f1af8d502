#include "teleop/engine/fault_injection.h"

#include <cmath>
#include <limits>
#include <string>

#include "teleop/core/enum_names.h"

namespace teleop {

namespace {
constexpr EnumName<FaultKind> kFaultKinds[] = {
    {FaultKind::kDeviceDropout, "device_dropout"},
    {FaultKind::kDeviceNan, "device_nan"},
    {FaultKind::kFtSpike, "ft_spike"},
    {FaultKind::kFtFreeze, "ft_freeze"},
    {FaultKind::kFtNan, "ft_nan"},
    {FaultKind::kRemoteStall, "remote_stall"},
    {FaultKind::kClockOverrun, "clock_overrun"},
};
}  // namespace

const char* to_string(FaultKind k) noexcept { return name_of(kFaultKinds, k); }

ParamTable faults_param_table() {
  ParamTable t;
  for (int i = 0; i < static_cast<int>(FaultKind::kCount); ++i) {
    const std::string k = to_string(static_cast<FaultKind>(i));
    t.push_back(scalar_param(k + ".start", "s", 0.0, 0.0, 86400.0, "start of the " + k + " fault"));
    t.push_back(scalar_param(k + ".duration", "s", 0.0, 0.0, 86400.0,
                             "duration of the " + k + " fault (0: off)"));
  }
  t.push_back(vec3_param("ft_spike.force", "N", Vec3(0, 0, 200), -1e5, 1e5,
                         "force the F/T spike adds to the reading (sensor frame)"));
  return t;
}

FaultPlan FaultPlan::configure(const ParamValues& values, int rate_hz) {
  FaultPlan p;
  for (int i = 0; i < static_cast<int>(FaultKind::kCount); ++i) {
    const std::string k = to_string(static_cast<FaultKind>(i));
    const double start = values.scalar(k + ".start");
    const double duration = values.scalar(k + ".duration");
    Window& w = p.windows_[static_cast<size_t>(i)];
    if (duration > 0.0) {
      w.begin = std::llround(start * rate_hz);
      w.end = w.begin + std::max<std::int64_t>(1, std::llround(duration * rate_hz));
    }
  }
  p.spike_ = values.vec3("ft_spike.force");
  return p;
}

bool FaultPlan::any() const noexcept {
  for (const Window& w : windows_)
    if (w.end > w.begin) return true;
  return false;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class FaultyDevice final : public Device {
 public:
  FaultyDevice(std::unique_ptr<Device> inner, const FaultPlan& plan)
      : inner_(std::move(inner)), plan_(plan) {}
  std::vector<IntendedStroke> intended_strokes() const override {
    return inner_->intended_strokes();
  }
  std::vector<DeviceTrait> traits() const override { return inner_->traits(); }
  void observe(const SceneView& view) noexcept override { inner_->observe(view); }
  void read(std::int64_t tick, DeviceSample& out) noexcept override {
    tick_ = tick;
    inner_->read(tick, out);  // the device's own time runs on whatever the loop does
    if (plan_.active(FaultKind::kDeviceDropout, tick) ||
        plan_.active(FaultKind::kClockOverrun, tick)) {
      out.valid = false;
    }
    if (plan_.active(FaultKind::kDeviceNan, tick)) out.stylus.p.setConstant(kNaN);
  }
  void write(const Vec3& force) noexcept override {
    if (!plan_.active(FaultKind::kClockOverrun, tick_)) last_ = force;
    inner_->write(last_);
  }
  double force_limit() const noexcept override { return inner_->force_limit(); }
  const char* error_text() const noexcept override { return inner_->error_text(); }
  bool live() const noexcept override { return inner_->live(); }

 private:
  std::unique_ptr<Device> inner_;
  FaultPlan plan_;
  std::int64_t tick_ = 0;
  Vec3 last_ = Vec3::Zero();
};

class FaultyRemote final : public Remote {
 public:
  FaultyRemote(std::unique_ptr<Remote> inner, const FaultPlan& plan)
      : inner_(std::move(inner)), plan_(plan) {
    inner_->initial_state(last_state_);
    last_cmd_.pose = last_state_.ee;
  }
  void initial_state(RemoteState& out) const noexcept override { inner_->initial_state(out); }
  void step(const RemoteCommand& cmd, RemoteState& out) noexcept override {
    const std::int64_t k = tick_++;
    if (plan_.active(FaultKind::kRemoteStall, k)) {
      out = last_state_;
      out.events = kEventNone;
      return;
    }
    if (plan_.active(FaultKind::kClockOverrun, k)) {
      inner_->step(last_cmd_, out);  // the robot keeps executing the last command it got
    } else {
      last_cmd_ = cmd;
      inner_->step(cmd, out);
    }
    last_state_ = out;  // the true plant state, before the sensor faults below
    if (plan_.active(FaultKind::kFtFreeze, k)) {
      if (k == plan_.begin(FaultKind::kFtFreeze)) frozen_ = last_reported_;
      out.sensor = frozen_;
    }
    if (plan_.active(FaultKind::kFtSpike, k)) out.sensor.force += plan_.spike_force();
    if (plan_.active(FaultKind::kFtNan, k)) out.sensor.force.setConstant(kNaN);
    last_reported_ = out.sensor;
  }

 private:
  std::unique_ptr<Remote> inner_;
  FaultPlan plan_;
  std::int64_t tick_ = 0;
  RemoteState last_state_;
  RemoteCommand last_cmd_;
  Wrench frozen_, last_reported_;
};

}  // namespace

std::unique_ptr<Device> make_faulty_device(std::unique_ptr<Device> inner, const FaultPlan& plan) {
  return std::make_unique<FaultyDevice>(std::move(inner), plan);
}

std::unique_ptr<Remote> make_faulty_remote(std::unique_ptr<Remote> inner, const FaultPlan& plan) {
  return std::make_unique<FaultyRemote>(std::move(inner), plan);
}

}  // namespace teleop
