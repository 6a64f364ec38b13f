// mannequin calibrate: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddCalibrateCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "calibrate",
      "DH link lengths from a scan's edge centroids (anthropometry) (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'calibrate' is not implemented yet");
  });
}

}  // namespace mannequin::app
