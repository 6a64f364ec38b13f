// glTF 2.0 binary (.glb) export of rigidly animated meshes: every mesh is stored once under its
// own node (node name = mesh name) and moved by translation + rotation keyframes, one per
// time step, LINEAR interpolation (slerp for rotations), so Blender and three.js play it.
// Polygons become triangles (quads split along their first diagonal); no normals are stored,
// so viewers shade flat (glTF 2.0, 3.7.2.1: flat normals when none are given).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "body/mesh.h"

namespace mannequin {

struct GltfAnimatedNode {
  std::string name;            // node and mesh name, e.g. "right_lower_arm"
  const Mesh* mesh = nullptr;  // geometry in the node's own frame (positions as float32)
  std::array<float, 4> base_colour{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA of its material
  std::vector<Eigen::Quaterniond> rotations;                 // parent_from_node per keyframe
  std::vector<Eigen::Vector3d> translations;  // parent_from_node per keyframe (same count)
};

struct GltfExportOptions {
  double fps = 100.0;                     // keyframes per second (DH walking data: 100 Hz)
  std::string animation_name = "motion";  // name of the one animation clip
  void Check() const;                     // fps finite and > 0
};

// The .glb bytes. Every node needs the same, non-zero number of keyframes; the node's own
// (static) transform is its first keyframe, so viewers that ignore animation show step one.
// Quaternion signs are made continuous between keyframes so interpolation takes the short way.
std::string FormatAnimatedGlb(const std::vector<GltfAnimatedNode>& nodes,
                              const GltfExportOptions& options = {});
void WriteAnimatedGlb(const std::string& path, const std::vector<GltfAnimatedNode>& nodes,
                      const GltfExportOptions& options = {});

}  // namespace mannequin
