// The control- and data-file part of the malformed corpus (fixtures/malformed/): every
// file is rejected with an Error naming the file, a line and a field. (The mesh formats are
// walked through the CLI in tests/app/centroids_test.cc.)
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "io/legacy/control_file.h"
#include "io/legacy/data_file.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

template <typename Read>
void ExpectEveryFileRejected(const std::string& format, const Read& read) {
  const fs::path dir = testing::FixturePath("malformed/" + format);
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(dir)) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  EXPECT_GE(paths.size(), 5u);
  for (const fs::path& path : paths) {
    SCOPED_TRACE(path.string());
    try {
      read(path.string());
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, path.string());
      EXPECT_GT(e.where().line, 0) << e.what();
      EXPECT_FALSE(e.where().field.empty()) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST(MalformedCorpus, ControlFilesAreRejectedWithLineAndField) {
  ExpectEveryFileRejected("control", [](const std::string& p) { ReadControlFile(p); });
}

TEST(MalformedCorpus, DataFilesAreRejectedWithLineAndField) {
  ExpectEveryFileRejected("data", [](const std::string& p) { ReadDataFile(p, 24); });
}

}  // namespace
}  // namespace mannequin
