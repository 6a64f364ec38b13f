// Outputs are written atomically (SPEC 8): into a temporary file in the target's folder,
// flushed, then renamed over the target, so a failed run leaves earlier outputs untouched.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace mannequin {

// Calls `write` with a stream to a temporary file beside `path`, then renames it to `path`.
// If `write` throws or the stream fails, the temporary file is removed and the error
// propagates (an Error naming `path` for stream failures). Creates missing parent folders.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Convenience for whole strings.
void WriteStringAtomically(const std::string& path, const std::string& contents);

}  // namespace mannequin
