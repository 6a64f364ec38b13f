// Line-oriented reading of text formats with locations for every error: each parser reads
// records through a TextReader and reports problems as Error{file, line, field}.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace mannequin {

// Text and what keeps it alive (a mapping of a file or a string): MapTextFile, OwnedText.
struct MappedText {
  std::shared_ptr<const void> owner;
  std::string_view text;
};

// Reads a whole file (or a string) and hands out lines and whitespace-separated tokens.
class TextReader {
 public:
  // Maps `path` (MapTextFile: no copy of the text); throws Error naming the file when it
  // cannot be read.
  static TextReader FromFile(const std::string& path);
  // `name` is used in error messages in place of a path.
  static TextReader FromString(std::string name, std::string text);
  // Reads `text` (MapTextFile's or OwnedText's), kept alive by its owner.
  static TextReader FromMapped(std::string name, MappedText text);

  // Advances to the next line; false at the end of the text.
  bool NextLine();
  // Advances to the next line that holds more than whitespace (and, when `comment` is not
  // 0, is not a comment line starting with it); false at the end.
  bool NextNonBlankLine(char comment = 0);
  // As NextNonBlankLine, but a missing line is an error naming `what` was expected.
  void RequireLine(const std::string& what, char comment = 0);

  std::string_view line() const { return line_; }
  int line_number() const { return line_number_; }
  const std::string& name() const { return name_; }
  // Tokens of the current line split at whitespace.
  std::vector<std::string_view> Tokens() const;
  // As Tokens(), into a vector the caller reuses (no allocation per line on hot paths).
  void TokensInto(std::vector<std::string_view>& out) const;

  // Parses a token as a finite double / integer; errors name `field` and the token.
  double ParseDouble(std::string_view token, const std::string& field) const;
  long long ParseInt(std::string_view token, const std::string& field) const;

  // Tokens of the current line, requiring exactly `count` (or at least, when !exact).
  std::vector<std::string_view> RequireTokens(std::size_t count, const std::string& field,
                                              bool exact = true) const;

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const;
  ErrorLocation Here(const std::string& field) const;

 private:
  TextReader(std::string name, std::shared_ptr<const void> owner, std::string_view text);
  std::string name_;
  std::shared_ptr<const void> owner_;  // keeps text_ alive (a string or a mapping)
  std::string_view text_;
  std::size_t pos_ = 0;
  std::string_view line_;
  int line_number_ = 0;
};

// Files of at least this size are mapped by MapTextFile and their pages read as the parser
// reaches them (the page cache holds them), never copied: a copy would hold a second image of a
// text forces file of a long motion (~5 GB for 118 M forces, docs/contact.md) in memory.
inline constexpr std::uint64_t kMapWithoutCopyBytes = std::uint64_t{256} << 20;

// The whole content of a file; throws Error naming the path when it cannot be read or, since
// it is copied into memory, when it is larger than the machine's physical memory.
std::string ReadTextFile(const std::string& path);

// A file's content, no zero-filled buffer, no fault per 4 kB: >= 2 MB read into transparent huge
// pages where the kernel gives them, else mapped read-only with its pages mapped in advance; a
// pipe or /proc file is read; a file of kMapWithoutCopyBytes or more is mapped and read as it is
// reached. The text lives as long as the owner. Throws as ReadTextFile.
MappedText MapTextFile(const std::string& path);
// A string as MappedText (the owner holds it), for parsers that take either.
MappedText OwnedText(std::string text);

// Free parsing helpers for formats that are not line-oriented. Errors name `where`.
double ParseFiniteDouble(std::string_view token, const ErrorLocation& where);
long long ParseInteger(std::string_view token, const ErrorLocation& where);
// As ParseFiniteDouble without building a location: false when `token` is not a finite
// number (hot loops over frames call ParseFiniteDouble only then, for the message).
bool TryParseFiniteDouble(std::string_view token, double* value);
std::vector<std::string_view> SplitWhitespace(std::string_view text);

}  // namespace mannequin
