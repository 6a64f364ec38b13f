// The Khronos glTF-Validator (npm gltf-validator, installed by scripts/setup.sh into
// .tools/node of the source tree, or wherever $MANNEQUIN_NODE_MODULES points) run on a file.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace mannequin::testing {

struct GltfValidation {
  bool available = false;  // node and the validator module were found
  int exit_code = -1;      // 0: no errors and no warnings
  std::string output;      // the counts and every message
};

inline std::string NodeModulesDir() {
  if (const char* env = std::getenv("MANNEQUIN_NODE_MODULES")) return env;
  return std::string(MANNEQUIN_SOURCE_DIR) + "/.tools/node/node_modules";
}

inline GltfValidation ValidateGltf(const std::string& path) {
  namespace fs = std::filesystem;
  GltfValidation result;
  const std::string modules = NodeModulesDir();
  if (!fs::exists(modules + "/gltf-validator") || std::system("node --version >/dev/null 2>&1"))
    return result;
  result.available = true;
  const std::string command = "NODE_PATH='" + modules + "' node '" + MANNEQUIN_SOURCE_DIR +
                              "/tests/support/validate_gltf.js' '" + path + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace mannequin::testing
