// mannequin centroids FILE... [--json]: boundary loops and their centroids per file.
// The workflow is workflows/centroids.h.
#include "workflows/centroids.h"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "app/heap_reserve.h"
#include "app/option_flags.h"
#include "io/report/centroids_report.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {

void AddCentroidsCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    std::vector<std::string> files;
    JsonOutput json;  // --json
    std::string group;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Edge loops of segment files or meshes (.seg, .obj, .ply): length, centroid, "
      "plane, widths, and mesh diagnostics");
  cmd->add_option("files", options->files, "Body segment files or meshes")
      ->required()
      ->check(ExistingFileCheck());
  AddOptionFlag(cmd, JsonOutputFields(), "json", options->json, {" (SPEC 7) instead of a table"});
  cmd->add_option("--group", options->group, "OBJ: read only this g/o group (e.g. body)")
      ->capture_default_str();
  OnRun(cmd, options, exit_code, [](Options& o) {
    std::uintmax_t input_bytes = 0;
    for (const auto& path : o.files) {
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(path, ec);
      if (!ec) input_bytes += size;
    }
    ReserveHeapForInput(input_bytes);
    WorkflowLog log;
    log.on_note = [](const std::string& n) { std::cerr << "mannequin: note: " << n << "\n"; };
    CentroidsResult result = RunCentroids({o.files, o.group}, log);
    std::vector<CentroidsEntry> entries;
    for (std::size_t i = 0; i < result.meshes.size(); ++i) {
      entries.push_back({o.files[i], &result.meshes[i], std::move(result.loops[i])});
    }
    std::cout << (o.json.json ? CentroidsJson(entries) : CentroidsTable(entries));
    return 0;
  });
}

}  // namespace mannequin::app
