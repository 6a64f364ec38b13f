// mannequin: prepares a segmented 3-D body scan for animation and drives it with motion.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>

#include "app/commands.h"
#include "core/error.h"

namespace {

namespace app = mannequin::app;

// Every command with the name its Add function registers it under (app/commands.h).
struct NamedCommand {
  std::string_view name;
  void (*add)(CLI::App& root, int& exit_code);
};
constexpr NamedCommand kCommands[] = {
    {"centroids", app::AddCentroidsCommand},
    {"synth", app::AddSynthCommand},
    {"fk", app::AddFkCommand},
    {"calibrate", app::AddCalibrateCommand},
    {"align", app::AddAlignCommand},
    {"control-points", app::AddControlPointsCommand},
    {"animate", app::AddAnimateCommand},
    {"patches", app::AddPatchesCommand},
    {"render", app::AddRenderCommand},
    {"segment", app::AddSegmentCommand},
    {"landmarks", app::AddLandmarksCommand},
    {"inspect", app::AddInspectCommand},
    {"demo", app::AddDemoCommand},
    {"batch", app::AddBatchCommand},
    {"torques", app::AddTorquesCommand},
    {"ik", app::AddIkCommand},
    {"retarget", app::AddRetargetCommand},
    {"clearance", app::AddClearanceCommand},
};

std::unique_ptr<CLI::App> MakeRoot() {
  auto root = std::make_unique<CLI::App>(
      "mannequin: find joint centres of a segmented body scan, fit it to motion capture or a\n"
      "Denavit-Hartenberg skeleton, and animate it with three-point frames.\n"
      "Exit status: 0 ok, 1 a quality gate failed, 2 bad input or usage.");
  root->set_version_flag("--version", std::string("mannequin ") + MANNEQUIN_VERSION);
  root->require_subcommand(1);
  root->get_formatter()->column_width(36);
  return root;
}

// The root with the command `first_argument` names, when it names one: building every
// command's options and checks was part of each start. Anything else (--help, --version, a
// misspelt name, a table name its function does not register) gets every command, so help
// and usage errors read as they always did.
std::unique_ptr<CLI::App> MakeRootFor(const char* first_argument, int& exit_code) {
  if (first_argument != nullptr) {
    for (const NamedCommand& command : kCommands) {
      if (command.name != first_argument) continue;
      auto root = MakeRoot();
      command.add(*root, exit_code);
      if (root->get_subcommand(0)->get_name() == command.name) return root;
      break;
    }
  }
  auto root = MakeRoot();
  for (const NamedCommand& command : kCommands) command.add(*root, exit_code);
  return root;
}

}  // namespace

int main(int argc, char** argv) {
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
  return exit_code;
}
