// BVH (Biovision hierarchy) motion files: HIERARCHY with ROOT/JOINT/End Site, OFFSET and
// per-joint CHANNELS in any order, then MOTION with the frame count, frame time and one line
// of channel values per frame. The reader composes every joint's world transform per frame
// and returns the world positions (joints and End Sites) as a MocapRecording.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "retarget/mocap_recording.h"

namespace mannequin {

struct BvhReadOptions {
  std::string units;             // unit name recorded in the recording ("" = not declared)
  double metres_per_unit = 0.0;  // scale to metres; 0 = unknown (a joint map declares it)
  double rate_hz = 0.0;          // frame rate overriding Frame Time (0 = the file's)
};

// Labels: every joint in hierarchy order, each End Site as "<parent>_end" right after its
// parent's subtree. Rotation channels are degrees and compose in the order listed
// (R = R_first * R_second * R_third); a position channel gives that component of the joint's
// translation from its parent in place of its OFFSET (as Blender and Assimp read it; a root
// with absolute positions ignores its OFFSET). orientations hold world_from_joint per frame
// (an End Site takes its parent's); parents the hierarchy (-1 for a ROOT). Throws Error{file, line,
// field}. Lenient where real files are (as Assimp and Blender are), with a warning appended to
// `warnings` when not null: a frame count that disagrees with the frame lines (more lines:
// the declared count is read; fewer: those present). Frame Time 0 or missing is an error
// unless options.rate_hz gives the rate. Joint names may hold spaces (the rest of the line).
MocapRecording ReadBvhFile(const std::string& path, const BvhReadOptions& options = {},
                           std::vector<std::string>* warnings = nullptr);
MocapRecording ParseBvh(const std::string& name, std::string_view text,
                        const BvhReadOptions& options = {},
                        std::vector<std::string>* warnings = nullptr);

}  // namespace mannequin
