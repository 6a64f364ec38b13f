// Joint maps selected by name (`--map plugin-gait`, `--map cmu`, `--map opensim`) as well as
// by path. The shipped maps live in data/maps/ of the source tree and are installed to
// share/mannequin/maps; the CLI searches beside its own binary first (an installed package),
// then the source tree it was built from.
#pragma once

#include <string>
#include <vector>

#include "io/mocap/auto_map.h"
#include "retarget/mocap_control_points.h"
#include "retarget/mocap_recording.h"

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
// directory holding it, even when the working folder holds a folder of that name. Throws
// Error naming the flag, the directories searched and the names known when it is neither.
std::string ResolveMapPath(const std::string& name_or_path,
                           const std::vector<std::string>& search_dirs,
                           const std::string& flag = "--map");

// The joint map a `--map` value selects for `recording`, the one rule of every command:
// "auto" recognises a humanoid BVH skeleton (io/mocap/auto_map.h; its unit guess is appended
// to `warnings`), anything else is a map file or name as ResolveMapPath finds it.
MocapJointMap JointMapFor(const std::string& map_value, const MocapRecording& recording,
                          const std::vector<std::string>& search_dirs,
                          std::vector<std::string>* warnings = nullptr);

}  // namespace mannequin
