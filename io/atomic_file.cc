#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <streambuf>
#include <vector>

#include "core/error.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

// An output stream buffer over a file descriptor (std::ofstream cannot adopt one).
class FdOutputBuffer : public std::streambuf {
 public:
  explicit FdOutputBuffer(int fd) : fd_(fd), buffer_(1 << 20) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  bool ok() const { return ok_; }

 protected:
  int_type overflow(int_type ch) override {
    if (!Flush()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return Flush() ? 0 : -1; }

 private:
  bool Flush() {
    const char* p = pbase();
    while (ok_ && p < pptr()) {
      const ssize_t n = ::write(fd_, p, pptr() - p);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        ok_ = false;
      else
        p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok_;
  }
  int fd_;
  std::vector<char> buffer_;
  bool ok_ = true;
};

// Closes a descriptor on every path.
struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};

fs::path TemporaryName(const fs::path& target) {
  static std::atomic<int> counter{0};
  return target.parent_path() / ("." + target.filename().string() + ".tmp." +
                                 std::to_string(::getpid()) + "." + std::to_string(counter++));
}

void Fail(const std::string& path, const std::string& what) {
  throw Error(ErrorLocation{path, 0, ""}, what + ": " + std::strerror(errno));
}

// The finished temporary file `temp` takes the name `target`; throws Error naming `path`.
void RenameOver(const fs::path& temp, const fs::path& target, const std::string& path) {
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    throw Error(ErrorLocation{path, 0, ""}, "cannot rename temporary file: " + ec.message());
  }
}

}  // namespace

// Where the file system supports it, the data goes to an unnamed O_TMPFILE inode in the
// target's folder that only gets a name (linkat) once complete, so even a process killed
// mid-write leaves no partial file behind; elsewhere a hidden named temporary file is used.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  std::error_code ec;
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(folder, ec);
  const fs::path temp = TemporaryName(target);

  bool named = false;
  int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) {
    named = true;
    fd = ::open(temp.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0) Fail(path, "cannot open file for writing");
  }
  FdCloser closer{fd};
  try {
    FdOutputBuffer buffer(fd);
    std::ostream out(&buffer);
    write(out);
    out.flush();
    if (!out || !buffer.ok()) Fail(path, "write failed (disk full?)");
    if (!named) {
      const std::string self = "/proc/self/fd/" + std::to_string(fd);
      if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
        Fail(path, "cannot name the temporary file");
      }
    }
    RenameOver(temp, target, path);
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void WriteNamedFileAtomically(const std::string& path,
                              const std::function<void(const std::string& temporary)>& write) {
  const fs::path target(path);
  std::error_code ec;
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(folder, ec);
  if (ec) {
    throw Error(ErrorLocation{path, 0, ""}, "cannot create the folder: " + ec.message());
  }
  const fs::path temp = TemporaryName(target).string() + target.extension().string();
  try {
    write(temp.string());
    if (!fs::exists(temp, ec) || fs::file_size(temp, ec) == 0) {
      throw Error(ErrorLocation{path, 0, ""}, "the writer wrote nothing (cannot write here?)");
    }
    RenameOver(temp, target, path);
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void WriteStringAtomically(const std::string& path, const std::string& contents) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << contents; });
}

}  // namespace mannequin
