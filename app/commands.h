// Every subcommand registers itself on the root app through one Add*Command function, under
// the name it is given: the names are spelled once, in main.cc's table of commands (the batch
// planner's through batch/cli_flags.h), so that the table and the registered subcommands
// cannot disagree. A command's callback sets `exit_code` (0 ok, 1 quality gate failed); bad
// input throws mannequin::Error, which main() maps to exit 2.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace mannequin::app {

void AddCentroidsCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddSynthCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddFkCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddCalibrateCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddAlignCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddControlPointsCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddAnimateCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddPatchesCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddRenderCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddSegmentCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddLandmarksCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddInspectCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddDemoCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddBatchCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddTorquesCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddIkCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddRetargetCommand(CLI::App& root, const std::string& name, int& exit_code);
void AddClearanceCommand(CLI::App& root, const std::string& name, int& exit_code);

// The whole CLI on `argv` (main's body, app/main.cc): its exit code. The demo runs its steps
// through it in forks of itself.
int RunCommandLine(int argc, char** argv);

}  // namespace mannequin::app
