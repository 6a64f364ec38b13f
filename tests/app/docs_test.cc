// The documentation runs: the README's example commands and the full batch manifest example of
// docs/batch_manifest.md are executed as written (outputs redirected to a temporary folder),
// and the README's command table uses the words of `mannequin <command> --help`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunCli;

std::string ReadSource(const std::string& relative) {
  std::ifstream in(std::string(MANNEQUIN_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The fenced blocks of `language` that follow `marker` in `text` (up to the next heading).
std::vector<std::string> BlocksAfter(const std::string& text, const std::string& marker,
                                     const std::string& language) {
  std::vector<std::string> blocks;
  const auto start = text.find(marker);
  if (start == std::string::npos) return blocks;
  const auto end = text.find("\n## ", start + marker.size());
  const std::string section = text.substr(start, end == std::string::npos ? end : end - start);
  const std::regex fence("```" + language + "\n([\\s\\S]*?)```");
  for (std::sregex_iterator it(section.begin(), section.end(), fence), last; it != last; ++it)
    blocks.push_back((*it)[1]);
  return blocks;
}

// Joins backslash-continued lines and splits a command line at spaces (the examples use no
// quoting); "out/" becomes `out_dir`/.
std::vector<std::vector<std::string>> Commands(const std::string& block,
                                               const std::string& out_dir) {
  std::vector<std::vector<std::string>> commands;
  std::string joined = std::regex_replace(block, std::regex("\\\\\n\\s*"), " ");
  std::istringstream lines(joined);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("mannequin ", 0) != 0) continue;
    std::istringstream words(line);
    std::vector<std::string> args;
    for (std::string w; words >> w;) {
      if (w.rfind("out/", 0) == 0) w = out_dir + "/" + w.substr(4);
      args.push_back(w);
    }
    args.erase(args.begin());  // "mannequin"
    commands.push_back(args);
  }
  return commands;
}

TEST(Readme, ExamplesRunAsWritten) {
  const std::string readme = ReadSource("README.md");
  const auto blocks = BlocksAfter(readme, "## Quick start", "sh");
  ASSERT_FALSE(blocks.empty()) << "README.md has no Quick start commands";
  const std::string out = testing::TempDir("readme");
  int run = 0;
  for (const std::string& block : blocks) {
    for (const auto& args : Commands(block, out)) {
      const auto shared = std::find_if(args.begin(), args.end(), [](const std::string& a) {
        return a.find("../shared/data") != std::string::npos;
      });
      if (shared != args.end() && !fs::exists(*shared) && !testing::SharedDataRequired())
        continue;  // a user's clone without ../shared/data
      const testing::CliResult r = RunCli(args);
      EXPECT_EQ(r.exit_code, 0) << "mannequin " << ::testing::PrintToString(args) << "\n" << r.err;
      ++run;
    }
  }
  EXPECT_GE(run, 5);
}

TEST(Readme, CommandTableUsesTheWordsOfHelp) {
  const std::string readme = ReadSource("README.md");
  // Rows "| `command ...` | what it does |".
  const std::regex row(R"(\n\| `([a-z-]+)[^`]*` \| ([^|\n]+) \|)");
  int rows = 0;
  for (std::sregex_iterator it(readme.begin(), readme.end(), row), last; it != last; ++it) {
    const std::string command = (*it)[1];
    std::string words = (*it)[2];
    words = std::regex_replace(words, std::regex("\\s+$"), "");
    const testing::CliResult help = RunCli({command, "--help"});
    ASSERT_EQ(help.exit_code, 0) << command;
    // --help wraps nothing in the description line; compare with collapsed whitespace.
    const std::string flat = std::regex_replace(help.out, std::regex("\\s+"), " ");
    EXPECT_THAT(flat, HasSubstr(std::regex_replace(words, std::regex("\\\\\\|"), "|")))
        << "README's words for `" << command << "` differ from its --help";
    ++rows;
  }
  EXPECT_GE(rows, 12);
}

TEST(BatchManifestDoc, FullExampleRuns) {
  const auto blocks =
      BlocksAfter(ReadSource("docs/batch_manifest.md"), "## A full example", "yaml");
  ASSERT_FALSE(blocks.empty());
  // The example lives in the repository root: give it the same neighbours in a temporary one.
  const fs::path root = testing::TempDir("manifest_doc");
  for (const char* folder : {"fixtures", "data"})
    fs::create_directory_symlink(fs::path(MANNEQUIN_SOURCE_DIR) / folder, root / folder);
  const fs::path manifest = root / "walk_batch.yaml";
  std::ofstream(manifest) << blocks[0];
  const testing::CliResult r = RunCli({"batch", manifest.string(), "-j", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(root / "out/walk_batch/summary.json"));
  EXPECT_TRUE(fs::exists(root / "out/walk_batch/fixture/walk/animation/mannequin.glb"));
  EXPECT_TRUE(fs::exists(root / "out/walk_batch/fixture/walk/motion.dat.meta"));
}

}  // namespace
}  // namespace mannequin
