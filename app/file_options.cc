#include "app/file_options.h"

#include <filesystem>
#include <iostream>

#include "app/option_flags.h"
#include "io/mocap/mocap_read_fields.h"

namespace mannequin::app {
namespace {

// "" when `path` exists and is (or is not, for want_directory = false) a directory.
std::string CheckPath(const std::string& path, bool want_directory) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return "'" + path + "' does not exist";
  const bool directory = std::filesystem::is_directory(status);
  if (directory && !want_directory) return "'" + path + "' is a directory, expected a file";
  if (!directory && want_directory) return "'" + path + "' is not a directory";
  return "";
}

}  // namespace

CLI::Validator ExistingFileCheck() {
  return CLI::Validator([](std::string& path) { return CheckPath(path, false); }, "FILE");
}

CLI::Validator ExistingFileOrWordCheck(const std::string& word) {
  return CLI::Validator(
      [word](std::string& value) {
        if (value == word) return std::string();
        const std::string problem = CheckPath(value, false);
        return problem.empty() ? problem : problem + " (expected a file or '" + word + "')";
      },
      "FILE|" + word);
}

CLI::Validator ExistingDirectoryCheck() {
  return CLI::Validator([](std::string& path) { return CheckPath(path, true); }, "DIR");
}

CLI::Option* AddRequiredFile(CLI::App* cmd, const std::string& flag, std::string& path,
                             const std::string& help) {
  return cmd->add_option(flag, path, help)->required()->check(ExistingFileCheck());
}

CLI::Option* AddRequiredDirectory(CLI::App* cmd, const std::string& flag, std::string& path,
                                  const std::string& help) {
  return cmd->add_option(flag, path, help)->required()->check(ExistingDirectoryCheck());
}

void AddMocapReadFlags(CLI::App* cmd, MocapReadOptions& options) {
  AddOptionFlag(cmd, MocapReadOptionFields(), "units", options, ShowingDefault());
  AddOptionFlag(cmd, MocapReadOptionFields(), "rate_hz", options, ShowingDefault());
}

void PrintWarning(const std::string& warning) {
  std::cerr << "mannequin: warning: " << warning << "\n";
}

namespace {

struct HeldNotes {
  std::vector<std::string> notes;
  bool as_they_come = false;
};

HeldNotes& Held() {
  static HeldNotes held;
  return held;
}

void WriteNote(const std::string& note) { std::cerr << "mannequin: note: " << note << "\n"; }

}  // namespace

void PrintNote(const std::string& note) {
  if (Held().as_they_come) {
    WriteNote(note);
  } else {
    Held().notes.push_back(note);
  }
}

void PrintNotesAsTheyCome() {
  PrintHeldNotes();
  Held().as_they_come = true;
}

void PrintHeldNotes() {
  for (const std::string& note : Held().notes) WriteNote(note);
  Held().notes.clear();
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) PrintWarning(w);
}

WorkflowLog StderrLog() {
  WorkflowLog log;
  log.on_warning = PrintWarning;
  log.on_note = PrintNote;
  return log;
}

}  // namespace mannequin::app
