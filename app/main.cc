// mannequin: prepares a segmented 3-D body scan for animation and drives it with motion.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>

#include "app/commands.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "core/error.h"

namespace {

namespace app = mannequin::app;
namespace cli = mannequin::cli;

// Every command under its name: the one list of names (the batch planner's from
// batch/cli_flags.h); each Add function registers its command under the name it is given.
struct NamedCommand {
  std::string_view name;
  void (*add)(CLI::App& root, const std::string& name, int& exit_code);
};
constexpr NamedCommand kCommands[] = {
    {"centroids", app::AddCentroidsCommand},
    {"synth", app::AddSynthCommand},
    {cli::kFkCommand, app::AddFkCommand},
    {cli::kCalibrateCommand, app::AddCalibrateCommand},
    {cli::kAlignCommand, app::AddAlignCommand},
    {cli::kControlPointsCommand, app::AddControlPointsCommand},
    {cli::kAnimateCommand, app::AddAnimateCommand},
    {cli::kPatchesCommand, app::AddPatchesCommand},
    {cli::kRenderCommand, app::AddRenderCommand},
    {cli::kSegmentCommand, app::AddSegmentCommand},
    {"landmarks", app::AddLandmarksCommand},
    {"inspect", app::AddInspectCommand},
    {"demo", app::AddDemoCommand},
    {"batch", app::AddBatchCommand},
    {"torques", app::AddTorquesCommand},
    {"ik", app::AddIkCommand},
    {cli::kRetargetCommand, app::AddRetargetCommand},
    {"clearance", app::AddClearanceCommand},
};

void Add(const NamedCommand& command, CLI::App& root, int& exit_code) {
  command.add(root, std::string(command.name), exit_code);
}

std::unique_ptr<CLI::App> MakeRoot() {
  auto root = std::make_unique<CLI::App>(
      "mannequin: find joint centres of a segmented body scan, fit it to motion capture or a\n"
      "Denavit-Hartenberg skeleton, and animate it with three-point frames.\n"
      "Exit status: 0 ok, 1 a quality gate failed, 2 bad input or usage.");
  root->set_version_flag("--version", std::string("mannequin ") + MANNEQUIN_VERSION);
  // Before the command: notes are otherwise held until it has run, and dropped when it is
  // refused (app/file_options.h).
  root->add_flag_callback(
      "--verbose", [] { app::PrintNotesAsTheyCome(); },
      "Print every note as it comes, before a refusal too (give it before the command)");
  root->require_subcommand(1);
  root->get_formatter()->column_width(36);
  return root;
}

// The root with the command `first_argument` names, when it names one: building every
// command's options and checks was part of each start. Anything else (--help, --version, a
// misspelt name) gets every command, so help and usage errors read as they always did.
std::unique_ptr<CLI::App> MakeRootFor(const char* first_argument, int& exit_code) {
  auto root = MakeRoot();
  for (const NamedCommand& command : kCommands) {
    if (first_argument != nullptr && command.name == first_argument) {
      Add(command, *root, exit_code);
      return root;
    }
  }
  for (const NamedCommand& command : kCommands) Add(command, *root, exit_code);
  return root;
}

}  // namespace

namespace mannequin::app {

int RunCommandLine(int argc, char** argv) {
  int exit_code = 0;
  const std::unique_ptr<CLI::App> root_app = MakeRootFor(argc > 1 ? argv[1] : nullptr, exit_code);
  CLI::App& root = *root_app;
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = root.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const mannequin::Error& e) {
    std::cerr << "mannequin: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "mannequin: out of memory (is an input count implausibly large?)\n";
    return 2;
  } catch (const std::exception& e) {
    // Anything else a library throws (std::filesystem_error from a full or read-only disk, a
    // std::runtime_error from a codec): one line, exit 2, never std::terminate.
    std::cerr << "mannequin: " << e.what() << "\n";
    return 2;
  }
  app::PrintHeldNotes();  // the command ran (a refusal above drops them: its one line says why)
  return exit_code;
}

}  // namespace mannequin::app

int main(int argc, char** argv) { return mannequin::app::RunCommandLine(argc, argv); }
