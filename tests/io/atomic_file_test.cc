#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteFileAtomically, ReplacesTheTargetAndLeavesNothingElse) {
  const fs::path dir = testing::TempDir("atomic_replace");
  const fs::path target = dir / "out.txt";
  WriteStringAtomically(target.string(), "first");
  WriteStringAtomically(target.string(), "second, longer");
  EXPECT_EQ(Slurp(target), "second, longer");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::owner_read, fs::perms::owner_read);
}

TEST(WriteFileAtomically, CreatesMissingFolders) {
  const fs::path dir = testing::TempDir("atomic_folders");
  WriteStringAtomically((dir / "a" / "b" / "c.txt").string(), "x");
  EXPECT_EQ(Slurp(dir / "a" / "b" / "c.txt"), "x");
}

TEST(WriteFileAtomically, AThrowingWriterKeepsThePreviousOutput) {
  const fs::path dir = testing::TempDir("atomic_throw");
  const fs::path target = dir / "out.txt";
  WriteStringAtomically(target.string(), "previous");
  EXPECT_THROW(WriteFileAtomically(target.string(),
                                   [](std::ostream& out) {
                                     out << std::string(5 << 20, 'x');  // past one buffer
                                     throw std::runtime_error("writer failed halfway");
                                   }),
               std::runtime_error);
  EXPECT_EQ(Slurp(target), "previous");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomically, UnwritableFolderIsAnErrorNamingThePath) {
  const fs::path dir = testing::TempDir("atomic_unwritable");
  std::ofstream(dir / "file") << "a plain file, not a folder";
  try {
    WriteStringAtomically((dir / "file" / "out.txt").string(), "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out.txt"), std::string::npos) << e.what();
  }
}

// SPEC 8: a process killed during a large write leaves the previous output intact and no
// partial file. The child writes ~1 GB slowly; the parent kills it once writing has started.
TEST(WriteFileAtomically, KillDuringALargeWriteKeepsThePreviousOutput) {
  const fs::path dir = testing::TempDir("atomic_kill");
  const fs::path target = dir / "animation.obj";
  WriteStringAtomically(target.string(), "previous output\n");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    WriteFileAtomically(target.string(), [&](std::ostream& out) {
      const std::string chunk(1 << 20, 'v');
      for (int i = 0; i < 1000; ++i) {
        out << chunk;
        if (i == 3) {
          out.flush();
          const char byte = 1;
          (void)!::write(ready[1], &byte, 1);
        }
        ::usleep(2000);
      }
    });
    ::_exit(0);
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);  // the child is mid-write now
  ::close(ready[0]);
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(Slurp(target), "previous output\n");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"animation.obj"});  // no partial file
}

}  // namespace
}  // namespace mannequin
