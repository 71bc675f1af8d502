#include "urdf_model.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <functional>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <stdexcept>

namespace teleop::gui {

namespace {

osg::Matrix to_osg(const aiMatrix4x4& m) {
  aiMatrix4x4 t = m;
  t.Transpose();  // assimp is row-major with column vectors; OSG uses row vectors
  return osg::Matrix(&t.a1);
}

osg::ref_ptr<osg::Node> convert(const aiScene* scene, const aiNode* node) {
  auto xf =
      osg::ref_ptr<osg::MatrixTransform>(new osg::MatrixTransform(to_osg(node->mTransformation)));
  if (node->mNumMeshes > 0) {
    auto geode = osg::ref_ptr<osg::Geode>(new osg::Geode);
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
      auto geom = osg::ref_ptr<osg::Geometry>(new osg::Geometry);
      auto v = new osg::Vec3Array;
      auto n = new osg::Vec3Array;
      for (unsigned k = 0; k < mesh->mNumVertices; ++k) {
        v->push_back({mesh->mVertices[k].x, mesh->mVertices[k].y, mesh->mVertices[k].z});
        if (mesh->HasNormals()) {
          n->push_back({mesh->mNormals[k].x, mesh->mNormals[k].y, mesh->mNormals[k].z});
        }
      }
      auto idx = new osg::DrawElementsUInt(GL_TRIANGLES);
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        if (mesh->mFaces[f].mNumIndices != 3) continue;
        for (int j = 0; j < 3; ++j) idx->push_back(mesh->mFaces[f].mIndices[j]);
      }
      geom->setVertexArray(v);
      if (!n->empty()) geom->setNormalArray(n, osg::Array::BIND_PER_VERTEX);
      geom->addPrimitiveSet(idx);
      geode->addDrawable(geom);
    }
    xf->addChild(geode);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    xf->addChild(convert(scene, node->mChildren[c]));
  return xf;
}

osg::Matrix pose_matrix(const urdf::Pose& p) {
  return osg::Matrix::rotate(osg::Quat(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w)) *
         osg::Matrix::translate(p.position.x, p.position.y, p.position.z);
}

}  // namespace

osg::ref_ptr<osg::Node> load_mesh(const std::string& path, std::string* error) {
  Assimp::Importer importer;
  // STL files may carry zero normals: drop them and generate smooth ones.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_DropNormals | aiProcess_GenSmoothNormals);
  if (!scene || !scene->mRootNode) {
    if (error) *error = importer.GetErrorString();
    return nullptr;
  }
  return convert(scene, scene->mRootNode);
}

UrdfModel::UrdfModel(const std::string& urdf_path) : root_(new osg::Group) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error("cannot parse URDF " + urdf_path);
  const std::filesystem::path dir = std::filesystem::path(urdf_path).parent_path();

  auto mat = new osg::Material;
  mat->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.62f, 0.66f, 0.72f, 1.f));
  mat->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.26f, 0.3f, 1.f));
  mat->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.5f, 0.5f, 0.5f, 1.f));
  mat->setShininess(osg::Material::FRONT_AND_BACK, 40.f);
  root_->getOrCreateStateSet()->setAttributeAndModes(mat);
  root_->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);

  std::function<void(const urdf::LinkConstSharedPtr&, osg::Group*)> add_link =
      [&](const urdf::LinkConstSharedPtr& link, osg::Group* parent) {
        for (const auto& vis : link->visual_array) {
          if (!vis || !vis->geometry || vis->geometry->type != urdf::Geometry::MESH) continue;
          const auto* mesh = static_cast<const urdf::Mesh*>(vis->geometry.get());
          std::string file = mesh->filename;
          if (file.rfind("file://", 0) == 0) file = file.substr(7);
          const std::filesystem::path p =
              std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : dir / file;
          std::string err;
          osg::ref_ptr<osg::Node> node = load_mesh(p.string(), &err);
          if (!node) throw std::runtime_error("cannot load mesh " + p.string() + ": " + err);
          auto scale = osg::Matrix::scale(mesh->scale.x, mesh->scale.y, mesh->scale.z);
          auto xf = new osg::MatrixTransform(scale * pose_matrix(vis->origin));
          xf->addChild(node);
          parent->addChild(xf);
        }
        for (const auto& joint : link->child_joints) {
          auto origin =
              new osg::MatrixTransform(pose_matrix(joint->parent_to_joint_origin_transform));
          parent->addChild(origin);
          osg::Group* next = origin;
          if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS ||
              joint->type == urdf::Joint::PRISMATIC) {
            Joint j;
            j.motion = new osg::MatrixTransform;
            j.axis = osg::Vec3d(joint->axis.x, joint->axis.y, joint->axis.z);
            j.prismatic = joint->type == urdf::Joint::PRISMATIC;
            origin->addChild(j.motion);
            next = j.motion.get();
            joints_.push_back(j);
          }
          const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
          if (child) add_link(child, next);
        }
      };
  add_link(model->getRoot(), root_.get());
}

void UrdfModel::set_joints(const double* q, int n) {
  const int count = std::min(n, joint_count());
  for (int i = 0; i < count; ++i) {
    Joint& j = joints_[static_cast<size_t>(i)];
    j.motion->setMatrix(j.prismatic ? osg::Matrix::translate(j.axis * q[i])
                                    : osg::Matrix::rotate(q[i], j.axis));
  }
}

}  // namespace teleop::gui
