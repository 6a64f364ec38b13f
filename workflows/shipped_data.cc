#include "workflows/shipped_data.h"

#include <filesystem>
#include <system_error>

#include "io/mocap/map_lookup.h"

namespace mannequin {

std::vector<std::string> MapSearchDirs() {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share/mannequin/maps").string());
  dirs.push_back(std::string(MANNEQUIN_SOURCE_DIR) + "/data/maps");
  return dirs;
}

std::string ResolveMap(const std::string& name_or_path) {
  if (name_or_path.empty() || name_or_path == kAutoMapName) return name_or_path;  // JointMapFor
  return ResolveMapPath(name_or_path, MapSearchDirs());
}

}  // namespace mannequin
