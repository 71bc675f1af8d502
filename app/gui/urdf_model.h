#pragma once
/// \file The arm drawn from its URDF: one OSG transform chain per joint, link meshes loaded
/// with assimp (STL/DAE/OBJ), joint angles set per frame.
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>
#include <string>
#include <vector>

namespace teleop::gui {

/// Loads a mesh file with assimp into an OSG node (nullptr and `error` set on failure).
osg::ref_ptr<osg::Node> load_mesh(const std::string& path, std::string* error);

/// An articulated URDF model.
class UrdfModel {
 public:
  /// Parses `urdf_path` and loads every visual mesh; throws std::runtime_error on failure.
  explicit UrdfModel(const std::string& urdf_path);
  /// The model's root node (in the URDF root link frame).
  osg::ref_ptr<osg::Group> root() const { return root_; }
  /// Number of movable joints, in chain order from the root.
  int joint_count() const { return static_cast<int>(joints_.size()); }
  /// Sets the joint positions (rad or m); extra values are ignored.
  void set_joints(const double* q, int n);

 private:
  struct Joint {
    osg::ref_ptr<osg::MatrixTransform> motion;
    osg::Vec3d axis;
    bool prismatic = false;
  };
  osg::ref_ptr<osg::Group> root_;
  std::vector<Joint> joints_;
};

}  // namespace teleop::gui
