// FBX and Collada (.dae, .zae) scenes, and the STL and OFF surfaces of scanners and CAD tools
// (io/mesh/load_mesh.h), through Assimp, which lives in a plugin (io/mesh/assimp/) loaded on
// the first such read, like the video plugin
// (io/render/video_plugin.h). Why: linking libassimp (10 MB of C++ with many static
// initialisers) costs every start of the CLI ~8 ms of CPU, measured, against ~5 ms for a start
// without it, and a batch starts the CLI once per step; most commands never read FBX.
//
// What is read: every triangle of every mesh of the node tree, placed by its node's world
// transform (Assimp's root holds the file's unit and, for Collada, its up-axis conversion to
// +Y up). A skinned mesh is taken in its bind pose: Assimp stores its vertices in mesh space,
// undeformed, and each bone's offset matrix is bone_from_mesh at bind time, so the joint
// centre is the translation of world_from_mesh * inverse(offset); the node transforms of the
// bones (an animation pose) are not used.
//
// Where it runs: in a child process (fork), the mesh coming back through a pipe. Why: Debian's
// libassimp 5.2 SEGVs and aborts inside its own Collada and FBX importers on some malformed
// files (fuzz_mesh_scene with MANNEQUIN_FUZZ_ASSIMP=1 reports them; a Collada scene nested
// 200,000 <node>s deep overflows its stack, see tests/io/mesh/assimp_reader_test.cc), and a
// library must not take the CLI down with it. A crash in the child becomes an Error naming the
// file and the signal. The child shares the parent's pages until it writes, so the fork adds
// little to an import; commands that never read FBX or Collada do not fork (CliStartup). A hang
// inside libassimp must not hang the CLI either: the parent kills a child that has not answered
// within AssimpReadOptions::time_limit_s and reports the file and the limit.
#pragma once

#include <string>

#include "io/mesh/load_mesh.h"

namespace mannequin {

// The plugin's table; its one exported symbol, mannequin_assimp_plugin(), returns it. Bump the
// version when the layout of this table or of LoadedMesh changes.
inline constexpr int kAssimpPluginVersion = 2;
struct AssimpPlugin {
  int version = kAssimpPluginVersion;
  // Reads the file at `path`, or when `bytes` is non-null those bytes with `path`'s extension
  // as the format hint; with a non-empty `part` only the meshes of the nodes of that name (or
  // the meshes of that name). Coordinates are copied as the file holds them; the caller refuses
  // NaN and infinities naming the file. Fills out->mesh_nodes with the names of every node that
  // holds a mesh, so the caller can name them when `part` matched none (an empty mesh, not false).
  // False with `error` set when Assimp cannot read it. Node numbers are left to the caller.
  bool (*read)(const std::string& path, const std::string* bytes, const std::string& part,
               LoadedMesh* out, std::string* error) = nullptr;
};

// The loaded plugin. Looks, in order, at $MANNEQUIN_ASSIMP_PLUGIN, under
// <executable>/../lib/mannequin/, in this build tree and under the configured install prefix;
// throws Error naming every place it looked when none loads.
const AssimpPlugin& LoadAssimpPlugin();

// kChildProcess: the import runs in a forked child (see above). kInProcess: in this process,
// for the fuzzer, whose coverage and sanitizers see only its own process.
enum class AssimpIsolation { kChildProcess, kInProcess };

struct AssimpReadOptions {
  AssimpIsolation isolation = AssimpIsolation::kChildProcess;  // where the import runs
  double time_limit_s = 120.0;  // child process: killed when it has not answered by then (s)

  void Check() const;  // throws mannequin::Error
};

// `part`: only the meshes of the nodes of that name (or the meshes of that name); empty reads
// every node. A part that matches none is an Error listing the nodes that hold meshes.
LoadedMesh ReadAssimpMesh(const std::string& path, const AssimpReadOptions& options = {},
                          const std::string& part = "");
// For fuzzing and tests: `name`'s extension selects the format.
LoadedMesh ParseAssimpMesh(const std::string& name, const std::string& bytes,
                           const AssimpReadOptions& options = {}, const std::string& part = "");

// The child's answer on the pipe: a LoadedMesh as bytes (host byte order, the two ends are one
// executable) and back. DecodeLoadedMesh throws Error(`name`) on a truncated or inconsistent
// message (counts the bytes cannot hold, node indices out of range).
std::string EncodeLoadedMesh(const LoadedMesh& mesh);
LoadedMesh DecodeLoadedMesh(const std::string& name, const std::string& bytes);

}  // namespace mannequin
