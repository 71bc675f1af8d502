#pragma once
/// \file The virtual stylus's pad (QtWidgets; GUI thread only): a board-plane area to drag the
/// stylus with the left mouse button, a gauge for the board-normal axis (mouse wheel,
/// PageUp/PageDown, W/S), an Engage toggle (E) and the rendered force as an arrow and a bar.
/// It writes PadCommand into the shared InputState and reads StylusStatus/PadConfig at 30 Hz.
#include <QWidget>
#include <array>
#include <memory>

#include "teleop/virtual_stylus/input_state.h"

class QLabel;
class QPushButton;
class QTimer;

namespace teleop::vstylus {

class PanelPart;
class PadArea;
class NormalGauge;
class ForceBar;

/// The panel shown in the GUI's "Device" dock.
class StylusPanel : public QWidget {
  Q_OBJECT
 public:
  /// `state` is the plugin object's shared input state.
  StylusPanel(std::shared_ptr<InputState> state, QWidget* parent = nullptr);
  ~StylusPanel() override;

  /// The commanded target (H_b, m).
  const std::array<double, 3>& target() const { return target_; }
  /// Sets the board-plane target from a point of the pad area (widget coordinates).
  void set_target_from_pad(const QPointF& pos);
  /// Moves the normal-axis target by `notches` steps (positive: away from the board, +z).
  void step_normal(double notches);
  /// Engages (true) or disengages the clutch.
  void set_engaged(bool on);
  bool engaged() const { return engaged_; }
  /// The latest status read from the device.
  const StylusStatus& status() const { return status_; }
  /// The latest configuration read from the device.
  const PadConfig& config() const { return config_; }
  /// The force limit the pad draws forces against: the device's, else the configured one (N).
  double shown_force_limit() const {
    return status_.force_limit > 0 ? status_.force_limit : config_.force_limit;
  }
  /// Reads the shared state and repaints (also called by the 30 Hz timer).
  void refresh();

 protected:
  void keyPressEvent(QKeyEvent* e) override;

 private:
  void publish();
  void adopt_config(const PadConfig& c);

  std::shared_ptr<InputState> state_;
  PadArea* pad_ = nullptr;
  NormalGauge* gauge_ = nullptr;
  ForceBar* bar_ = nullptr;
  QPushButton* engage_ = nullptr;
  QLabel* readout_ = nullptr;
  QTimer* timer_ = nullptr;
  std::array<double, 3> target_{};
  bool has_target_ = false;
  bool engaged_ = false;
  StylusStatus status_;
  PadConfig config_;
  friend class PanelPart;
  friend class PadArea;
  friend class NormalGauge;
  friend class ForceBar;
};

}  // namespace teleop::vstylus
