// What every command shares about file options: checks that name the option the user typed
// and say what is wrong ("is a directory, expected a file"), the mocap reading flags, and
// how reader warnings reach the user.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "io/mocap/mocap_file.h"
#include "workflows/workflow.h"

namespace mannequin::app {

// For ->check(): the path exists and is a file (a directory is "is a directory").
CLI::Validator ExistingFileCheck();
// An existing file, or exactly `word` (e.g. `--landmarks auto`).
CLI::Validator ExistingFileOrWordCheck(const std::string& word);
// For ->check(): the path exists and is a directory.
CLI::Validator ExistingDirectoryCheck();

// `flag PATH` that the command needs: required, and an existing file (directory).
CLI::Option* AddRequiredFile(CLI::App* cmd, const std::string& flag, std::string& path,
                             const std::string& help);
CLI::Option* AddRequiredDirectory(CLI::App* cmd, const std::string& flag, std::string& path,
                                  const std::string& help);

// --units and --fps of a command that reads mocap, into `options`.
void AddMocapReadFlags(CLI::App* cmd, MocapReadOptions& options);

// The one convention of the CLI's messages on stderr, as its errors ("mannequin: <what>"):
// "mannequin: warning: <file:line: field: what>" and "mannequin: note: <what>", one a line.
// Warnings are printed at once. Notes (the choices made for the user: units, axes, welding,
// parts set aside) are held until the command has run: main prints them after a command that
// ran (exit 0, or 1 for a failed quality gate) and drops them when it is refused (exit 2), so
// that a refusal is its one line, saying itself what matters (the place and the count), not
// the last of ten notes that went before it. `mannequin --verbose <command>` prints every
// note as it comes, before a refusal too.
void PrintWarning(const std::string& warning);
void PrintNote(const std::string& note);
// --verbose: notes from now on printed as they come (and any held ones now).
void PrintNotesAsTheyCome();
// The notes held so far, printed in order and forgotten (main, after the command ran).
void PrintHeldNotes();
// Each warning on stderr, once, as PrintWarning.
void PrintWarnings(const std::vector<std::string>& warnings);

// A workflow's messages on stderr: warnings as PrintWarning, notes as PrintNote.
WorkflowLog StderrLog();

}  // namespace mannequin::app
