// Reads any supported motion-capture file (BVH, TRC, C3D), chosen by extension and checked
// against the content.
#pragma once

#include <string>
#include <vector>

#include "retarget/mocap_recording.h"

namespace mannequin {

struct MocapReadOptions {
  std::string units;     // length unit of a file that does not declare one (BVH): m|dm|cm|mm|in
  double rate_hz = 0.0;  // frame rate overriding the file's (--fps); 0 = the file's
  void Check() const;    // throws Error on an unknown unit name or a negative rate
};

// "bvh", "trc" or "c3d" from the extension, else from the first bytes; throws when neither.
std::string MocapFormatOf(const std::string& path, const std::string& head);

// Throws Error{file, line, field} for unreadable or malformed files (a directory is "is a
// directory"). A file that is inconsistent but readable (see each reader) is read, and each
// inconsistency is appended once to `warnings` when not null, located as "file:line: field:".
MocapRecording ReadMocapFile(const std::string& path, const MocapReadOptions& options = {},
                             std::vector<std::string>* warnings = nullptr);

}  // namespace mannequin
