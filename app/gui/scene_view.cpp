#include "scene_view.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QWheelEvent>
#include <cmath>
#include <cstring>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/LightModel>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/ShapeDrawable>
#include <osgGA/TrackballManipulator>

#include "teleop/core/types.h"
#include "teleop/engine/remote_query.h"
#include "urdf_model.h"

namespace teleop::gui {

namespace {

osg::Material* material(const osg::Vec4& c, bool emissive = false) {
  auto m = new osg::Material;
  m->setDiffuse(osg::Material::FRONT_AND_BACK, c);
  m->setAmbient(osg::Material::FRONT_AND_BACK, c * 0.4f);
  m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.4f, 0.4f, 0.4f, 1.f));
  m->setShininess(osg::Material::FRONT_AND_BACK, 30.f);
  if (emissive) m->setEmission(osg::Material::FRONT_AND_BACK, c * 0.6f);
  m->setAlpha(osg::Material::FRONT_AND_BACK, c.a());
  return m;
}

osg::Geode* shape(osg::Shape* s, const osg::Vec4& colour) {
  auto hints = new osg::TessellationHints;
  hints->setDetailRatio(1.5f);
  auto d = new osg::ShapeDrawable(s, hints);
  d->setColor(colour);
  auto g = new osg::Geode;
  g->addDrawable(d);
  g->getOrCreateStateSet()->setAttributeAndModes(material(colour));
  return g;
}

void make_transparent(osg::Node* n) {
  osg::StateSet* ss = n->getOrCreateStateSet();
  ss->setMode(GL_BLEND, osg::StateAttribute::ON);
  ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0, 1, false));
}

osg::Vec3d v3(const V3& v) { return {v[0], v[1], v[2]}; }

// Board axes: z = normal, y = base z projected on the board ("up"), x = y × z.
void board_axes(const osg::Vec3d& n, osg::Vec3d& x, osg::Vec3d& y) {
  osg::Vec3d up(0, 0, 1);
  if (std::abs(n * up) > 0.95) up = osg::Vec3d(0, 1, 0);
  y = up - n * (up * n);
  y.normalize();
  x = y ^ n;
}

osg::Vec4 contact_colour(std::uint8_t state) {
  switch (static_cast<ContactState>(state)) {
    case ContactState::kCollision:
      return {1.0f, 0.8f, 0.1f, 1.f};
    case ContactState::kPenetration:
      return {0.2f, 0.85f, 0.3f, 1.f};
    case ContactState::kSaturation:
      return {0.95f, 0.2f, 0.15f, 1.f};
    default:
      return {0.35f, 0.55f, 0.95f, 1.f};
  }
}

}  // namespace

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  root_ = new osg::Group;
  auto* lm = new osg::LightModel;  // brighter ambient and two-sided lighting: no black faces
  lm->setAmbientIntensity(osg::Vec4(0.45f, 0.45f, 0.48f, 1.f));
  lm->setTwoSided(true);
  root_->getOrCreateStateSet()->setAttributeAndModes(lm);
  dynamic_ = new osg::Group;
  root_->addChild(dynamic_);
  build_static();
  fps_timer_.start();
}

SceneView::~SceneView() {
  if (capture_fbo_) {  // the FBO belongs to this widget's context
    makeCurrent();
    capture_fbo_.reset();
    doneCurrent();
  }
}

void SceneView::build_static() {
  // Tool tip sphere (coloured by contact state) with a holder cylinder for the point tool.
  tool_ = new osg::MatrixTransform;
  tool_material_ = material(contact_colour(0));
  auto tip = shape(new osg::Sphere(osg::Vec3(), 0.008f), contact_colour(0));
  tip->getOrCreateStateSet()->setAttributeAndModes(tool_material_);
  tool_->addChild(tip);
  // Ghost of p_h (transparent) and marker of p_d.
  ghost_ = new osg::MatrixTransform;
  ghost_->addChild(shape(new osg::Sphere(osg::Vec3(), 0.012f), {0.7f, 0.8f, 1.0f, 0.35f}));
  make_transparent(ghost_);
  pd_marker_ = new osg::MatrixTransform;
  pd_marker_->addChild(shape(new osg::Box(osg::Vec3(), 0.012f), {1.0f, 0.55f, 0.0f, 1.f}));
  // Force arrow: unit length along +z, scaled per frame.
  arrow_ = new osg::MatrixTransform;
  const osg::Vec4 arrow_colour(1.0f, 0.25f, 0.6f, 1.f);
  arrow_->addChild(shape(new osg::Cylinder(osg::Vec3(0, 0, 0.4f), 0.04f, 0.8f), arrow_colour));
  arrow_->addChild(shape(new osg::Cone(osg::Vec3(0, 0, 0.8f), 0.09f, 0.2f), arrow_colour));
  arrow_->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
  arrow_->setNodeMask(0);  // no force measured yet: no arrow
  // Halo around the tool tip, coloured by the teleop state.
  halo_ = new osg::MatrixTransform;
  halo_material_ = material({0.5f, 0.5f, 0.55f, 0.35f});
  auto halo = shape(new osg::Sphere(osg::Vec3(), 0.022f), {0.5f, 0.5f, 0.55f, 0.35f});
  halo->getOrCreateStateSet()->setAttributeAndModes(halo_material_);
  halo_->addChild(halo);
  make_transparent(halo_);
  // Chalk trace: one line strip per stroke.
  trace_ = new osg::Geometry;
  trace_points_ = new osg::Vec3Array;
  trace_->setVertexArray(trace_points_);
  auto colours = new osg::Vec4Array;
  colours->push_back({0.97f, 0.97f, 0.92f, 1.f});
  trace_->setColorArray(colours, osg::Array::BIND_OVERALL);
  trace_->setUseDisplayList(false);
  trace_->setUseVertexBufferObjects(true);
  trace_->setDataVariance(osg::Object::DYNAMIC);
  auto trace_geode = new osg::Geode;
  trace_geode->addDrawable(trace_);
  trace_geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  trace_geode->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(3.f));
  root_->addChild(trace_geode);
  board_ = new osg::MatrixTransform;
  root_->addChild(board_);
  root_->addChild(tool_);
  root_->addChild(pd_marker_);
  root_->addChild(arrow_);
  root_->addChild(ghost_);
  root_->addChild(halo_);
}

void SceneView::set_scenario(const Scenario& sc, const BlockRegistry& registry,
                             const QString& resource_dir) {
  dynamic_->removeChildren(0, dynamic_->getNumChildren());
  arm_.reset();
  load_error_.clear();
  const SurfacePlane surface = remote_surface(sc, registry).value_or(SurfacePlane{});
  board_point_ = osg::Vec3d(surface.point.x(), surface.point.y(), surface.point.z());
  board_normal_ = osg::Vec3d(surface.normal.x(), surface.normal.y(), surface.normal.z());
  osg::Vec3d bx, by;
  board_axes(board_normal_, bx, by);
  osg::Matrix m(bx.x(), bx.y(), bx.z(), 0, by.x(), by.y(), by.z(), 0, board_normal_.x(),
                board_normal_.y(), board_normal_.z(), 0, board_point_.x(), board_point_.y(),
                board_point_.z(), 1);
  board_->setMatrix(m);
  board_->removeChildren(0, board_->getNumChildren());
  board_->addChild(
      shape(new osg::Box(osg::Vec3(0, 0, -0.01f), 1.2f, 0.9f, 0.02f), {0.12f, 0.27f, 0.2f, 1.f}));
  board_->addChild(shape(new osg::Box(osg::Vec3(0, 0, -0.012f), 1.26f, 0.96f, 0.018f),
                         {0.45f, 0.3f, 0.15f, 1.f}));  // frame

  // The arm, when the remote has a URDF.
  if (const auto robot = remote_robot_description(sc, registry)) {
    QString urdf = QString::fromStdString(*robot);
    if (urdf.isEmpty()) urdf = QDir(resource_dir).filePath(QStringLiteral("robots/ur5e.urdf"));
    if (QFileInfo(urdf).isRelative()) {
      const QString a = QDir(QString::fromStdString(sc.base_dir)).filePath(urdf);
      urdf = QFileInfo::exists(a) ? a : QDir(resource_dir).filePath(urdf);
    }
    try {
      arm_ = std::make_unique<UrdfModel>(urdf.toStdString());
      dynamic_->addChild(arm_->root());
    } catch (const std::exception& e) {
      load_error_ = QString::fromUtf8(e.what());
    }
  }
  if (!arm_) {
    // Point tool: a holder cylinder above the tip along the board normal.
    auto holder = new osg::MatrixTransform;
    holder->addChild(
        shape(new osg::Cylinder(osg::Vec3(0, 0, 0.06f), 0.006f, 0.1f), {0.85f, 0.85f, 0.8f, 1.f}));
    holder->addChild(
        shape(new osg::Cylinder(osg::Vec3(0, 0, 0.16f), 0.015f, 0.1f), {0.3f, 0.3f, 0.35f, 1.f}));
    holder->setName("holder");
    dynamic_->addChild(holder);
  }
  last_tip_ = board_point_ + board_normal_ * 0.05;
  arrow_->setNodeMask(0);
  clear_trace();
  set_camera(CameraPreset::kFront);
}

void SceneView::clear_trace() {
  trace_points_->clear();
  trace_->removePrimitiveSet(0, trace_->getNumPrimitiveSets());
  trace_points_->dirty();
  trace_->dirtyBound();
  trace_break_ = true;
}

void SceneView::add_record(const TickRecord& r) {
  const bool contact = r.contact_state != static_cast<std::uint8_t>(ContactState::kNoContact);
  if (!contact) {
    trace_break_ = true;
    return;
  }
  // The trace lies on the board face, 0.5 mm in front of it.
  osg::Vec3d p = v3(r.p_ee);
  p = p - board_normal_ * ((p - board_point_) * board_normal_) + board_normal_ * 0.0005;
  if (!trace_break_ && (p - last_trace_).length() < 0.0005) return;
  if (trace_break_) {
    trace_->addPrimitiveSet(
        new osg::DrawArrays(GL_LINE_STRIP, static_cast<GLint>(trace_points_->size()), 0));
    trace_break_ = false;
  }
  trace_points_->push_back(p);
  auto* strip =
      static_cast<osg::DrawArrays*>(trace_->getPrimitiveSet(trace_->getNumPrimitiveSets() - 1));
  strip->setCount(strip->getCount() + 1);
  strip->dirty();
  trace_points_->dirty();
  trace_->dirtyBound();
  last_trace_ = p;
}

void SceneView::show_state(const TickRecord& r) {
  shown_ = r;
  const osg::Vec3d tip = v3(r.p_ee);
  last_tip_ = tip;
  tool_->setMatrix(osg::Matrix::translate(tip));
  halo_->setMatrix(osg::Matrix::translate(tip));
  tool_material_->setDiffuse(osg::Material::FRONT_AND_BACK, contact_colour(r.contact_state));
  tool_material_->setAmbient(osg::Material::FRONT_AND_BACK, contact_colour(r.contact_state) * 0.5f);
  ghost_->setMatrix(osg::Matrix::translate(v3(r.p_h)));
  pd_marker_->setMatrix(osg::Matrix::translate(v3(r.p_d)));
  if (arm_) {
    arm_->set_joints(r.joints.data(), r.joint_count);
  } else if (dynamic_->getNumChildren() > 0) {
    auto* holder = dynamic_cast<osg::MatrixTransform*>(dynamic_->getChild(0));
    if (holder) {
      holder->setMatrix(osg::Matrix::rotate(osg::Vec3d(0, 0, 1), board_normal_) *
                        osg::Matrix::translate(tip));
    }
  }
  const osg::Vec3d f = v3(r.f_e);
  const double mag = f.length();
  if (mag > 0.05) {
    const double len = std::min(0.3, 0.01 * mag);  // 1 cm per newton, at most 30 cm
    arrow_->setNodeMask(~0u);
    arrow_->setMatrix(osg::Matrix::scale(len * 0.5, len * 0.5, len) *
                      osg::Matrix::rotate(osg::Vec3d(0, 0, 1), f / mag) *
                      osg::Matrix::translate(tip));
  } else {
    arrow_->setNodeMask(0);
  }
}

void SceneView::set_teleop_status(const QString& text, const QColor& colour) {
  if (!badge_) {
    badge_ = new QLabel(this);
    badge_->setObjectName(QStringLiteral("teleopBadge"));
    badge_->setAttribute(Qt::WA_TransparentForMouseEvents);
    badge_->move(8, 8);
  }
  if (badge_->text() != text || badge_->property("colour").value<QColor>() != colour) {
    badge_->setText(text);
    badge_->setProperty("colour", colour);
    badge_->setStyleSheet(QStringLiteral("QLabel { background: %1; color: white; font-weight: "
                                         "bold; font-size: 12pt; padding: 3px 8px; "
                                         "border-radius: 4px; }")
                              .arg(colour.name()));
    badge_->adjustSize();
    badge_->show();
    const osg::Vec4 c(colour.redF(), colour.greenF(), colour.blueF(), 0.45f);
    halo_material_->setDiffuse(osg::Material::FRONT_AND_BACK, c);
    halo_material_->setAmbient(osg::Material::FRONT_AND_BACK, c * 0.6f);
    halo_material_->setEmission(osg::Material::FRONT_AND_BACK, c * 0.4f);
    update();
  }
}

QString SceneView::badge_text() const { return badge_ ? badge_->text() : QString(); }

void SceneView::set_camera(CameraPreset preset) {
  osg::Vec3d bx, by;
  board_axes(board_normal_, bx, by);
  osg::Vec3d eye, center = board_point_, up = by;
  switch (preset) {
    case CameraPreset::kFront:  // from behind the robot, looking at the board
      center = board_point_ + board_normal_ * 0.25;
      eye = board_point_ + board_normal_ * 1.9 + by * 0.55 + bx * 0.7;
      break;
    case CameraPreset::kSide:
      center = board_point_ + board_normal_ * 0.3;
      eye = center + bx * 1.8 + board_normal_ * 0.2 + by * 0.35;
      break;
    case CameraPreset::kTool:
      center = last_tip_;
      eye = last_tip_ + board_normal_ * 0.3 + by * 0.08 + bx * 0.08;
      break;
  }
  if (!viewer_) return;
  auto* m = viewer_->getCameraManipulator();
  m->setHomePosition(eye, center, up);
  m->home(0.0);
  update();
}

osgGA::EventQueue* SceneView::events() { return window_->getEventQueue(); }

void SceneView::initializeGL() {
  dpr_ = devicePixelRatioF();
  viewer_ = new osgViewer::Viewer;
  window_ = viewer_->setUpViewerAsEmbeddedInWindow(0, 0, static_cast<int>(width() * dpr_),
                                                   static_cast<int>(height() * dpr_));
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  osg::Camera* cam = viewer_->getCamera();
  cam->setClearColor(osg::Vec4(0.16f, 0.17f, 0.2f, 1.f));
  cam->setProjectionMatrixAsPerspective(40.0, static_cast<double>(width()) / std::max(1, height()),
                                        0.01, 50.0);
  viewer_->setCameraManipulator(new osgGA::TrackballManipulator);
  viewer_->setSceneData(root_);
  viewer_->realize();
  set_camera(CameraPreset::kFront);
}

void SceneView::resizeGL(int w, int h) {
  dpr_ = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr_), ph = static_cast<int>(h * dpr_);
  window_->resized(0, 0, pw, ph);
  events()->windowResize(0, 0, pw, ph);
  viewer_->getCamera()->setViewport(0, 0, pw, ph);
  viewer_->getCamera()->setProjectionMatrixAsPerspective(
      40.0, static_cast<double>(pw) / std::max(1, ph), 0.01, 50.0);
}

void SceneView::paintGL() {
  window_->setDefaultFboId(defaultFramebufferObject());
  viewer_->frame();
  ++frames_;
  ++fps_frames_;
  if (fps_timer_.elapsed() >= 1000) {
    fps_ = fps_frames_ * 1000.0 / fps_timer_.elapsed();
    fps_frames_ = 0;
    fps_timer_.restart();
  }
}

std::vector<std::uint8_t> SceneView::capture_rgb(int width, int height) {
  std::vector<std::uint8_t> out(static_cast<size_t>(width) * height * 3, 0);
  if (!viewer_ || !isValid()) return out;
  // Render the same camera at the frame size into an FBO of its own: far fewer pixels than the
  // widget (llvmpipe is fill-bound), and no scaling afterwards.
  makeCurrent();
  if (!capture_fbo_ || capture_fbo_->size() != QSize(width, height)) {
    capture_fbo_ = std::make_unique<QOpenGLFramebufferObject>(
        width, height, QOpenGLFramebufferObject::CombinedDepthStencil);
  }
  osg::Camera* cam = viewer_->getCamera();
  const osg::ref_ptr<osg::Viewport> saved_vp = new osg::Viewport(*cam->getViewport());
  const osg::Matrixd saved_proj = cam->getProjectionMatrix();
  cam->setViewport(0, 0, width, height);
  cam->setProjectionMatrixAsPerspective(40.0, static_cast<double>(width) / height, 0.01, 50.0);
  capture_fbo_->bind();
  window_->setDefaultFboId(capture_fbo_->handle());
  viewer_->frame();
  const QImage img = capture_fbo_->toImage().convertToFormat(QImage::Format_RGB888);
  capture_fbo_->release();
  cam->setViewport(saved_vp.get());
  cam->setProjectionMatrix(saved_proj);
  window_->setDefaultFboId(defaultFramebufferObject());
  doneCurrent();
  if (img.width() != width || img.height() != height) return out;
  for (int y = 0; y < height; ++y) {
    std::memcpy(out.data() + static_cast<size_t>(y) * width * 3, img.constScanLine(y),
                static_cast<size_t>(width) * 3);
  }
  return out;
}

namespace {
int osg_button(Qt::MouseButton b) {
  return b == Qt::LeftButton ? 1 : b == Qt::MiddleButton ? 2 : b == Qt::RightButton ? 3 : 0;
}
}  // namespace

void SceneView::mousePressEvent(QMouseEvent* e) {
  events()->mouseButtonPress(e->position().x() * dpr_, e->position().y() * dpr_,
                             osg_button(e->button()));
  update();
}
void SceneView::mouseReleaseEvent(QMouseEvent* e) {
  events()->mouseButtonRelease(e->position().x() * dpr_, e->position().y() * dpr_,
                               osg_button(e->button()));
  update();
}
void SceneView::mouseMoveEvent(QMouseEvent* e) {
  events()->mouseMotion(e->position().x() * dpr_, e->position().y() * dpr_);
  update();
}
void SceneView::wheelEvent(QWheelEvent* e) {
  events()->mouseScroll(e->angleDelta().y() > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                                                : osgGA::GUIEventAdapter::SCROLL_DOWN);
  update();
}

}  // namespace teleop::gui
