#include "io/render/video_plugin.h"

#include <mutex>

#include "core/error.h"
#include "io/plugin_loader.h"

namespace mannequin {
namespace {

const VideoPlugin* Load(std::string& tried) {
  const PluginLocation location{"MANNEQUIN_VIDEO_PLUGIN", MANNEQUIN_VIDEO_PLUGIN_FILE_NAME,
                                MANNEQUIN_VIDEO_PLUGIN_BUILD_PATH,
                                MANNEQUIN_VIDEO_PLUGIN_INSTALL_PATH};
  const auto accept = [](const VideoPlugin& plugin) {
    return plugin.version == kVideoPluginVersion && plugin.open != nullptr;
  };
  return LoadPlugin<VideoPlugin>(
      location, "mannequin_video_plugin", +accept,
      "a mannequin video plugin of version " + std::to_string(kVideoPluginVersion), tried);
}

}  // namespace

const VideoPlugin& LoadVideoPlugin() {
  return LoadPluginOnce(&Load, "video", "video plugin (OpenCV videoio)",
                        "set MANNEQUIN_VIDEO_PLUGIN to its path, or write a contact sheet instead");
}

}  // namespace mannequin
