// Writing a rigid animation (retarget/animator.h) to disk in one of four layouts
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
#include "io/mesh/gltf.h"
#include "retarget/animator.h"

namespace mannequin {

// The meshes an animation moves: the 15 segments of a mannequin directory, then every `*.seg`
// of an optional patches directory (by file name; the part name is the file stem). Each is in
// world coordinates (R * x + t applied, then R = I, t = 0), driven by its own control points.
struct AnimationParts {
  std::vector<std::string> names;
  std::vector<BodySegment> segments;
  std::vector<std::vector<Eigen::Vector3d>> nodes;  // copies for AnimatedPart's spans
};

// Throws Error on a missing/bad segment file or a patch named like a segment (or another patch).
AnimationParts LoadAnimationParts(const std::string& mannequin_directory,
                                  const std::string& patches_directory = "");
// The parts of a legacy control file (SPEC 4.2): its segment list (part name = file stem), or,
// when it lists none, `mannequin_directory` (+ patches); then the control file's rigid
// transform applied to every part (after each file's own R, t). Throws Error on a name used
// twice, an unreadable file, or a control file without segments and no mannequin directory.
AnimationParts LoadControlParts(const std::string& control_path,
                                const std::string& mannequin_directory = "",
                                const std::string& patches_directory = "");

// Views into `parts` for RigidAnimator (they must outlive the returned vector's use).
std::vector<AnimatedPart> ToAnimatedParts(const AnimationParts& parts);

// Feet on the floor (`--floor auto|keep`, every animated output): the motion and the parts are
// moved along scan z (glTF y) so that the floor is at z = 0, where viewers and simulators put
// their ground. The floor is the capture's own when the data's sidecar states one (`floor_z`,
// mocap: io/mocap/capture_floor.h) and no sole goes below it over the motion; otherwise the
// lowest sole (node of a foot segment, or of any part when there is no foot) over the whole
// motion, whatever frames are used, so that every output of one motion (glb, OBJ, PLY, PC2,
// render, clearance) shares one floor. The soles do go below a capture's floor: each foot rides
// rigidly with its shank's three-point frame (SPEC 3), so its toes dip when the ankle flexes
// (the fixture mannequin through the CMU walk: 48 mm; a cloth scene's ground would cut them).
enum class FloorMode {
  kAuto,  // the capture's floor, else the lowest sole
  kKeep,  // the data's heights as they are
};
FloorMode ParseFloorMode(std::string_view text);  // "auto" or "keep"; else an Error

struct FloorShift {
  double shift_z = 0.0;              // m, added to every height (scan z)
  std::string from = "kept";         // "capture floor", "lowest sole" or "kept"
  double lowest_sole_z = 0.0;        // m, the lowest sole over the motion after the shift
  double under_capture_floor = 0.0;  // m, how far the soles went below the capture's floor
};

// `animation` as the outputs use it: its rest step (default: its first frame) poses the parts;
// the frames and stride are widened to the whole motion (the used ones when another frame is
// degenerate). Throws what RigidAnimator throws.
FloorShift ChooseFloorShift(const AnimationParts& parts, const ControlPointSeries& data,
                            const AnimationOptions& animation, FloorMode mode);
// Adds shift.shift_z to the z of every control point, part node and the data's floor_z.
void ApplyFloorShift(const FloorShift& shift, AnimationParts& parts, ControlPointSeries& data);

enum class AnimationFormat { kSeg, kObj, kPly, kGltf };

// "seg", "obj", "ply", "gltf" (also "glb"); anything else is an Error naming the field.
AnimationFormat ParseAnimationFormat(std::string_view text);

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

// `parts` are the animator's parts in its order (same node counts), each in world coordinates
// at the first used step (R = I, t = 0): they give names, polygons, node numbers, titles,
// control points and misc lines (names come from the animator). `out` is a directory (created when
// missing), or for gltf also a `.glb` path.
AnimationExportSummary WriteAnimation(const std::string& out, const RigidAnimator& animator,
                                      const std::vector<BodySegment>& parts,
                                      const AnimationExportOptions& options = {});

// "frame_0042" for data frame 42 of a motion whose last frame is `last_frame` (at least 4
// digits, as many as the last frame needs).
std::string AnimationFrameName(int frame, int last_frame);

// The glTF clip of an animation (scan axes; io/mesh/gltf.h rotates to glTF's): one joint per
// frame group, the SPEC 3 groups in their body hierarchy (pelvis the root; torso and upper
// legs on it; upper arms on the torso; lower limbs on the upper), other groups roots; every
// part a mesh in its group's frame coordinates. `meshes` receives the part meshes the clip
// points into.
GltfAnimation MakeGltfAnimation(const RigidAnimator& animator,
                                const std::vector<BodySegment>& parts, double rate_hz,
                                std::vector<Mesh>& meshes);

}  // namespace mannequin
