#include "tests/support/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

namespace mannequin::testing {
namespace fs = std::filesystem;

std::string FixturePath(const std::string& relative) {
  return (fs::path(MANNEQUIN_SOURCE_DIR) / "fixtures" / relative).string();
}

std::string MapPath(const std::string& relative) {
  return (fs::path(MANNEQUIN_SOURCE_DIR) / "data" / "maps" / relative).string();
}

std::string SharedDataPath(const std::string& relative) {
  return (fs::path(MANNEQUIN_SOURCE_DIR).parent_path() / "shared" / "data" / relative).string();
}

bool SharedDataRequired() {
  const char* v = std::getenv("MANNEQUIN_REQUIRE_SHARED_DATA");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

std::string TempDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const fs::path dir =
      fs::temp_directory_path() / ("mannequin_test_" + tag + "_" + std::to_string(::getpid()) +
                                   "_" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

namespace {
std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}
}  // namespace

CliResult RunCli(const std::vector<std::string>& args) {
  const char* bin = std::getenv("MANNEQUIN_BIN");
  CliResult result;
  if (bin == nullptr) {
    result.err = "MANNEQUIN_BIN not set";
    return result;
  }
  const std::string dir = TempDir("cli");
  std::string command = ShellQuote(bin);
  for (const auto& a : args) command += " " + ShellQuote(a);
  command += " >" + ShellQuote(dir + "/out") + " 2>" + ShellQuote(dir + "/err") + " </dev/null";
  const int status = std::system(command.c_str());
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = Slurp(fs::path(dir) / "out");
  result.err = Slurp(fs::path(dir) / "err");
  fs::remove_all(dir);
  return result;
}

}  // namespace mannequin::testing
