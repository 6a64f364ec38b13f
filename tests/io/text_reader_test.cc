#include "io/text_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir("text_reader") + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(MapTextFile, HoldsTheWholeFileWithoutACopy) {
  const std::string text = "first line\r\nsecond\n\nlast without newline";
  const std::string path = WriteFile("a.txt", text);
  const MappedText mapped = MapTextFile(path);
  EXPECT_EQ(mapped.text, text);
  EXPECT_EQ(ReadTextFile(path), text);
  TextReader in = TextReader::FromFile(path);
  ASSERT_TRUE(in.NextLine());
  EXPECT_EQ(in.line(), "first line");  // \r\n ends a line too
  ASSERT_TRUE(in.NextNonBlankLine());
  EXPECT_EQ(in.line(), "second");
  ASSERT_TRUE(in.NextNonBlankLine());
  EXPECT_EQ(in.line(), "last without newline");
  EXPECT_EQ(in.line_number(), 4);
  EXPECT_FALSE(in.NextLine());
}

TEST(MapTextFile, TheTextOutlivesTheReaderItCameFrom) {
  const std::string path = WriteFile("b.txt", "x 1\ny 2\n");
  MappedText kept;
  {
    TextReader in = TextReader::FromFile(path);
    ASSERT_TRUE(in.NextLine());
    kept = MapTextFile(path);
  }
  EXPECT_EQ(kept.text, "x 1\ny 2\n");
  // A reader moved away keeps its lines valid (the text is owned, not copied into the object).
  TextReader a = TextReader::FromString("s", "ab");  // short: would sit inside a std::string
  TextReader b = std::move(a);
  ASSERT_TRUE(b.NextLine());
  EXPECT_EQ(b.line(), "ab");
}

// Files of a huge page (2 MB) or more are read into huge pages instead of mapped: the same
// bytes, for a file that ends a page past its first huge page.
TEST(MapTextFile, LargeFilesHoldTheSameBytes) {
  constexpr std::size_t kSize = (std::size_t{2} << 20) + 4097;
  std::string text(kSize, ' ');
  for (std::size_t i = 0; i < kSize; i += 61) text[i] = static_cast<char>('a' + i % 26);
  text.back() = '\n';
  const std::string path = WriteFile("large.txt", text);
  const MappedText mapped = MapTextFile(path);
  ASSERT_EQ(mapped.text.size(), kSize);
  EXPECT_TRUE(mapped.text == text);
  TextReader in = TextReader::FromFile(path);
  ASSERT_TRUE(in.NextLine());
  EXPECT_EQ(in.line(), std::string_view(text).substr(0, kSize - 1));
}

TEST(MapTextFile, AnEmptyFileIsEmptyText) {
  EXPECT_TRUE(MapTextFile(WriteFile("empty.txt", "")).text.empty());
  TextReader in = TextReader::FromFile(WriteFile("empty2.txt", ""));
  EXPECT_FALSE(in.NextLine());
}

TEST(MapTextFile, ErrorsNameThePath) {
  const std::string missing = testing::TempDir("text_reader") + "/missing.txt";
  try {
    MapTextFile(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string dir = testing::TempDir("text_reader");
  try {
    TextReader::FromFile(dir);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
}

// A file too big to copy is refused by its size before any of it is read, naming it; one
// larger than kMapWithoutCopyBytes is mapped whole, without a copy (a sparse file: no disk).
TEST(ReadTextFile, RefusesAFileLargerThanMemoryNamingIt) {
  const std::string path = testing::TempDir("text_reader") + "/huge.obj";
  std::ofstream(path, std::ios::binary) << "v 0 0 0\n";
  const std::uint64_t memory = std::uint64_t(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGESIZE);
  std::filesystem::resize_file(path, memory + (std::uint64_t{1} << 30));
  try {
    ReadTextFile(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("larger than this machine's memory"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(MapTextFile, MapsAFileTooBigToCopyWithoutReadingIt) {
  const std::string path = testing::TempDir("text_reader") + "/big.txt";
  std::ofstream(path, std::ios::binary) << "v 0 0 0\n";
  const std::uint64_t size = std::uint64_t{5} << 30;  // a text forces file of a long motion
  std::filesystem::resize_file(path, size);
  const MappedText mapped = MapTextFile(path);
  ASSERT_EQ(mapped.text.size(), size);
  EXPECT_EQ(mapped.text.substr(0, 8), "v 0 0 0\n");
  EXPECT_EQ(mapped.text.back(), '\0');
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mannequin
