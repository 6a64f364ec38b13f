#include "io/render/video_plugin.h"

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
  if (const char* override_path = std::getenv("MANNEQUIN_VIDEO_PLUGIN"))
    paths.push_back(override_path);
  // An installed CLI, wherever its prefix was moved to: <prefix>/bin/mannequin.
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back(
        (executable.parent_path() / ".." / "lib" / "mannequin" / MANNEQUIN_VIDEO_PLUGIN_FILE_NAME)
            .lexically_normal()
            .string());
  }
  paths.push_back(MANNEQUIN_VIDEO_PLUGIN_BUILD_PATH);    // tests, `make demo`: the build tree
  paths.push_back(MANNEQUIN_VIDEO_PLUGIN_INSTALL_PATH);  // programs using the installed package
  return paths;
}

const VideoPlugin* Load(std::string& tried) {
  for (const std::string& path : CandidatePaths()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += "\n  " + path + " (no such file)";
      continue;
    }
    // RTLD_NOW: a missing library fails here, not in the middle of a video.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + path + " (" + dlerror() + ")";
      continue;
    }
    using Entry = const VideoPlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "mannequin_video_plugin"));
    const VideoPlugin* plugin = entry != nullptr ? entry() : nullptr;
    if (plugin == nullptr || plugin->version != kVideoPluginVersion || plugin->open == nullptr) {
      tried += "\n  " + path + " (not a mannequin video plugin of version " +
               std::to_string(kVideoPluginVersion) + ")";
      dlclose(handle);
      continue;
    }
    return plugin;  // stays loaded for the life of the process
  }
  return nullptr;
}

}  // namespace

const VideoPlugin& LoadVideoPlugin() {
  static std::once_flag once;
  static const VideoPlugin* plugin = nullptr;
  static std::string tried;
  std::call_once(once, [] { plugin = Load(tried); });
  if (plugin == nullptr) {
    throw Error(ErrorLocation{"", 0, "video"},
                "cannot load the video plugin (OpenCV videoio); looked at:" + tried +
                    "\nset MANNEQUIN_VIDEO_PLUGIN to its path, or write a contact sheet instead");
  }
  return *plugin;
}

}  // namespace mannequin
