// Writing a rigid animation to disk, each step posed as it is written (io/mesh/animation_frames.h;
// the workflows drive retarget's animator through it), in one of four layouts
// (`mannequin animate --format`):
//
//   seg   OUT/frame_0000/<part>.seg ...  one folder per used frame, one legacy segment file
//         (SPEC 4.1) per part, R = I, t = 0, nodes at that frame, same numbers, elements and
//         control points as the input part.
//   obj   OUT/frame_0000.obj ...         one Wavefront OBJ per used frame; every part is its
//         own `o`/`g` object; coordinates in metres with 1e-6 m (micrometre) resolution.
//   ply   OUT/frame_0000.ply ...         one binary little-endian PLY per used frame, all parts
//         merged (PLY has no groups; the part order is that of the input).
//   gltf  OUT/mannequin.glb (or OUT itself when it ends in .glb), +Y up, metres, normals
//         (io/mesh/gltf.h): either every part as a mesh stored once in its group's
//         three-point-frame coordinates under its own node, moved by one keyframe per used
//         frame (E(k)^T, O(k)); or one skinned mesh whose skeleton has a joint per group.
//         Keyframe k lies at (data frame(k) - data frame(0)) / rate, so the clip lasts as
//         long as the capture whatever the stride.
//
// Files carry the data frame's own index (SPEC 7.1: `frame_0010.obj` is data frame 10, also
// with --stride or --frames), zero-padded to at least 4 digits. Every file is written
// atomically; frames are all checked when the animator is built, so a bad input fails before
// anything is written.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "body/segment.h"
#include "io/mesh/animation_frames.h"
#include "io/mesh/gltf.h"

namespace mannequin {

// `--floor auto|keep` (registered by workflows/floor_fields.h) and how far a motion was moved
// to stand on the floor (workflows/animation_parts.h chooses it; the glb's extras state it).
enum class FloorMode {
  kAuto,  // the capture's floor, else the lowest sole
  kKeep,  // the data's heights as they are
};

struct FloorShift {
  double shift_z = 0.0;              // m, added to every height (scan z)
  std::string from = "kept";         // "capture floor", "lowest sole" or "kept"
  double lowest_sole_z = 0.0;        // m, the lowest sole over the motion after the shift
  double under_capture_floor = 0.0;  // m, how far the soles went below the capture's floor
};

// One line: how far the motion was moved to stand on z = 0 and where its lowest sole is,
// "floor: lowest sole, shifted 0.01 m along z; lowest sole over the motion at z = 0 m\n".
std::string FloorShiftText(const FloorShift& floor);

enum class AnimationFormat { kSeg, kObj, kPly, kGltf };

struct AnimationExportOptions {
  AnimationFormat format = AnimationFormat::kGltf;  // output layout (see above)
  double rate_hz = 100.0;  // data frames per second (the data's own rate, or --fps)
  GltfLayout gltf_layout = GltfLayout::kNodePerPart;  // gltf: a node per part, or skinned
  FloorShift floor;           // gltf: the shift already applied, stated in the glb's extras
  bool show_progress = true;  // progress bar on a terminal (never when stderr is not a tty)

  void Check() const;  // rate_hz finite and > 0
};

struct AnimationExportSummary {
  int steps = 0;                   // used steps written
  std::vector<std::string> files;  // every file written, in order
  std::uintmax_t bytes = 0;        // total size written
};

// `parts` are the frames' parts in their order (same node counts), each in world coordinates
// at the first used step (R = I, t = 0): they give names, polygons, node numbers, titles,
// control points and misc lines (names come from the frames). `out` is a directory (created when
// missing), or for gltf also a `.glb` path.
AnimationExportSummary WriteAnimation(const std::string& out, const AnimationFrames& frames,
                                      const std::vector<BodySegment>& parts,
                                      const AnimationExportOptions& options = {});

// The .glb a gltf animation goes to: `out` itself when it ends in .glb, else OUT/mannequin.glb.
std::string AnimationGlbPath(const std::string& out);

// "frame_0042" for data frame 42 of a motion whose last frame is `last_frame` (at least 4
// digits, as many as the last frame needs).
std::string AnimationFrameName(int frame, int last_frame);

// The glTF clip of an animation (scan axes; io/mesh/gltf.h rotates to glTF's): one joint per
// frame group, the SPEC 3 groups in their body hierarchy (pelvis the root; torso and upper
// legs on it; upper arms on the torso; lower limbs on the upper), other groups roots; every
// part a mesh in its group's frame coordinates. `meshes` receives the part meshes the clip
// points into.
GltfAnimation MakeGltfAnimation(const AnimationFrames& frames,
                                const std::vector<BodySegment>& parts, double rate_hz,
                                std::vector<Mesh>& meshes);

}  // namespace mannequin
