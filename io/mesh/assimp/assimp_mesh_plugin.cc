// The plugin behind io/mesh/assimp_plugin.h, the only code that links Assimp. Loaded with
// dlopen by the first FBX, Collada, STL or OFF read of a process. Nothing here throws across the
// plugin boundary: every failure becomes `false` and a message.
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/units.h"
#include "io/mesh/assimp_plugin.h"

namespace {

using mannequin::LoadedMesh;
using mannequin::SkinJoint;

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m[r][c];  // aiMatrix4x4 is row-major
  }
  return out;
}

template <typename T>
bool Meta(const aiScene& scene, const char* key, T& value) {
  return scene.mMetaData != nullptr && scene.mMetaData->Get(key, value);
}

// A number of the scene's metadata whatever type the importer stored it as.
bool MetaNumber(const aiScene& scene, const char* key, double& value) {
  float f;
  double d;
  int32_t i;
  if (Meta(scene, key, d)) return value = d, true;
  if (Meta(scene, key, f)) return value = f, true;
  if (Meta(scene, key, i)) return value = i, true;
  return false;
}

std::string AxisName(double axis, double sign) {
  const int a = static_cast<int>(axis);
  if (a < 0 || a > 2) return "";
  return std::string(sign < 0 ? "-" : "") + "xyz"[a];
}

std::string UnitsName(double metres_per_unit) {
  return std::string(mannequin::LengthUnitName(metres_per_unit));
}

class SceneReader {
 public:
  SceneReader(const aiScene& scene, const std::string& name, const std::string& part)
      : scene_(scene), name_(name), part_(part) {}

  void Run(LoadedMesh& out) {
    CollectBoneNames(scene_.mRootNode, 0);
    Visit(scene_.mRootNode, Eigen::Matrix4d::Identity(), "", 0, out);
    for (SkinJoint& joint : out.skin) {
      auto up = ancestor_bone_.find(joint.name);
      if (up != ancestor_bone_.end() && !up->second.empty())
        joint.parent = joint_index_[up->second];
    }
    Frame(out);
    if (skipped_ > 0) {
      out.notes.push_back(name_ + ": " + std::to_string(skipped_) +
                          " point or line faces were skipped");
    }
    if (!out.skin.empty()) {
      out.notes.push_back(name_ + ": bind pose of a skin of " + std::to_string(out.skin.size()) +
                          " joints (bone offset matrices)");
    }
  }

 private:
  static constexpr int kMaxDepth = 256;

  void CollectBoneNames(const aiNode* node, int depth) {
    if (node == nullptr || depth > kMaxDepth) return;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene_.mNumMeshes) continue;
      const aiMesh* mesh = scene_.mMeshes[node->mMeshes[m]];
      for (unsigned b = 0; b < mesh->mNumBones; ++b) bones_.insert(mesh->mBones[b]->mName.C_Str());
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      CollectBoneNames(node->mChildren[c], depth + 1);
  }

  // Meshes in node order; `bone_above` is the nearest ancestor node that is a bone.
  void Visit(const aiNode* node, const Eigen::Matrix4d& parent, std::string bone_above, int depth,
             LoadedMesh& out) {
    if (node == nullptr || depth > kMaxDepth) return;
    const Eigen::Matrix4d world = parent * ToEigen(node->mTransformation);
    const std::string node_name = node->mName.C_Str();
    if (bones_.count(node_name) && !ancestor_bone_.count(node_name)) {
      ancestor_bone_[node_name] = bone_above;
      bone_above = node_name;
    }
    if (node->mNumMeshes > 0 && std::find(out.mesh_nodes.begin(), out.mesh_nodes.end(),
                                          node_name) == out.mesh_nodes.end()) {
      out.mesh_nodes.push_back(node_name);
    }
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene_.mNumMeshes) continue;
      const aiMesh& mesh = *scene_.mMeshes[node->mMeshes[m]];
      // --part: the node of that name, or a mesh of that name (as for glTF).
      if (part_.empty() || node_name == part_ || part_ == mesh.mName.C_Str()) {
        AddMesh(mesh, world, out);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      Visit(node->mChildren[c], world, bone_above, depth + 1, out);
    }
  }

  // The joint list's index for a bone, adding it (position filled once a mesh names it).
  int JointIndexOf(const std::string& bone, LoadedMesh& out) {
    auto it = joint_index_.find(bone);
    if (it != joint_index_.end()) return it->second;
    SkinJoint joint;
    joint.name = bone;
    out.skin.push_back(joint);
    return joint_index_[bone] = static_cast<int>(out.skin.size()) - 1;
  }

  void AddMesh(const aiMesh& mesh, const Eigen::Matrix4d& world_from_mesh, LoadedMesh& out) {
    const int first = static_cast<int>(out.mesh.nodes.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.mesh.nodes.push_back((world_from_mesh * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3) {
        ++skipped_;
        continue;
      }
      // Triangulated by aiProcess_Triangulate; a fan keeps any larger face's boundary.
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
        const unsigned a = face.mIndices[0], b = face.mIndices[k], c = face.mIndices[k + 1];
        if (a >= mesh.mNumVertices || b >= mesh.mNumVertices || c >= mesh.mNumVertices) continue;
        if (a == b || b == c || a == c) continue;
        out.mesh.polygons.push_back(mannequin::Polygon::Triangle(
            first + static_cast<int>(a), first + static_cast<int>(b), first + static_cast<int>(c)));
      }
    }
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const int j = JointIndexOf(bone.mName.C_Str(), out);
      if (placed_.count(j)) continue;
      // offset = bone_from_mesh at bind time: the joint centre is world_from_mesh * offset^-1.
      const Eigen::Matrix4d offset = ToEigen(bone.mOffsetMatrix);
      const Eigen::FullPivLU<Eigen::Matrix4d> lu(offset);
      if (!offset.allFinite() || !lu.isInvertible()) continue;
      const Eigen::Vector3d p = (world_from_mesh * lu.inverse()).block<3, 1>(0, 3);
      if (!p.allFinite()) continue;
      out.skin[static_cast<std::size_t>(j)].p_in_mesh = p;
      placed_.insert(j);
    }
  }

  // What the file declares. Collada: Assimp has turned the file's up axis into +Y (root
  // transform) and applied its unit; +Z then faces the viewer (COLLADA 1.4, <up_axis>). FBX:
  // its GlobalSettings axes and UnitScaleFactor (centimetres per unit), kept by Assimp as
  // metadata; the vertices stay in file axes and units.
  void Frame(LoadedMesh& out) {
    std::string ext = std::filesystem::path(name_).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".dae" || ext == ".zae") {
      out.frame = {"m", "y", "z", "Collada (up axis and unit as declared, made +Y up by Assimp)"};
      return;
    }
    if (ext != ".fbx") return;  // STL, OFF: no units nor axes stated (inferred as for OBJ)
    double up = 0, up_sign = 0, front = 0, front_sign = 0, scale = 0;
    if (MetaNumber(scene_, "UpAxis", up) && MetaNumber(scene_, "UpAxisSign", up_sign) &&
        MetaNumber(scene_, "FrontAxis", front) && MetaNumber(scene_, "FrontAxisSign", front_sign)) {
      out.frame.up = AxisName(up, up_sign);
      out.frame.front = AxisName(front, front_sign);
      if (out.frame.up->empty() || out.frame.front->empty() || up == front) {
        out.frame.up.reset();
        out.frame.front.reset();
      }
    }
    if (MetaNumber(scene_, "UnitScaleFactor", scale) && scale > 0) {
      const std::string units = UnitsName(scale / 100.0);
      if (!units.empty()) out.frame.units = units;
    }
    out.frame.source = "FBX GlobalSettings (UpAxis, FrontAxis, UnitScaleFactor)";
  }

  const aiScene& scene_;
  std::string name_;
  std::string part_;  // only the meshes of the nodes (or meshes) of this name; empty: all
  std::set<std::string> bones_;
  std::map<std::string, int> joint_index_;
  std::map<std::string, std::string> ancestor_bone_;
  std::set<int> placed_;
  int skipped_ = 0;
};

bool Read(const std::string& path, const std::string* bytes, const std::string& part,
          LoadedMesh* out, std::string* error) {
  try {
    Assimp::Importer importer;
    // Keep the skin's bind data and the file's own hierarchy; our welding is done later.
    const unsigned flags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;
    const aiScene* scene = nullptr;
    if (bytes != nullptr) {
      std::string hint = std::filesystem::path(path).extension().string();
      if (!hint.empty()) hint.erase(0, 1);
      scene = importer.ReadFileFromMemory(bytes->data(), bytes->size(), flags, hint.c_str());
    } else {
      scene = importer.ReadFile(path, flags);
    }
    if (scene == nullptr || scene->mRootNode == nullptr) {
      *error = importer.GetErrorString();
      if (error->empty()) *error = "no scene";
      return false;
    }
    SceneReader(*scene, path, part).Run(*out);
    // A part that matched nothing: the caller names the mesh nodes.
    if (out->mesh.polygons.empty() && part.empty()) {
      *error = "no triangles in the file";
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const mannequin::AssimpPlugin*
mannequin_assimp_plugin() {
  static const mannequin::AssimpPlugin plugin{mannequin::kAssimpPluginVersion, &Read};
  return &plugin;
}
