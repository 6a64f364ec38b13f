// The one thing about an STL file that is ours rather than Assimp's: telling its storage
// apart before the import. Assimp 5.2 takes a file as binary only when its size is exactly the
// 84-byte header plus 50 bytes per counted triangle, and as ASCII when it begins "solid"; any
// other file (a truncated download, a count that does not match) it refuses as "Failed to
// determine STL storage representation". Here such a file is refused saying what is wrong:
// the count, the size it implies and the size found.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mannequin {

enum class StlStorage { kBinary, kAscii };

inline constexpr std::uint64_t kStlHeaderBytes = 84;    // 80-byte label + uint32 count
inline constexpr std::uint64_t kStlTriangleBytes = 50;  // normal, 3 corners, attribute word

// `head`: the file's first bytes (at least kStlHeaderBytes of them when the file has that
// many); `size`: the file's size in bytes. Throws mannequin::Error naming `path` when the
// file is empty, or neither an exact binary STL nor text (no NUL byte in `head`) beginning
// "solid": a binary STL labelled "solid ..." that is truncated is named as binary.
StlStorage CheckStlStorage(const std::string& path, std::string_view head, std::uint64_t size);

// CheckStlStorage on the file's first bytes and size.
StlStorage CheckStlFile(const std::string& path);

}  // namespace mannequin
