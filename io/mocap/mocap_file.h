// Reads any supported motion-capture file (BVH, TRC, C3D), chosen by extension and checked
// against the content.
#pragma once

#include <string>

#include "retarget/mocap_recording.h"

namespace mannequin {

struct MocapReadOptions {
  std::string units;   // length unit of a file that does not declare one (BVH): m|dm|cm|mm|in
  void Check() const;  // throws Error on an unknown unit name
};

// "bvh", "trc" or "c3d" from the extension, else from the first bytes; throws when neither.
std::string MocapFormatOf(const std::string& path, const std::string& head);

// Throws Error{file, line, field} for unreadable or malformed files.
MocapRecording ReadMocapFile(const std::string& path, const MocapReadOptions& options = {});

}  // namespace mannequin
