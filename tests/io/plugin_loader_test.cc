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
  setenv("MANNEQUIN_TEST_PLUGIN", "/nonexistent/override.so", 1);
  // A real library without the entry point: dlopen succeeds, the table is missing.
  const PluginLocation location{"MANNEQUIN_TEST_PLUGIN", "no_such_plugin.so",
                                "/lib/x86_64-linux-gnu/libm.so.6", "/nonexistent/installed.so"};
  const std::vector<std::string> paths = PluginCandidatePaths(location);
  ASSERT_EQ(paths.size(), 4u);
  EXPECT_EQ(paths[0], "/nonexistent/override.so");  // the environment comes first
  EXPECT_NE(paths[1].find("lib/mannequin/no_such_plugin.so"), std::string::npos);
  std::string tried;
  const Table* table =
      LoadPlugin<Table>(location, "mannequin_test_plugin", &AcceptAny, "a test plugin", tried);
  EXPECT_EQ(table, nullptr);
  EXPECT_NE(tried.find("/nonexistent/override.so (no such file)"), std::string::npos) << tried;
  EXPECT_NE(tried.find("libm.so.6 (not a test plugin)"), std::string::npos) << tried;
  EXPECT_NE(tried.find("/nonexistent/installed.so (no such file)"), std::string::npos) << tried;
  unsetenv("MANNEQUIN_TEST_PLUGIN");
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
