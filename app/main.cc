// mannequin: prepares a segmented 3-D body scan for animation and drives it with motion.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App root{
      "mannequin: find joint centres of a segmented body scan, fit it to motion capture or a\n"
      "Denavit-Hartenberg skeleton, and animate it with three-point frames.\n"
      "Exit status: 0 ok, 1 a quality gate failed, 2 bad input or usage."};
  root.set_version_flag("--version", std::string("mannequin ") + MANNEQUIN_VERSION);
  root.require_subcommand(1);
  root.get_formatter()->column_width(36);
  int exit_code = 0;
  namespace app = mannequin::app;
  app::AddCentroidsCommand(root, exit_code);
  app::AddSynthCommand(root, exit_code);
  app::AddFkCommand(root, exit_code);
  app::AddCalibrateCommand(root, exit_code);
  app::AddAlignCommand(root, exit_code);
  app::AddControlPointsCommand(root, exit_code);
  app::AddAnimateCommand(root, exit_code);
  app::AddPatchesCommand(root, exit_code);
  app::AddRenderCommand(root, exit_code);
  app::AddSegmentCommand(root, exit_code);
  app::AddLandmarksCommand(root, exit_code);
  app::AddInspectCommand(root, exit_code);
  app::AddDemoCommand(root, exit_code);
  app::AddBatchCommand(root, exit_code);
  app::AddTorquesCommand(root, exit_code);
  app::AddIkCommand(root, exit_code);
  app::AddRetargetCommand(root, exit_code);
  app::AddClearanceCommand(root, exit_code);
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
