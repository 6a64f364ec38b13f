// Shared helpers for the tests: paths to fixtures and ../shared/data, and running the CLI.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace mannequin::testing {

// Absolute path of a file under the project's fixtures/.
std::string FixturePath(const std::string& relative);
// Absolute path of a shipped joint or rig map under the project's data/maps/.
std::string MapPath(const std::string& relative);
// Absolute path of a file under ../shared/data/ (it may not exist on a user's clone).
std::string SharedDataPath(const std::string& relative);
// True when CI demands that real-data tests run (MANNEQUIN_REQUIRE_SHARED_DATA set).
bool SharedDataRequired();
// A fresh empty temporary folder, unique per call.
std::string TempDir(const std::string& tag);

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs the built `mannequin` binary (path from MANNEQUIN_BIN) with `args`.
CliResult RunCli(const std::vector<std::string>& args);

// Expects `f()` to throw mannequin::Error with `needle` in its message.
template <typename F>
void ExpectErrorContaining(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected an Error containing '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace mannequin::testing

// Skips the test (or fails it under CI) when a file of ../shared/data is absent.
#define MANNEQUIN_REQUIRE_SHARED_DATA(path)                                                    \
  do {                                                                                         \
    if (!std::filesystem::exists(path)) {                                                      \
      if (::mannequin::testing::SharedDataRequired()) {                                        \
        FAIL() << "shared data missing (required by MANNEQUIN_REQUIRE_SHARED_DATA): " << path; \
      } else {                                                                                 \
        GTEST_SKIP() << "shared data not found, skipping: " << path;                           \
      }                                                                                        \
    }                                                                                          \
  } while (0)
