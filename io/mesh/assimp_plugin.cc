#include "io/mesh/assimp_plugin.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "io/plugin_loader.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

const AssimpPlugin* Load(std::string& tried) {
  const PluginLocation location{"MANNEQUIN_ASSIMP_PLUGIN", MANNEQUIN_ASSIMP_PLUGIN_FILE_NAME,
                                MANNEQUIN_ASSIMP_PLUGIN_BUILD_PATH,
                                MANNEQUIN_ASSIMP_PLUGIN_INSTALL_PATH};
  const auto accept = [](const AssimpPlugin& plugin) {
    return plugin.version == kAssimpPluginVersion && plugin.read != nullptr;
  };
  return LoadPlugin<AssimpPlugin>(
      location, "mannequin_assimp_plugin", +accept,
      "a mannequin Assimp plugin of version " + std::to_string(kAssimpPluginVersion), tried);
}

// The wire format of EncodeLoadedMesh: appends and reads plain values and length-prefixed
// runs of them.
class WireWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void PutString(const std::string& s) {
    Put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  void PutOptional(const std::optional<std::string>& s) {
    Put<std::uint8_t>(s.has_value());
    if (s) PutString(*s);
  }
  std::string Take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class WireReader {
 public:
  WireReader(const std::string& name, const std::string& bytes) : name_(name), bytes_(bytes) {}
  template <typename T>
  T Get(const char* what) {
    Need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  // A count of elements of `element_size` bytes each, refused when the rest cannot hold them.
  std::size_t Count(std::size_t element_size, const char* what) {
    const auto n = Get<std::uint64_t>(what);
    if (n > (bytes_.size() - at_) / element_size) Fail(what);
    return static_cast<std::size_t>(n);
  }
  std::string GetString(const char* what) {
    const std::size_t n = Count(1, what);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::optional<std::string> GetOptional(const char* what) {
    if (Get<std::uint8_t>(what) == 0) return std::nullopt;
    return GetString(what);
  }
  bool AtEnd() const { return at_ == bytes_.size(); }
  [[noreturn]] void Fail(const char* what) const {
    throw Error(ErrorLocation{name_, 0, what},
                "the Assimp import's answer is truncated or inconsistent");
  }

 private:
  void Need(std::size_t n, const char* what) const {
    if (n > bytes_.size() - at_) Fail(what);
  }
  const std::string& name_;
  const std::string& bytes_;
  std::size_t at_ = 0;
};

constexpr std::uint32_t kWireMagic = 0x4d514153;  // "MQAS"

LoadedMesh ReadInProcess(const AssimpPlugin& plugin, const std::string& path,
                         const std::string* bytes, const std::string& part) {
  LoadedMesh out;
  std::string error;
  if (!plugin.read(path, bytes, part, &out, &error)) {
    throw Error(ErrorLocation{path, 0, ""}, "cannot read with Assimp: " + error);
  }
  return out;
}

bool WriteAll(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads `fd` to its end, or until `deadline`: nullopt when the deadline passed first.
std::optional<std::string> ReadAllUntil(int fd, std::chrono::steady_clock::time_point deadline) {
  std::string data;
  char buffer[1 << 16];
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd wait{fd, POLLIN, 0};
    const int ready = poll(&wait, 1, static_cast<int>(std::min<long long>(left.count(), 60000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline is checked above
    if (ready < 0) return data;
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return data;
    data.append(buffer, static_cast<std::size_t>(n));
  }
}

// The child: imports, answers on `fd` ('1' + EncodeLoadedMesh, or '0' + Assimp's message) and
// ends with _exit, so none of the parent's exit handlers or stdio buffers run twice. No core
// file: a crash here is reported by the parent.
[[noreturn]] void RunChild(const AssimpPlugin& plugin, const std::string& path,
                           const std::string* bytes, const std::string& part, int fd) {
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  int code = 0;
  try {
    LoadedMesh out;
    std::string error;
    const bool ok = plugin.read(path, bytes, part, &out, &error);
    if (!WriteAll(fd, ok ? "1" + EncodeLoadedMesh(out) : "0" + error)) code = 3;
  } catch (...) {
    code = 4;
  }
  _exit(code);
}

std::string SignalName(int signal) {
  const char* name = sigabbrev_np(signal);
  const char* text = strsignal(signal);
  return "signal " + std::to_string(signal) + (name ? std::string(", SIG") + name : "") +
         (text ? std::string(", ") + text : "");
}

LoadedMesh ReadInChild(const AssimpPlugin& plugin, const std::string& path,
                       const std::string* bytes, const std::string& part, double time_limit_s) {
  const ErrorLocation where{path, 0, ""};
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    throw Error(where,
                std::string("cannot start the Assimp import (pipe: ") + std::strerror(errno) + ")");
  }
  const pid_t pid = fork();
  if (pid < 0) {
    const int e = errno;
    close(fds[0]);
    close(fds[1]);
    throw Error(where,
                std::string("cannot start the Assimp import (fork: ") + std::strerror(e) + ")");
  }
  if (pid == 0) {
    close(fds[0]);
    RunChild(plugin, path, bytes, part, fds[1]);
  }
  close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(time_limit_s));
  const std::optional<std::string> read = ReadAllUntil(fds[0], deadline);
  close(fds[0]);
  if (!read) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!read) {
    std::ostringstream limit;
    limit << time_limit_s;
    throw Error(where,
                "cannot read with Assimp: the import did not finish within the time limit "
                "of " +
                    limit.str() + " s (stopped); is it a complete, valid file?");
  }
  const std::string& answer = *read;
  if (WIFSIGNALED(status)) {
    throw Error(where, "cannot read with Assimp: libassimp crashed on this file (" +
                           SignalName(WTERMSIG(status)) + "); is it a complete, valid file?");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || answer.empty()) {
    throw Error(where, "cannot read with Assimp: the import ended without an answer (exit " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                           "); is it a complete, valid file?");
  }
  if (answer[0] != '1') throw Error(where, "cannot read with Assimp: " + answer.substr(1));
  return DecodeLoadedMesh(path, answer.substr(1));
}

LoadedMesh Read(const std::string& path, const std::string* bytes, const AssimpReadOptions& options,
                const std::string& part) {
  options.Check();
  const AssimpPlugin& plugin = LoadAssimpPlugin();
  LoadedMesh out = options.isolation == AssimpIsolation::kInProcess
                       ? ReadInProcess(plugin, path, bytes, part)
                       : ReadInChild(plugin, path, bytes, part, options.time_limit_s);
  if (!part.empty() && out.mesh.polygons.empty()) {
    std::string names;
    for (const std::string& name : out.mesh_nodes) {
      names += (names.empty() ? "'" : ", '") + name + "'";
    }
    throw Error(ErrorLocation{path, 0, "part"}, "no mesh node named '" + part +
                                                    "'; the mesh nodes are " +
                                                    (names.empty() ? std::string("none") : names));
  }
  // Assimp copies what the file holds: a NaN of a binary STL, "nan" or "inf" of an ASCII one.
  for (std::size_t i = 0; i < out.mesh.nodes.size(); ++i) {
    if (!out.mesh.nodes[i].allFinite()) {
      throw Error(ErrorLocation{path, 0, "vertices"},
                  "vertex " + std::to_string(i + 1) + " of " +
                      std::to_string(out.mesh.nodes.size()) +
                      " is not a finite number (NaN or infinite coordinates)");
    }
  }
  out.mesh.NumberNodesSequentially();
  return out;
}

}  // namespace

const AssimpPlugin& LoadAssimpPlugin() {
  return LoadPluginOnce(&Load, "FBX/Collada", "Assimp plugin",
                        "set MANNEQUIN_ASSIMP_PLUGIN to its path, or convert the mesh to glTF/OBJ");
}

void AssimpReadOptions::Check() const {
  if (!(time_limit_s > 0.0) || !std::isfinite(time_limit_s)) {
    throw Error(ErrorLocation{"", 0, "time_limit_s"}, "expected a positive, finite time in s");
  }
}

LoadedMesh ReadAssimpMesh(const std::string& path, const AssimpReadOptions& options,
                          const std::string& part) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw Error(ErrorLocation{path, 0, ""}, "cannot open file for reading");
  }
  return Read(path, nullptr, options, part);
}

LoadedMesh ParseAssimpMesh(const std::string& name, const std::string& bytes,
                           const AssimpReadOptions& options, const std::string& part) {
  return Read(name, &bytes, options, part);
}

std::string EncodeLoadedMesh(const LoadedMesh& mesh) {
  WireWriter w;
  w.Put(kWireMagic);
  w.Put<std::uint64_t>(mesh.mesh.nodes.size());
  for (const Eigen::Vector3d& p : mesh.mesh.nodes) {
    for (int k = 0; k < 3; ++k) w.Put(p[k]);
  }
  w.Put<std::uint64_t>(mesh.mesh.polygons.size());
  for (const Polygon& p : mesh.mesh.polygons) {
    for (int n : p.nodes) w.Put<std::int32_t>(n);
    w.Put<std::int32_t>(p.size);
    w.Put<std::int32_t>(p.number);
    w.Put<std::int32_t>(p.material);
  }
  w.Put<std::uint64_t>(mesh.skin.size());
  for (const SkinJoint& j : mesh.skin) {
    w.PutString(j.name);
    w.Put<std::int32_t>(j.parent);
    for (int k = 0; k < 3; ++k) w.Put(j.p_in_mesh[k]);
  }
  w.PutOptional(mesh.frame.units);
  w.PutOptional(mesh.frame.up);
  w.PutOptional(mesh.frame.front);
  w.PutString(mesh.frame.source);
  w.Put<std::uint64_t>(mesh.notes.size());
  for (const std::string& note : mesh.notes) w.PutString(note);
  w.Put<std::uint64_t>(mesh.mesh_nodes.size());
  for (const std::string& name : mesh.mesh_nodes) w.PutString(name);
  return w.Take();
}

LoadedMesh DecodeLoadedMesh(const std::string& name, const std::string& bytes) {
  WireReader r(name, bytes);
  LoadedMesh out;
  if (r.Get<std::uint32_t>("header") != kWireMagic) r.Fail("header");
  out.mesh.nodes.resize(r.Count(3 * sizeof(double), "nodes"));
  for (Eigen::Vector3d& p : out.mesh.nodes) {
    for (int k = 0; k < 3; ++k) p[k] = r.Get<double>("nodes");
  }
  const auto node_count = static_cast<std::int64_t>(out.mesh.nodes.size());
  out.mesh.polygons.resize(r.Count(7 * sizeof(std::int32_t), "polygons"));
  for (Polygon& p : out.mesh.polygons) {
    for (int& n : p.nodes) {
      n = r.Get<std::int32_t>("polygons");
      if (n < 0 || n >= node_count) r.Fail("polygons");
    }
    p.size = r.Get<std::int32_t>("polygons");
    p.number = r.Get<std::int32_t>("polygons");
    p.material = r.Get<std::int32_t>("polygons");
    if (p.size != 3 && p.size != 4) r.Fail("polygons");
  }
  out.skin.resize(r.Count(sizeof(std::uint64_t) + 4 + 3 * sizeof(double), "skin"));
  for (SkinJoint& j : out.skin) {
    j.name = r.GetString("skin");
    j.parent = r.Get<std::int32_t>("skin");
    if (j.parent < -1 || j.parent >= static_cast<std::int64_t>(out.skin.size())) r.Fail("skin");
    for (int k = 0; k < 3; ++k) j.p_in_mesh[k] = r.Get<double>("skin");
  }
  out.frame.units = r.GetOptional("frame");
  out.frame.up = r.GetOptional("frame");
  out.frame.front = r.GetOptional("frame");
  out.frame.source = r.GetString("frame");
  out.notes.resize(r.Count(sizeof(std::uint64_t), "notes"));
  for (std::string& note : out.notes) note = r.GetString("notes");
  out.mesh_nodes.resize(r.Count(sizeof(std::uint64_t), "mesh nodes"));
  for (std::string& name : out.mesh_nodes) name = r.GetString("mesh nodes");
  if (!r.AtEnd()) r.Fail("end");
  return out;
}

}  // namespace mannequin
