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

// For writers that open a file by name themselves (a video encoder picks its container by the
// extension): `write` gets a hidden temporary path beside `path`, ending in the same extension,
// and must write the whole file there; the temporary is then renamed to `path`. When `write`
// throws, or leaves no file or an empty one, the temporary is removed and an Error naming
// `path` propagates (never a std::filesystem_error). Creates missing parent folders.
void WriteNamedFileAtomically(const std::string& path,
                              const std::function<void(const std::string& temporary)>& write);

// Convenience for whole strings.
void WriteStringAtomically(const std::string& path, const std::string& contents);

}  // namespace mannequin
