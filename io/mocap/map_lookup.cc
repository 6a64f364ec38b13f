#include "io/mocap/map_lookup.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/error.h"
#include "io/mocap/auto_map.h"
#include "io/mocap/joint_map.h"

namespace mannequin {

namespace fs = std::filesystem;

const std::vector<NamedMap>& NamedMaps() {
  static const std::vector<NamedMap> maps = {
      {"plugin-gait", "vicon_plugin_gait.yaml", "Vicon Plug-in Gait model outputs (C3D)"},
      {"cmu", "cmu_bvh.yaml", "CMU motion-capture skeleton (BVH)"},
      {"opensim", "opensim_trc.yaml", "OpenSim gait markers (TRC)"},
      {"plugin-gait-markers", "plugin_gait_markers.yaml",
       "Plug-in Gait markers alone, joint centres computed (C3D or TRC)"},
  };
  return maps;
}

std::string NamedMapList() {
  std::string out;
  for (const NamedMap& map : NamedMaps()) out += (out.empty() ? "" : ", ") + std::string(map.name);
  return out;
}

namespace {

// A bare name's shipped map: the named table first, then any map file stem ('-' standing for
// '_'), in the first search directory holding it.
std::optional<std::string> ShippedMap(const std::string& name,
                                      const std::vector<std::string>& search_dirs) {
  std::vector<std::string> files;
  for (const NamedMap& map : NamedMaps()) {
    if (name == map.name) files.emplace_back(map.file);
  }
  std::string stem = name;
  std::replace(stem.begin(), stem.end(), '-', '_');
  const bool looks_like_name =
      !stem.empty() && stem.find('/') == std::string::npos && fs::path(stem).extension().empty();
  if (looks_like_name) files.push_back(stem + ".yaml");
  std::error_code ec;
  for (const std::string& dir : search_dirs) {
    for (const std::string& file : files) {
      const fs::path candidate = fs::path(dir) / file;
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
  }
  return std::nullopt;
}

}  // namespace

std::string ResolveMapPath(const std::string& name_or_path,
                           const std::vector<std::string>& search_dirs, const std::string& flag) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const std::optional<std::string> shipped = ShippedMap(name_or_path, search_dirs);
  if (shipped) return *shipped;
  if (fs::is_directory(name_or_path, ec)) {
    // Worded as the CLI's file checks are: "--map: 'DIR' is a directory, ...".
    const std::string what = "'" + name_or_path +
                             "' is a directory, expected a joint map file or a map name (" +
                             NamedMapList() + ")";
    throw Error(ErrorLocation{"", 0, flag}, what);
  }
  std::string searched;
  for (const std::string& dir : search_dirs) searched += (searched.empty() ? "" : ", ") + dir;
  throw Error(ErrorLocation{name_or_path, 0, flag},
              "is neither a joint map file nor a map name (" + NamedMapList() + "; searched " +
                  (searched.empty() ? std::string("nowhere") : searched) + ")");
}

MocapJointMap JointMapFor(const std::string& map_value, const MocapRecording& recording,
                          const std::vector<std::string>& search_dirs,
                          std::vector<std::string>* warnings) {
  if (map_value == kAutoMapName) return AutoJointMap(recording, warnings);
  return ReadJointMap(ResolveMapPath(map_value, search_dirs));
}

}  // namespace mannequin
