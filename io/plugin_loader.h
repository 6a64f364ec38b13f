// Loading a plugin (a shared library with one C entry point returning its table) on first use,
// for the parts whose libraries are too heavy to link into every process (video through
// OpenCV videoio: io/render/video_plugin.h; FBX/Collada through Assimp: io/mesh/assimp_plugin.h).
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"

namespace mannequin {

// Where a plugin may be, tried in this order.
struct PluginLocation {
  std::string environment_variable;  // a path set here is the only one tried (a user naming a
                                     // plugin gets that one or an error, never another
                                     // silently), e.g. MANNEQUIN_VIDEO_PLUGIN
  std::string file_name;             // looked for in <executable>/../lib/mannequin/ (an
                                     // installed CLI, even in a moved prefix)
  std::string build_path;            // this build tree (tests, `make demo`)
  std::string install_path;          // programs using the installed package
};

// The candidate paths of `location` in the order they are tried.
std::vector<std::string> PluginCandidatePaths(const PluginLocation& location);

// dlopens (RTLD_NOW: a missing library fails here, not in the middle of a write) each
// candidate in turn, calls its `entry_symbol` and returns the first table that `accept`s; the
// library stays loaded for the life of the process. nullptr when none does, with `tried`
// listing every path and why it was passed over (`wanted` says what a table must be, e.g.
// "a mannequin video plugin of version 1").
const void* LoadPlugin(const PluginLocation& location, const char* entry_symbol,
                       const std::function<bool(const void*)>& accept, const std::string& wanted,
                       std::string& tried);

// The typed form: `Plugin` is the table the entry point returns.
template <typename Plugin>
const Plugin* LoadPlugin(const PluginLocation& location, const char* entry_symbol,
                         bool (*accept)(const Plugin&), const std::string& wanted,
                         std::string& tried) {
  return static_cast<const Plugin*>(LoadPlugin(
      location, entry_symbol,
      [accept](const void* table) { return accept(*static_cast<const Plugin*>(table)); }, wanted,
      tried));
}

// The plugin `load` finds (nullptr: none, `tried` saying where it looked), loaded once per
// process and Plugin type. When there is none, this and every later call throw
// Error{field}: "cannot load the <what>; looked at:<tried>" and `hint` on its own line.
template <typename Plugin>
const Plugin& LoadPluginOnce(const Plugin* (*load)(std::string& tried), const std::string& field,
                             const std::string& what, const std::string& hint) {
  static std::once_flag once;
  static const Plugin* plugin = nullptr;
  static std::string tried;
  std::call_once(once, [load] { plugin = load(tried); });
  if (plugin == nullptr) {
    throw Error(ErrorLocation{"", 0, field},
                "cannot load the " + what + "; looked at:" + tried + "\n" + hint);
  }
  return *plugin;
}

}  // namespace mannequin
