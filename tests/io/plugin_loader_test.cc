#include "io/plugin_loader.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace mannequin {
namespace {

struct Table {
  int version = 0;
};

bool AcceptAny(const Table&) { return true; }

TEST(PluginLoader, ListsEveryPathItTriedAndWhy) {
  unsetenv("MANNEQUIN_TEST_PLUGIN");
  // A real library without the entry point: dlopen succeeds, the table is missing.
  const PluginLocation location{"MANNEQUIN_TEST_PLUGIN", "no_such_plugin.so",
                                "/lib/x86_64-linux-gnu/libm.so.6", "/nonexistent/installed.so"};
  const std::vector<std::string> paths = PluginCandidatePaths(location);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_NE(paths[0].find("lib/mannequin/no_such_plugin.so"), std::string::npos);
  std::string tried;
  const Table* table =
      LoadPlugin<Table>(location, "mannequin_test_plugin", &AcceptAny, "a test plugin", tried);
  EXPECT_EQ(table, nullptr);
  EXPECT_NE(tried.find("no_such_plugin.so (no such file)"), std::string::npos) << tried;
  EXPECT_NE(tried.find("libm.so.6 (not a test plugin)"), std::string::npos) << tried;
  EXPECT_NE(tried.find("/nonexistent/installed.so (no such file)"), std::string::npos) << tried;
}

TEST(PluginLoader, TheVariableIsTheOnlyPathTriedWhenSet) {
  setenv("MANNEQUIN_TEST_PLUGIN_SET", "/nonexistent/override.so", 1);
  const PluginLocation location{"MANNEQUIN_TEST_PLUGIN_SET", "p.so",
                                "/lib/x86_64-linux-gnu/libm.so.6", "/i/p.so"};
  EXPECT_EQ(PluginCandidatePaths(location), std::vector<std::string>{"/nonexistent/override.so"});
  std::string tried;
  EXPECT_EQ(
      LoadPlugin<Table>(location, "mannequin_test_plugin", &AcceptAny, "a test plugin", tried),
      nullptr);
  EXPECT_EQ(tried, "\n  /nonexistent/override.so (no such file)");
  setenv("MANNEQUIN_TEST_PLUGIN_SET", "", 1);  // set but empty: as if unset
  EXPECT_EQ(PluginCandidatePaths(location).size(), 3u);
  unsetenv("MANNEQUIN_TEST_PLUGIN_SET");
}

TEST(PluginLoader, WithoutTheVariableStartsBesideTheExecutable) {
  unsetenv("MANNEQUIN_TEST_PLUGIN_UNSET");
  const PluginLocation location{"MANNEQUIN_TEST_PLUGIN_UNSET", "p.so", "/b/p.so", "/i/p.so"};
  const std::vector<std::string> paths = PluginCandidatePaths(location);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[1], "/b/p.so");
  EXPECT_EQ(paths[2], "/i/p.so");
}

}  // namespace
}  // namespace mannequin
