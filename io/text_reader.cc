#include "io/text_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace mannequin {
namespace {

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::string Quote(std::string_view token) {
  std::string out = "'";
  for (char c : token.substr(0, 40)) out += (static_cast<unsigned char>(c) < 32 ? '?' : c);
  if (token.size() > 40) out += "...";
  return out + "'";
}

// The machine's physical memory in bytes (0 when the system does not say).
std::uint64_t PhysicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page_size > 0 ? static_cast<std::uint64_t>(pages) * page_size : 0;
}

// Refuses to copy into memory a file larger than the machine's memory, before reading any of
// it: such a file cannot be held whole (a wrong path, a disk image).
void CheckFitsInMemory(const std::string& path, std::uint64_t size) {
  const std::uint64_t memory = PhysicalMemoryBytes();
  if (memory == 0 || size <= memory) return;
  char text[96];
  std::snprintf(text, sizeof text, "is %.1f GB, larger than this machine's memory (%.1f GB)",
                static_cast<double>(size) / (1 << 30), static_cast<double>(memory) / (1 << 30));
  throw Error(ErrorLocation{path, 0, ""}, text);
}

}  // namespace

std::vector<std::string_view> SplitWhitespace(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && IsSpace(text[i])) ++i;
    std::size_t j = i;
    while (j < text.size() && !IsSpace(text[j])) ++j;
    if (j > i) out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

double ParseFiniteDouble(std::string_view token, const ErrorLocation& where) {
  // from_chars does not accept a leading '+'; legacy writers sometimes emit one.
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec == std::errc::invalid_argument || end != t.data() + t.size()) {
    throw Error(where, "expected a number, got " + Quote(token));
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
    throw Error(where, "expected a finite number, got " + Quote(token));
  }
  return value;
}

bool TryParseFiniteDouble(std::string_view token, double* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return !token.empty() && ec == std::errc() && end == token.data() + token.size() &&
         std::isfinite(*value);
}

long long ParseInteger(std::string_view token, const ErrorLocation& where) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size()) {
    throw Error(where, "expected an integer, got " + Quote(token));
  }
  return value;
}

TextReader::TextReader(std::string name, std::shared_ptr<const void> owner, std::string_view text)
    : name_(std::move(name)), owner_(std::move(owner)), text_(text) {}

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(ErrorLocation{path, 0, ""}, "is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorLocation{path, 0, ""}, "cannot open file for reading");
  // One read of the known size (large scans are hundreds of MB; a stringstream copies twice).
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0) {
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw Error(ErrorLocation{path, 0, ""}, "read error");
    return buffer.str();
  }
  CheckFitsInMemory(path, static_cast<std::uint64_t>(size));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), size);
  if (in.gcount() != size || in.bad()) throw Error(ErrorLocation{path, 0, ""}, "read error");
  return text;
}

namespace {

// A read-only mapping of a whole file, unmapped when the last owner goes.
struct FileMapping {
  void* address = nullptr;
  std::size_t size = 0;
  FileMapping(void* a, std::size_t n) : address(a), size(n) {}
  FileMapping(const FileMapping&) = delete;
  FileMapping& operator=(const FileMapping&) = delete;
  ~FileMapping() { ::munmap(address, size); }
};

}  // namespace

MappedText OwnedText(std::string text) {
  auto owner = std::make_shared<const std::string>(std::move(text));
  const std::string_view view(*owner);
  return {std::move(owner), view};
}

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Whether the kernel gives transparent huge pages to regions advised MADV_HUGEPAGE.
bool HugePagesOnAdvice() {
  static const bool enabled = [] {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string modes;
    std::getline(in, modes);
    return modes.find("[always]") != std::string::npos ||
           modes.find("[madvise]") != std::string::npos;
  }();
  return enabled;
}

// A file of at least a huge page, read into an anonymous mapping advised as transparent huge
// pages; empty when that is not possible (the caller maps the file instead). Mapping a file
// sets one page-table entry per 4 kB page of it and clears them again (2.1 ms for 3.5 MB in
// the 2-core VM, 15 ms for 25.6 MB); a read into huge pages is a copy and a fault per 2 MB
// (1.0 and 6-8 ms). bench/README.md, "Issue 27, session 11".
std::optional<MappedText> ReadIntoHugePages(int fd, std::size_t size) {
#if defined(MADV_HUGEPAGE)
  if (size < kHugePage || !HugePagesOnAdvice()) return std::nullopt;
  const std::size_t length = (size + kHugePage - 1) & ~(kHugePage - 1);
  void* const region = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE,
                              MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) return std::nullopt;
  // Only a 2 MB-aligned range can be a huge page: the unaligned head and tail are given back.
  const auto base = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > base) ::munmap(region, aligned - base);
  if (aligned + length < base + length + kHugePage) {
    ::munmap(reinterpret_cast<void*>(aligned + length), base + kHugePage - aligned);
  }
  auto owner = std::make_shared<const FileMapping>(reinterpret_cast<void*>(aligned), length);
  char* const text = reinterpret_cast<char*>(aligned);
  ::madvise(text, length, MADV_HUGEPAGE);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::pread(fd, text + got, size - got, static_cast<off_t>(got));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;  // a read error or a shorter file: mapped instead
    got += static_cast<std::size_t>(n);
  }
  return MappedText{std::move(owner), std::string_view(text, size)};
#else
  (void)fd;
  (void)size;
  return std::nullopt;
#endif
}

}  // namespace

MappedText MapTextFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  const bool mappable = fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0;
  const auto size = static_cast<std::size_t>(st.st_size);
  const bool copy = size < kMapWithoutCopyBytes;
  std::optional<MappedText> read = mappable && copy ? ReadIntoHugePages(fd, size) : std::nullopt;
  // Below kMapWithoutCopyBytes the pages are mapped in advance (no fault per 4 kB page).
  const int populate = copy ? MAP_POPULATE : 0;
  void* address = mappable && !read
                      ? ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | populate, fd, 0)
                      : MAP_FAILED;
  if (fd >= 0) ::close(fd);  // a mapping outlives its descriptor
  if (read) return *std::move(read);
  if (address == MAP_FAILED) return OwnedText(ReadTextFile(path));  // and its messages
  auto owner = std::make_shared<const FileMapping>(address, size);
  return {std::move(owner), std::string_view(static_cast<const char*>(address), size)};
}

TextReader TextReader::FromFile(const std::string& path) {
  MappedText mapped = MapTextFile(path);
  return TextReader(path, std::move(mapped.owner), mapped.text);
}

TextReader TextReader::FromString(std::string name, std::string text) {
  MappedText owned = OwnedText(std::move(text));
  return TextReader(std::move(name), std::move(owned.owner), owned.text);
}

TextReader TextReader::FromMapped(std::string name, MappedText text) {
  return TextReader(std::move(name), std::move(text.owner), text.text);
}

bool TextReader::NextLine() {
  if (pos_ >= text_.size()) {
    line_ = {};
    return false;
  }
  const std::size_t end = text_.find('\n', pos_);
  const std::size_t stop = end == std::string::npos ? text_.size() : end;
  line_ = text_.substr(pos_, stop - pos_);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  pos_ = end == std::string::npos ? text_.size() : end + 1;
  ++line_number_;
  return true;
}

bool TextReader::NextNonBlankLine(char comment) {
  while (NextLine()) {
    std::size_t i = 0;
    while (i < line_.size() && IsSpace(line_[i])) ++i;
    if (i == line_.size()) continue;
    if (comment != 0 && line_[i] == comment) continue;
    return true;
  }
  return false;
}

void TextReader::RequireLine(const std::string& what, char comment) {
  if (!NextNonBlankLine(comment)) {
    throw Error(ErrorLocation{name_, line_number_ + 1, what},
                "unexpected end of file, expected " + what);
  }
}

std::vector<std::string_view> TextReader::Tokens() const { return SplitWhitespace(line_); }

void TextReader::TokensInto(std::vector<std::string_view>& out) const {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line_.size();
  while (i < n) {
    while (i < n && IsSpace(line_[i])) ++i;
    std::size_t j = i;
    while (j < n && !IsSpace(line_[j])) ++j;
    if (j > i) out.push_back(line_.substr(i, j - i));
    i = j;
  }
}

ErrorLocation TextReader::Here(const std::string& field) const {
  return ErrorLocation{name_, line_number_, field};
}

void TextReader::Fail(const std::string& field, const std::string& what) const {
  throw Error(Here(field), what);
}

double TextReader::ParseDouble(std::string_view token, const std::string& field) const {
  double value = 0.0;
  if (TryParseFiniteDouble(token, &value)) return value;
  return ParseFiniteDouble(token, Here(field));
}

long long TextReader::ParseInt(std::string_view token, const std::string& field) const {
  return ParseInteger(token, Here(field));
}

std::vector<std::string_view> TextReader::RequireTokens(std::size_t count, const std::string& field,
                                                        bool exact) const {
  auto tokens = Tokens();
  if (tokens.size() < count || (exact && tokens.size() != count)) {
    Fail(field, "expected " + std::string(exact ? "" : "at least ") + std::to_string(count) +
                    " values, got " + std::to_string(tokens.size()));
  }
  return tokens;
}

}  // namespace mannequin
