// `--map NAME`: shipped names and file stems resolve to the first search folder that holds
// them; an existing path is used as it is; anything else names the flag and the known names.
#include "io/mocap/map_lookup.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(MapLookup, NamesResolveInSearchOrderAndPathsStayPaths) {
  const fs::path root = testing::TempDir("map_lookup");
  fs::create_directories(root / "installed");
  fs::create_directories(root / "source");
  std::ofstream(root / "installed" / "cmu_bvh.yaml") << "format: bvh\n";
  std::ofstream(root / "source" / "cmu_bvh.yaml") << "format: bvh\n";
  std::ofstream(root / "source" / "opensim_trc.yaml") << "format: trc\n";
  const std::vector<std::string> dirs = {(root / "installed").string(), (root / "source").string()};
  EXPECT_EQ(ResolveMapPath("cmu", dirs), (root / "installed" / "cmu_bvh.yaml").string());
  EXPECT_EQ(ResolveMapPath("opensim", dirs), (root / "source" / "opensim_trc.yaml").string());
  EXPECT_EQ(ResolveMapPath("cmu-bvh", dirs), (root / "installed" / "cmu_bvh.yaml").string());
  const std::string path = (root / "source" / "opensim_trc.yaml").string();
  EXPECT_EQ(ResolveMapPath(path, {}), path);
  try {
    ResolveMapPath("plugin-gait", dirs);  // not in these folders
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--map"));
    EXPECT_THAT(e.what(), HasSubstr("plugin-gait, cmu, opensim, plugin-gait-markers"));
    EXPECT_THAT(e.what(), HasSubstr((root / "installed").string()));
  }
  EXPECT_THROW(ResolveMapPath("no/such/map.yaml", dirs), Error);
}

// A bare name is the shipped map even when the working folder holds a folder of that name;
// a folder that is no map name is still refused as a directory.
TEST(MapLookup, BareNameBesideAFolderOfThatNameIsTheShippedMap) {
  const fs::path root = testing::TempDir("map_lookup_folder");
  fs::create_directories(root / "work" / "cmu");
  fs::create_directories(root / "work" / "mymaps");
  fs::create_directories(root / "maps");
  std::ofstream(root / "maps" / "cmu_bvh.yaml") << "format: bvh\n";
  const std::vector<std::string> dirs = {(root / "maps").string()};
  const fs::path previous = fs::current_path();
  fs::current_path(root / "work");
  EXPECT_EQ(ResolveMapPath("cmu", dirs), (root / "maps" / "cmu_bvh.yaml").string());
  try {
    ResolveMapPath("mymaps", dirs);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a directory"));
  }
  fs::current_path(previous);
}

TEST(MapLookup, EveryShippedNameIsInDataMaps) {
  // A path, not `std::string(...) + "..."`: the string moved out of that sum's temporary made
  // GCC 12 warn falsely (-Warray-bounds, a memcpy past the short-string buffer) where the
  // tests' precompiled header changes the inlining, in CI's build only.
  const fs::path maps = fs::path(MANNEQUIN_SOURCE_DIR) / "data" / "maps";
  const std::vector<std::string> dirs = {maps.string()};
  for (const NamedMap& map : NamedMaps()) {
    EXPECT_EQ(fs::path(ResolveMapPath(map.name, dirs)).filename(), map.file) << map.name;
  }
}

}  // namespace
}  // namespace mannequin
