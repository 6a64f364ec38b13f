// Node velocities (and accelerations) of an animation for a contact model (docs/contact.md),
// written beside what WriteAnimation (io/mesh/animation_export.h) wrote:
//
//   point caches, always: DIR/positions.pc2, DIR/velocities.pc2 (+ DIR/accelerations.pc2)
//     (io/mesh/point_cache.h layout; one sample per used step, start frame = the first used
//     data step, sample rate = the stride). DIR is OUT, or the .glb's folder for gltf.
//   text sidecars, for seg: OUT/step_NNNN/<part>.vel; for obj and ply: OUT/step_NNNN.vel.
//     '#' header lines (data step, rate, units), then one line per node in the step file's
//     vertex order: `part node vx vy vz [ax ay az]` (node = the number in the part's segment
//     file, m/s and m/s^2, scan axes, 6 decimals).
// The node order is the frames' (parts in order, nodes in file order) everywhere, the order
// of the first frame's files. Each step is posed and its rates taken as it is written
// (io/mesh/animation_frames.h).
#pragma once

#include <string>
#include <vector>

#include "body/segment.h"
#include "io/mesh/animation_export.h"
#include "io/mesh/animation_frames.h"

namespace mannequin {

struct NodeRatesExportOptions {
  AnimationFormat format = AnimationFormat::kGltf;  // the layout the positions were written in
  bool sidecars = true;       // text sidecars beside seg/obj/ply steps (not for gltf)
  bool show_progress = true;  // progress bar on a terminal
};

// `parts` as for WriteAnimation. Returns the files written (appended to a summary).
AnimationExportSummary WriteNodeRates(const std::string& out, const AnimationFrames& frames,
                                      const NodeRateFrames& rates,
                                      const std::vector<BodySegment>& parts,
                                      const NodeRatesExportOptions& options = {});

}  // namespace mannequin
