#include "batch/content_hash.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

namespace mannequin {

void ContentHash::Add(std::string_view bytes) {
  std::uint64_t h = state_;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  // Length separates concatenations ("ab" + "c" vs "a" + "bc").
  const std::uint64_t n = bytes.size();
  for (int i = 0; i < 8; ++i) {
    h ^= (n >> (8 * i)) & 0xff;
    h *= 1099511628211ull;
  }
  state_ = h;
}

void ContentHash::AddPath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto add_file = [&](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::vector<char> buffer(1 << 16);
    std::string content;
    while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0) {
      content.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
    Add(content);
  };
  if (fs::is_regular_file(path, ec)) {
    Add("file");
    add_file(path);
  } else if (fs::is_directory(path, ec)) {
    Add("folder");
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(path, ec)) {
      if (entry.is_regular_file(ec)) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      Add(fs::relative(f, path, ec).string());
      add_file(f);
    }
  } else {
    Add("missing:" + path);
  }
}

std::string ContentHash::Hex() const {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(state_));
  return buffer;
}

}  // namespace mannequin
