// libFuzzer target: the glTF reader (tinygltf, GLB and JSON), the Assimp plugin path (FBX,
// Collada, STL), the decoder of the Assimp child's answer and the STL storage check
// (io/mesh/stl.h), then welding and part splitting, must throw mannequin::Error on bad input
// and never crash, hang or read out of bounds. The first byte picks the format (its value
// mod 6; 5: STL, checked, then imported only with MANNEQUIN_FUZZ_ASSIMP=1).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "body/mesh_weld.h"
#include "core/error.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/gltf_reader.h"
#include "io/mesh/stl.h"

// Debian's libassimp 5.2 leaks, and within seconds SEGVs, inside its own Collada/FBX importers
// on malformed scenes (every frame of the reports is in libassimp.so). The CLI survives that:
// it imports in a child process (io/mesh/assimp_plugin.h). Here the import runs in process
// (kInProcess), because libFuzzer's coverage and the sanitizers see only this process; so CI
// fuzzes our glTF reader, the child's answer decoder and the welding, and
// MANNEQUIN_FUZZ_ASSIMP=1 adds the Assimp path, whose crashes are then libassimp's (they make
// test inputs for the child-process isolation, as in tests/io/mesh/assimp_reader_test.cc).
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const bool with_assimp = std::getenv("MANNEQUIN_FUZZ_ASSIMP") != nullptr;
  const int format = data[0] % 6;
  if (!with_assimp && (format == 2 || format == 3)) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    mannequin::LoadedMesh m;
    switch (format) {
      case 0:
        m = mannequin::ParseGltfMesh("fuzz.glb", bytes, true);
        break;
      case 1:
        m = mannequin::ParseGltfMesh("fuzz.gltf", bytes, false);
        break;
      case 2:
        m = mannequin::ParseAssimpMesh("fuzz.dae", bytes, {mannequin::AssimpIsolation::kInProcess});
        break;
      case 3:
        m = mannequin::ParseAssimpMesh("fuzz.fbx", bytes, {mannequin::AssimpIsolation::kInProcess});
        break;
      case 4:
        m = mannequin::DecodeLoadedMesh("fuzz.wire", bytes);
        break;
      default:
        (void)mannequin::CheckStlStorage("fuzz.stl", bytes, bytes.size());
        if (!with_assimp) return 0;
        m = mannequin::ParseAssimpMesh("fuzz.stl", bytes, {mannequin::AssimpIsolation::kInProcess});
        break;
    }
    const auto welded = mannequin::WeldCoincidentNodes(m.mesh, 1e-5);
    (void)mannequin::SplitConnectedParts(welded.mesh);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
