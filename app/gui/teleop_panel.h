#pragma once
/// \file The "Teleop" dock: the teleoperation state (clutched / aligning / following, engaged,
/// saturated, stopped) as the operator's state panel, the run-time teleop modes (motion scale,
/// translation and rotation locks, feedback scale and cap, alignment gate) applied at the next
/// tick boundary, each side's force limits, and what the loaded scenario is about.
#include <QColor>
#include <QString>
#include <QWidget>

#include "teleop/core/mapping.h"
#include "teleop/core/teleop_modes.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/tick_record.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace teleop::gui {

/// What the operator is shown about the teleoperation state of one record.
struct TeleopStatus {
  QString text;   ///< "FOLLOWING", "ALIGNING 12°", "CLUTCHED", "STOPPED", ... (+ " · SATURATED")
  QColor colour;  ///< badge / tool colour
  bool saturated = false;
  bool stopped = false;
};
/// The state of record `r` (`have` false: before the first tick); `stopped` when the run ended on
/// a safety stop or a broken chalk.
TeleopStatus teleop_status(const TickRecord& r, bool have, bool stopped);

/// The Teleop dock's widget.
class TeleopPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TeleopPanel(QWidget* parent = nullptr);
  /// Shows `sc`'s teleop modes, force limits and description.
  void set_scenario(const Scenario& sc);
  /// Updates the state panel.
  void show_status(const TeleopStatus& s, const TickRecord& r, bool have);
  /// The modes as currently set in the panel.
  TeleopModes::Params params() const { return params_; }
  /// Sets the modes (as if the user had changed the controls) and emits changed().
  void set_params(const TeleopModes::Params& p);
  /// The state label's text (for tests).
  QString state_text() const;
  QDoubleSpinBox* motion_scale_box() const { return scale_; }
  QDoubleSpinBox* feedback_scale_box() const { return feedback_; }
  QDoubleSpinBox* align_tolerance_box() const { return align_tol_; }
  QCheckBox* lock_translation_box() const { return lock_t_; }
  QCheckBox* lock_rotation_box() const { return lock_r_; }
  QPushButton* register_button() const { return register_; }
  /// Registers the stylus to the tool at the last shown record (tool_rotation such that the
  /// stylus and the robot are aligned there) and emits changed(); false before the first tick.
  bool register_alignment();

 signals:
  /// The user changed a mode: apply `p` at the next tick boundary.
  void changed(const TeleopModes::Params& p);

 private:
  void read_controls();
  void write_controls();

  TeleopModes::Params params_;
  Mat3 R_hb_to_rb_ = Mat3::Identity();  ///< the scenario's mapping rotation
  TickRecord last_{};                   ///< the last record shown
  bool writing_ = false;
  bool shown_have_ = false;
  std::uint8_t shown_phase_ = 255;
  QLabel* state_ = nullptr;
  QLabel* detail_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QCheckBox* lock_t_ = nullptr;
  QCheckBox* lock_r_ = nullptr;
  QDoubleSpinBox* feedback_ = nullptr;
  QDoubleSpinBox* max_force_ = nullptr;
  QDoubleSpinBox* align_tol_ = nullptr;
  QDoubleSpinBox* align_rate_ = nullptr;
  QPushButton* register_ = nullptr;
  QLabel* limits_ = nullptr;
  QLabel* about_ = nullptr;
};

}  // namespace teleop::gui
