#include "io/text_reader.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mannequin
