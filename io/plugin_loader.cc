#include "io/plugin_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace mannequin {

namespace fs = std::filesystem;

std::vector<std::string> PluginCandidatePaths(const PluginLocation& location) {
  std::vector<std::string> paths;
  const char* override_path = std::getenv(location.environment_variable.c_str());
  if (override_path != nullptr && *override_path != '\0') return {override_path};
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back((executable.parent_path() / ".." / "lib" / "mannequin" / location.file_name)
                        .lexically_normal()
                        .string());
  }
  paths.push_back(location.build_path);
  paths.push_back(location.install_path);
  return paths;
}

const void* LoadPlugin(const PluginLocation& location, const char* entry_symbol,
                       const std::function<bool(const void*)>& accept, const std::string& wanted,
                       std::string& tried) {
  for (const std::string& path : PluginCandidatePaths(location)) {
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
    using Entry = const void* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, entry_symbol));
    const void* table = entry != nullptr ? entry() : nullptr;
    if (table == nullptr || !accept(table)) {
      tried += "\n  " + path + " (not " + wanted + ")";
      dlclose(handle);
      continue;
    }
    return table;  // stays loaded for the life of the process
  }
  return nullptr;
}

}  // namespace mannequin
