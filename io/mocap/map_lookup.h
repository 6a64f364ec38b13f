// Joint maps selected by name (`--map plugin-gait`, `--map cmu`, `--map opensim`) as well as
// by path. The shipped maps live in data/maps/ of the source tree and are installed to
// share/mannequin/maps; the CLI searches beside its own binary first (an installed package),
// then the source tree it was built from.
#pragma once

#include <string>
#include <vector>

namespace mannequin {

// Names users type for the shipped maps and the file each one selects.
struct NamedMap {
  const char* name;  // e.g. "plugin-gait"
  const char* file;  // e.g. "vicon_plugin_gait.yaml"
  const char* what;  // one line for --help and error messages
};
const std::vector<NamedMap>& NamedMaps();

// "plugin-gait, cmu, opensim": the names, for --help.
std::string NamedMapList();

// `name_or_path` unchanged when it names an existing file; otherwise a name above (or a file
// stem in one of `search_dirs`, with '-' for '_', e.g. "cmu-bvh") resolved to the first
// directory holding it. Throws Error naming the flag, the directories searched and the names
// known when it is neither.
std::string ResolveMapPath(const std::string& name_or_path,
                           const std::vector<std::string>& search_dirs,
                           const std::string& flag = "--map");

}  // namespace mannequin
