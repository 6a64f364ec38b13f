// Loads any supported mesh file by its extension into the global frame:
// .seg (legacy body segment, R and t applied), .obj, .ply, .glb/.gltf (tinygltf), and through
// the Assimp plugin (io/mesh/assimp_plugin.h) .fbx, .dae and .zae. Files with a skin give
// their bind pose: the polygons as skinned with every joint at its bind matrix, and the joints.
#pragma once

#include <string>
#include <vector>

#include "body/mesh.h"
#include "io/mesh/skinned_mesh.h"

namespace mannequin {

struct MeshLoadOptions {
  std::string group;  // OBJ: read only this `g`/`o` group; empty reads every polygon
  // glTF, FBX, Collada: read only the meshes of the nodes of this name (or the meshes of this
  // name); empty reads every node. None of that name is an Error listing the mesh nodes.
  std::string part;
};

// A mesh and what the reader changed on the way (e.g. n-gons triangulated), one line each.
struct LoadedMesh {
  Mesh mesh;
  std::vector<std::string> notes;
  std::vector<SkinJoint> skin;          // bind-pose joints of the first skin; empty without one
  DeclaredFrame frame;                  // what the format states about units and axes
  std::vector<std::string> mesh_nodes;  // FBX, Collada: the names of the nodes holding meshes
};

// True for the extensions LoadMeshFile reads through Assimp (.fbx, .dae, .zae).
bool IsAssimpMeshFile(const std::string& path);

Mesh LoadMeshFile(const std::string& path, const MeshLoadOptions& options = {});
LoadedMesh LoadMeshFileWithNotes(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace mannequin
