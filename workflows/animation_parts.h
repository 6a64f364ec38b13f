// What the animated commands (animate, render, clearance, retarget) move and how they
// stand it on the floor: the parts of a mannequin (and its patches, or of a legacy control
// file) in world coordinates, and the floor shift every output of one motion shares. The files
// they are written to are io/mesh/animation_export.h's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/segment.h"
#include "io/mesh/animation_export.h"
#include "retarget/animator.h"
#include "workflows/workflow.h"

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
// mocap: workflows/capture_floor.h) and no sole goes below it over the motion; otherwise the
// lowest sole (node of a foot segment, or of any part when there is no foot) over the whole
// motion, whatever frames are used, so that every output of one motion (glb, OBJ, PLY, PC2,
// render, clearance) shares one floor. The soles do go below a capture's floor: each foot rides
// rigidly with its shank's three-point frame (SPEC 3), so its toes dip when the ankle flexes
// (the fixture mannequin through the CMU walk: 48 mm; a cloth scene's ground would cut them).
// (FloorMode and FloorShift are io/mesh/animation_export.h's: the glb states them.)

// `animation` as the outputs use it: its rest step (default: its first frame) poses the parts;
// the frames and stride are widened to the whole motion (the used ones when another frame is
// degenerate). Throws what RigidAnimator throws.
FloorShift ChooseFloorShift(const AnimationParts& parts, const ControlPointSeries& data,
                            const AnimationOptions& animation, FloorMode mode);
// Adds shift.shift_z to the z of every control point, part node and the data's floor_z.
void ApplyFloorShift(const FloorShift& shift, AnimationParts& parts, ControlPointSeries& data);

// Frames per second of a motion's outputs: `fps` when > 0 (--fps), else the data's own rate.
// Data without a rate (a legacy data file without its sidecar) fall back to `fallback_hz`,
// with a note.
double MotionRate(double fps, const ControlPointSeries& data, const std::string& data_path,
                  const WorkflowLog& log, double fallback_hz = 100.0);

// The data frame the parts are posed in (--rest-frame; the frame `align --frame` fitted): sets
// `animation.rest_step` when `rest` is given, checked against the data's `steps`.
void SetRestStep(AnimationOptions& animation, std::optional<int> rest, int steps);

}  // namespace mannequin
