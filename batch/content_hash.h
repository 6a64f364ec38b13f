// Content hashes for resumable batch runs: a job is skipped when the hash of its tool
// version, command lines and input contents matches the one recorded beside its outputs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mannequin {

// 64-bit FNV-1a: not cryptographic, but a changed input flips it with overwhelming
// probability, which is all change detection needs.
class ContentHash {
 public:
  void Add(std::string_view bytes);
  // Adds a file's bytes, or every regular file below a folder (sorted by relative path,
  // names included). A missing path adds a marker, so appearing later changes the hash.
  void AddPath(const std::string& path);
  std::uint64_t value() const { return state_; }
  std::string Hex() const;

 private:
  std::uint64_t state_ = 14695981039346656037ull;
};

}  // namespace mannequin
