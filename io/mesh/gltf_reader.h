// glTF 2.0 (.gltf, .glb) meshes in, through tinygltf.
//
// Every triangle primitive (modes TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) of every mesh node
// of the default scene is read into one Mesh; points and lines are skipped with a note.
// A node without a skin is placed by its world transform (TRS or matrix, parents first). A
// skinned node is read in its bind pose: glTF 2.0 (3.7.3) skins a vertex by
// sum_i w_i * world_from_joint_i * IBM_i; with every joint at its bind matrix
// (world_from_joint_i = inverse(IBM_i)) that is the stored position itself, whatever pose the
// node transforms hold, so positions are taken as stored and the skeleton is read from the
// inverse bind matrices of the first skin used. The format declares metres, +Y up and +Z front
// (3.4); the skeleton, where there is one, is checked against that by the caller.
#pragma once

#include <string>

#include "io/mesh/load_mesh.h"

namespace mannequin {

// `part`: only the nodes of that name (or whose mesh has it), e.g. a character's skin among its
// clothes and props; "" reads every node. A name that matches none is an Error listing them.
LoadedMesh ReadGltfMesh(const std::string& path, const std::string& part = "");
// `name` stands for the path in messages; `binary` selects GLB over JSON text. External
// buffers (uri) are resolved relative to `base_dir`.
LoadedMesh ParseGltfMesh(const std::string& name, const std::string& bytes, bool binary,
                         const std::string& base_dir = "", const std::string& part = "");

}  // namespace mannequin
