// libFuzzer target: the glTF reader (tinygltf, GLB and JSON) and the Assimp plugin path (FBX,
// Collada), then welding and part splitting, must throw mannequin::Error on bad input and never
// crash, hang or read out of bounds. The first byte picks the format.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "body/mesh_weld.h"
#include "core/error.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/gltf_reader.h"

// Debian's libassimp 5.2 leaks, and within seconds SEGVs, inside its own Collada/FBX importers
// on malformed scenes (every frame of the reports is in libassimp.so). Until the Assimp import
// runs in a child process (open work), CI fuzzes our glTF reader and the welding; set
// MANNEQUIN_FUZZ_ASSIMP=1 to fuzz the Assimp path too.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const bool with_assimp = std::getenv("MANNEQUIN_FUZZ_ASSIMP") != nullptr;
  if (!with_assimp && data[0] % 4 >= 2) return 0;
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
