#include "io/mesh/assimp_plugin.h"

#include <filesystem>
#include <mutex>

#include "core/error.h"
#include "io/plugin_loader.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

const AssimpPlugin* Load(std::string& tried) {
  const PluginLocation location{"MANNEQUIN_ASSIMP_PLUGIN", MANNEQUIN_ASSIMP_PLUGIN_FILE_NAME,
                                MANNEQUIN_ASSIMP_PLUGIN_BUILD_PATH,
                                MANNEQUIN_ASSIMP_PLUGIN_INSTALL_PATH};
  const auto accept = [](const AssimpPlugin& plugin) {
    return plugin.version == kAssimpPluginVersion && plugin.read != nullptr;
  };
  return LoadPlugin<AssimpPlugin>(
      location, "mannequin_assimp_plugin", +accept,
      "a mannequin Assimp plugin of version " + std::to_string(kAssimpPluginVersion), tried);
}

LoadedMesh Read(const std::string& path, const std::string* bytes) {
  const AssimpPlugin& plugin = LoadAssimpPlugin();
  LoadedMesh out;
  std::string error;
  if (!plugin.read(path, bytes, &out, &error)) {
    throw Error(ErrorLocation{path, 0, ""}, "cannot read with Assimp: " + error);
  }
  out.mesh.NumberNodesSequentially();
  return out;
}

}  // namespace

const AssimpPlugin& LoadAssimpPlugin() {
  static std::once_flag once;
  static const AssimpPlugin* plugin = nullptr;
  static std::string tried;
  std::call_once(once, [] { plugin = Load(tried); });
  if (plugin == nullptr) {
    throw Error(ErrorLocation{"", 0, "FBX/Collada"},
                "cannot load the Assimp plugin; looked at:" + tried +
                    "\nset MANNEQUIN_ASSIMP_PLUGIN to its path, or convert the mesh to glTF/OBJ");
  }
  return *plugin;
}

LoadedMesh ReadAssimpMesh(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw Error(ErrorLocation{path, 0, ""}, "cannot open file for reading");
  }
  return Read(path, nullptr);
}

LoadedMesh ParseAssimpMesh(const std::string& name, const std::string& bytes) {
  return Read(name, &bytes);
}

}  // namespace mannequin
