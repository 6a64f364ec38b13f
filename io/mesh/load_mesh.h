// Loads any supported mesh file by its extension into the global frame:
// .seg (legacy body segment, R and t applied), .obj, .ply, .glb/.gltf (tinygltf), and through
// the Assimp plugin (io/mesh/assimp_plugin.h) the scenes .fbx, .dae and .zae and the plain
// surfaces a scanner or a CAD tool writes, .stl (binary and ASCII), .off and .3mf. Files with a
// skin give their bind pose: the polygons as skinned with every joint at its bind matrix, and the
// joints. STL stores each triangle's three corners on their own (no shared vertices): corners
// at one place are welded into one node (body/mesh_weld.h), as the edge loops need, within
// kStlWeldFraction of the mesh's bounding-box diagonal (a fraction: a body in millimetres welds
// as the same body in metres).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "body/mesh.h"
#include "io/mesh/skinned_mesh.h"

namespace mannequin {

// The body mesh files LoadMeshFile reads, as a --mesh flag's help lists them.
inline constexpr std::string_view kBodyMeshExtensions =
    ".obj, .ply, .glb, .gltf, .stl, .off, .3mf, .fbx, .dae, .zae";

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

// True for the scene formats LoadMeshFile reads through Assimp (.fbx, .dae, .zae): nodes a
// --part selects, a skin, declared units and axes.
bool IsAssimpMeshFile(const std::string& path);
// True for the plain surfaces read through Assimp (.stl, .off, .3mf): no nodes to select, no
// skin, nothing stated about units or axes, which are inferred as for OBJ. 3MF does state a
// unit (millimetres unless its <model unit> says otherwise) and +Z up, but Assimp 5.2 passes
// neither on; the inference from the body's height finds the same unit for any adult.
bool IsAssimpSurfaceFile(const std::string& path);

// STL corners closer than this fraction of the bounding-box diagonal are one node. A writer
// prints a shared corner from the same float each time (a distance of 0); 1e-6 of a 1.8 m body
// is 2 um, far below any scanner's node spacing, and above float rounding of a body in mm
// placed metres from the scanner's origin (2.4e-4 mm at 2500 mm).
inline constexpr double kStlWeldFraction = 1e-6;

Mesh LoadMeshFile(const std::string& path, const MeshLoadOptions& options = {});
LoadedMesh LoadMeshFileWithNotes(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace mannequin
