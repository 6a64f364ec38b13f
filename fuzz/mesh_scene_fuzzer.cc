// libFuzzer target: the glTF reader (tinygltf, GLB and JSON) and the Assimp plugin path (FBX,
// Collada), then welding and part splitting, must throw mannequin::Error on bad input and never
// crash, hang or read out of bounds. The first byte picks the format.
#include <cstddef>
#include <cstdint>
#include <string>

#include "body/mesh_weld.h"
#include "core/error.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/gltf_reader.h"

// Debian's libassimp 5.2 leaks inside its importers on some malformed scenes (every frame of
// the leak reports is in libassimp.so); that is not ours to fix, and the CLI reads one scene per
// process. Crashes and our own errors are still found; leak checking is off for this target.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    mannequin::LoadedMesh m;
    switch (data[0] % 4) {
      case 0:
        m = mannequin::ParseGltfMesh("fuzz.glb", bytes, true);
        break;
      case 1:
        m = mannequin::ParseGltfMesh("fuzz.gltf", bytes, false);
        break;
      case 2:
        m = mannequin::ParseAssimpMesh("fuzz.dae", bytes);
        break;
      default:
        m = mannequin::ParseAssimpMesh("fuzz.fbx", bytes);
        break;
    }
    const auto welded = mannequin::WeldCoincidentNodes(m.mesh, 1e-5);
    (void)mannequin::SplitConnectedParts(welded.mesh);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
