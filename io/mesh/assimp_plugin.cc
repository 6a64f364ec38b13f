#include "io/mesh/assimp_plugin.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> CandidatePaths() {
  std::vector<std::string> paths;
  if (const char* override_path = std::getenv("MANNEQUIN_ASSIMP_PLUGIN"))
    paths.push_back(override_path);
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back(
        (executable.parent_path() / ".." / "lib" / "mannequin" / MANNEQUIN_ASSIMP_PLUGIN_FILE_NAME)
            .lexically_normal()
            .string());
  }
  paths.push_back(MANNEQUIN_ASSIMP_PLUGIN_BUILD_PATH);
  paths.push_back(MANNEQUIN_ASSIMP_PLUGIN_INSTALL_PATH);
  return paths;
}

const AssimpPlugin* Load(std::string& tried) {
  for (const std::string& path : CandidatePaths()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += "\n  " + path + " (no such file)";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + path + " (" + dlerror() + ")";
      continue;
    }
    using Entry = const AssimpPlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "mannequin_assimp_plugin"));
    const AssimpPlugin* plugin = entry != nullptr ? entry() : nullptr;
    if (plugin == nullptr || plugin->version != kAssimpPluginVersion || plugin->read == nullptr) {
      tried += "\n  " + path + " (not a mannequin Assimp plugin of version " +
               std::to_string(kAssimpPluginVersion) + ")";
      dlclose(handle);
      continue;
    }
    return plugin;  // stays loaded for the life of the process
  }
  return nullptr;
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
