#include "io/render/draw_plugin.h"

#include <mutex>
#include <string>

#include "core/error.h"
#include "io/plugin_loader.h"

namespace mannequin {
namespace {

const DrawPlugin* Load(std::string& tried) {
  const PluginLocation location{"MANNEQUIN_RENDER_PLUGIN", MANNEQUIN_RENDER_PLUGIN_FILE_NAME,
                                MANNEQUIN_RENDER_PLUGIN_BUILD_PATH,
                                MANNEQUIN_RENDER_PLUGIN_INSTALL_PATH};
  const auto accept = [](const DrawPlugin& plugin) {
    return plugin.version == kDrawPluginVersion && plugin.line != nullptr &&
           plugin.circle != nullptr && plugin.rectangle != nullptr &&
           plugin.tilted_cross != nullptr && plugin.polyline != nullptr && plugin.text != nullptr &&
           plugin.text_width != nullptr;
  };
  return LoadPlugin<DrawPlugin>(
      location, "mannequin_render_plugin", +accept,
      "a mannequin render plugin of version " + std::to_string(kDrawPluginVersion), tried);
}

// LoadPlugin's list of places, one per line, as one line: "a (why); b (why)".
std::string OneLine(const std::string& tried) {
  std::string line;
  std::size_t begin = 0;
  while (begin < tried.size()) {
    std::size_t end = tried.find('\n', begin);
    if (end == std::string::npos) end = tried.size();
    std::string entry = tried.substr(begin, end - begin);
    entry.erase(0, entry.find_first_not_of(' '));
    if (!entry.empty()) line += (line.empty() ? "" : "; ") + entry;
    begin = end + 1;
  }
  return line;
}

}  // namespace

const DrawPlugin& LoadDrawPlugin() {
  static std::once_flag once;
  static const DrawPlugin* plugin = nullptr;
  static std::string tried;
  std::call_once(once, [] { plugin = Load(tried); });
  if (plugin == nullptr) {
    throw Error(ErrorLocation{"", 0, "render"},
                "cannot load the render plugin (OpenCV drawing), looked at: " + OneLine(tried) +
                    "; set MANNEQUIN_RENDER_PLUGIN to its path");
  }
  return *plugin;
}

void DrawRectangle(Image& image, int x, int y, int width, int height, Bgr colour, int thickness) {
  if (width <= 0 || height <= 0) return;
  LoadDrawPlugin().rectangle(image, {x, y}, {x + width - 1, y + height - 1}, colour, thickness);
}

}  // namespace mannequin
