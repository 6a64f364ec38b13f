#include "io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace mannequin {

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  static std::atomic<int> counter{0};
  const fs::path temp =
      target.parent_path() / ("." + target.filename().string() + ".tmp." +
                              std::to_string(::getpid()) + "." + std::to_string(counter++));
  try {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorLocation{path, 0, ""}, "cannot open file for writing");
    write(out);
    out.flush();
    if (!out) throw Error(ErrorLocation{path, 0, ""}, "write failed (disk full?)");
    out.close();
    fs::rename(temp, target, ec);
    if (ec)
      throw Error(ErrorLocation{path, 0, ""}, "cannot rename temporary file: " + ec.message());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void WriteStringAtomically(const std::string& path, const std::string& contents) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << contents; });
}

}  // namespace mannequin
