#include "io/report/centroids_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace mannequin {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json Numbers(const Mesh& mesh, const std::vector<int>& indices) {
  nlohmann::json out = nlohmann::json::array();
  for (int i : indices) out.push_back(mesh.NumberOf(i));
  return out;
}

}  // namespace

std::string CentroidsJson(const std::vector<CentroidsEntry>& entries) {
  nlohmann::json files = nlohmann::json::array();
  for (const auto& e : entries) {
    const Mesh& mesh = *e.mesh;
    nlohmann::json loops = nlohmann::json::array();
    for (const EdgeLoop& loop : e.loops.loops) {
      loops.push_back(
          {{"nodes", Numbers(mesh, loop.nodes)},
           {"length", loop.length},
           {"centroid", Vec(loop.centroid)},
           {"plane_normal", Vec(loop.plane_normal)},
           {"planarity_rms", loop.planarity_rms},
           {"widths",
            {{"min", loop.widths.min}, {"mean", loop.widths.mean}, {"max", loop.widths.max}}}});
    }
    const MeshDiagnostics& d = e.loops.diagnostics;
    nlohmann::json non_manifold = nlohmann::json::array();
    for (auto [a, b] : d.non_manifold_sides)
      non_manifold.push_back({mesh.NumberOf(a), mesh.NumberOf(b)});
    nlohmann::json open_chains = nlohmann::json::array();
    for (const auto& chain : d.open_chains) open_chains.push_back(Numbers(mesh, chain));
    nlohmann::json degenerate = nlohmann::json::array();
    for (int p : d.degenerate_polygons) {
      const int number = mesh.polygons[p].number;
      degenerate.push_back(number > 0 ? number : p + 1);
    }
    files.push_back({{"path", e.path},
                     {"nodes", mesh.nodes.size()},
                     {"polygons", mesh.polygons.size()},
                     {"loops", loops},
                     {"diagnostics",
                      {{"non_manifold_sides", non_manifold},
                       {"open_chains", open_chains},
                       {"pinch_nodes", Numbers(mesh, d.pinch_nodes)},
                       {"degenerate_polygons", degenerate},
                       {"unreferenced_nodes", Numbers(mesh, d.unreferenced_nodes)}}}});
  }
  return nlohmann::json{{"units", "m"}, {"files", files}}.dump(2) + "\n";
}

std::string CentroidsTable(const std::vector<CentroidsEntry>& entries) {
  std::string out;
  char line[256];
  for (const auto& e : entries) {
    const Mesh& mesh = *e.mesh;
    std::snprintf(line, sizeof line, "%s: %zu nodes, %zu polygons, %zu loops\n", e.path.c_str(),
                  mesh.nodes.size(), mesh.polygons.size(), e.loops.loops.size());
    out += line;
    if (!e.loops.loops.empty()) {
      out +=
          "  loop  nodes   length [m]   centroid x      y         z  [m]   planarity [m]  width "
          "min/mean/max [m]\n";
    }
    for (std::size_t i = 0; i < e.loops.loops.size(); ++i) {
      const EdgeLoop& l = e.loops.loops[i];
      std::snprintf(line, sizeof line,
                    "  %4zu %6zu %12.6f %10.6f %9.6f %9.6f %13.2e   %.4f/%.4f/%.4f\n", i + 1,
                    l.nodes.size(), l.length, l.centroid.x(), l.centroid.y(), l.centroid.z(),
                    l.planarity_rms, l.widths.min, l.widths.mean, l.widths.max);
      out += line;
    }
    const MeshDiagnostics& d = e.loops.diagnostics;
    // Each problem by the file's node (or element) numbers, the first few of them.
    auto list = [&](const char* what, const std::vector<std::string>& items) {
      if (items.empty()) return;
      out += "  warning: " + std::to_string(items.size()) + " " + what + ":";
      for (std::size_t k = 0; k < items.size() && k < 8; ++k) out += " " + items[k];
      if (items.size() > 8) out += " ...";
      out += "\n";
    };
    auto node_items = [&](const std::vector<int>& indices) {
      std::vector<std::string> items;
      for (int i : indices) items.push_back(std::to_string(mesh.NumberOf(i)));
      return items;
    };
    std::vector<std::string> sides, chains, degenerate;
    for (auto [a, b] : d.non_manifold_sides) {
      sides.push_back(std::to_string(mesh.NumberOf(a)) + "-" + std::to_string(mesh.NumberOf(b)));
    }
    for (const auto& chain : d.open_chains) {
      chains.push_back(std::to_string(mesh.NumberOf(chain.front())) + ".." +
                       std::to_string(mesh.NumberOf(chain.back())));
    }
    for (int p : d.degenerate_polygons) {
      const int number = mesh.polygons[p].number;
      degenerate.push_back(std::to_string(number > 0 ? number : p + 1));
    }
    list("non-manifold sides (used by more than two polygons), nodes", sides);
    list("open boundary chains, from..to nodes", chains);
    list("pinch nodes (split between loops)", node_items(d.pinch_nodes));
    list("degenerate polygons, elements", degenerate);
    list("unreferenced nodes", node_items(d.unreferenced_nodes));
  }
  return out;
}

}  // namespace mannequin
