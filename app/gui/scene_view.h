#pragma once
/// \file The 3D view of the remote scene: OpenSceneGraph rendered in a QOpenGLWidget
/// (compatibility profile, embedded graphics window, default FBO set in every paintGL).
#include <QColor>
#include <QElapsedTimer>
#include <QOpenGLFramebufferObject>
#include <QOpenGLWidget>
#include <cstdint>
#include <memory>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>
#include <vector>

#include "teleop/engine/registry.h"
#include "teleop/engine/scenario.h"
#include "teleop/engine/tick_record.h"

class QLabel;

namespace teleop::gui {

class UrdfModel;

/// Camera presets.
enum class CameraPreset { kFront, kSide, kTool };

/// 3D view of the arm (or the ideal-point tool), the board, the chalk trace, the contact-force
/// arrow and the p_h / p_d markers. Orbit/pan/zoom with the mouse (trackball manipulator).
class SceneView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Rebuilds the scene for `scenario` (board plane, arm or point tool) and clears the trace; what
  /// to draw comes from the remote's capabilities in `registry` (surface, robot description).
  void set_scenario(const Scenario& scenario, const BlockRegistry& registry,
                    const QString& resource_dir);
  /// Clears the chalk trace.
  void clear_trace();
  /// Adds a record: trace point when in contact. Cheap; call for every drained record.
  void add_record(const TickRecord& r);
  /// Updates the poses and markers from the latest record (call once per GUI frame).
  void show_state(const TickRecord& r);
  /// Shows the teleop state: a text badge in the view's corner and the colour of the halo
  /// around the tool (grey clutched, amber aligning, green following, red stopped).
  void set_teleop_status(const QString& text, const QColor& colour);
  /// The badge's text (for tests).
  QString badge_text() const;
  /// True while the contact-force arrow is drawn (a force above 0.05 N is shown).
  bool force_arrow_visible() const { return arrow_->getNodeMask() != 0; }
  /// Moves the camera to a preset.
  void set_camera(CameraPreset preset);
  /// Frames rendered since construction, and the mean fps over the last second.
  std::int64_t frames() const { return frames_; }
  double fps() const { return fps_; }
  /// Renders the view's camera now at `width` x `height` into an offscreen FBO and returns it as
  /// height x width x 3 RGB bytes (top row first), for the episode's camera frames. GUI thread;
  /// costs one render at that size.
  std::vector<std::uint8_t> capture_rgb(int width, int height);
  /// The record show_state() last displayed (for tests and the episode timeline).
  const TickRecord& shown() const { return shown_; }
  /// Points in the chalk trace.
  size_t trace_size() const { return trace_points_->size(); }
  /// Non-empty when the URDF or a mesh failed to load (the view then draws the point tool).
  QString load_error() const { return load_error_; }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  osgGA::EventQueue* events();
  void build_static();

  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Group> dynamic_;
  osg::ref_ptr<osg::MatrixTransform> board_;
  osg::ref_ptr<osg::MatrixTransform> tool_;
  osg::ref_ptr<osg::MatrixTransform> ghost_;
  osg::ref_ptr<osg::MatrixTransform> pd_marker_;
  osg::ref_ptr<osg::MatrixTransform> arrow_;
  osg::ref_ptr<osg::MatrixTransform> halo_;
  osg::ref_ptr<osg::Material> halo_material_;
  QLabel* badge_ = nullptr;
  osg::ref_ptr<osg::Geometry> trace_;
  osg::ref_ptr<osg::Vec3Array> trace_points_;
  osg::ref_ptr<osg::Material> tool_material_;
  std::unique_ptr<UrdfModel> arm_;
  osg::Vec3d board_point_{0, 0, 0};
  osg::Vec3d board_normal_{0, 0, 1};
  osg::Vec3d last_tip_{0, 0, 0.1};
  osg::Vec3d last_trace_{1e9, 1e9, 1e9};
  bool trace_break_ = true;
  QString load_error_;
  std::int64_t frames_ = 0;
  double fps_ = 0.0;
  QElapsedTimer fps_timer_;
  std::int64_t fps_frames_ = 0;
  double dpr_ = 1.0;
  TickRecord shown_{};
  std::unique_ptr<QOpenGLFramebufferObject> capture_fbo_;  // camera frames (capture_rgb)
};

}  // namespace teleop::gui
