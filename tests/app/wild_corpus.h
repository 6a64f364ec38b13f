// A corpus of bodies as they come from the wild (issue 25), made at test time from the shared
// bodies (the MakeHuman base mesh, the SMPL man, the rigged glb) and the synthetic mannequin:
// each source turned into the variants real files have (units, up and facing axes, a mirror
// image; unwelded UV seams, triangulated, decimated, subdivided, with eye/teeth/nail pieces, a
// skin in two parts; knees and elbows slightly flexed, the glb's A-pose skinned to a T-pose)
// and written in a format the project reads (OBJ, PLY, glb, Collada, binary and ASCII STL, 3MF). A
// variant is then cut by `mannequin segment --mesh X --out D` alone and judged by what issue 25
// must reach.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "body/mesh.h"

namespace mannequin::testing {

enum class WildSource { kSynthetic, kSmpl, kMakeHuman, kGlb };
enum class WildFormat {
  kObj,
  kPly,
  kGlb,
  kDae,
  kStl,       // binary STL: each triangle's own three corners (a scanner's output)
  kStlAscii,  // ASCII STL ("solid ..."), named *.ascii.stl
  k3mf,       // 3MF (zipped XML, shared vertices), unit "millimeter" whatever the file's
};
enum class WildTopology {
  kAsIs,
  kTriangulated,   // every quad split along its first diagonal
  kUnweldedSeams,  // each face's corners duplicated along UV-island seams (glTF exporters)
  kDecimated,      // a low-poly figure of ~1500 triangles by shortest-side collapse (manifold)
  kClustered,      // 1-2k faces by vertex clustering (thin places pinched non-manifold)
  kSubdivided,     // one linear subdivision (4 faces per face)
  kWithPieces,     // separate eyes, teeth and nails beside the skin
  kSplitSkin,      // the skin as two parts (head, body) meeting at a seam at the neck
  kHairCards,      // open quads (hair cards) around the head beside the skin
  kDirty,          // a scan's flaws: faces repeated, some wound the other way, degenerate ones
};
enum class WildPose {
  kAsIs,
  kFlexed,  // knees and elbows bent ~10 deg (the arm's middle by its shape; the glb's rig)
  kTPose,   // the glb only: its upper arms raised 40 deg through its own skin weights
};
// The shapes a user brings that segment must refuse (exit 2, one line, < 1 s).
enum class WildRefusal { kNone, kOpenShell, kDress };

// How the file's coordinates relate to the body: `units` m, cm, mm, in, or "game" (the body
// 5.1 units tall, a unit nobody states); the file axes the body's up and front lie along; a
// mirror image (left and right swapped, the winding reversed); the body turned about its up
// axis (a scan of someone standing at an angle to the scanner) and far from the origin (a
// scanner's own coordinates).
struct WildFrame {
  std::string units = "m";
  std::string up = "y";
  std::string front = "z";
  bool mirrored = false;
  double yaw_deg = 0.0;                              // turned to its left about up
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // scan axes, metres
};

struct WildVariant {
  WildSource source = WildSource::kSynthetic;
  WildFrame frame;
  WildTopology topology = WildTopology::kAsIs;
  WildPose pose = WildPose::kAsIs;
  WildFormat format = WildFormat::kObj;
  WildRefusal refusal = WildRefusal::kNone;

  std::string Name() const;  // e.g. "smpl.cm.up-z.front-x.seams.flexed.glb"
  // What segment should do: refuse (a unit nobody states that makes no stature, an open
  // shell, a dress) or make a usable mannequin.
  bool ExpectRefusal() const;
};

// The source body in scan axes (x front, y left, z up), metres, welded into one surface:
// MakeHuman's `body` group, the SMPL man, the glb's bind pose, the synthetic mannequin.
// Cached; empty when shared data is missing.
const Mesh& WildSourceBody(WildSource source);
bool WildSourceAvailable(WildSource source);

// Writes the variant into `dir` and returns the file's path.
std::string WriteWildVariant(const WildVariant& variant, const std::string& dir);

// What `segment --mesh X --out D` (and, on request, align to CMU 131_01 frame 0) did.
struct WildOutcome {
  int exit_code = -1;
  double seconds = 0.0;               // segment's wall time
  std::string first_line;             // of stderr on a refusal; the first problem found otherwise
  std::string err;                    // segment's stderr (notes, warnings, the refusal)
  int stderr_lines = 0;               // lines segment wrote to stderr (a refusal: one)
  double stature = 0.0;               // FindScanJoints' stature of the written mannequin (m)
  bool loaded = false;                // the written directory passed align's check
  bool feet_forward = false;          // each foot's nodes in front (+x) of its ankle edge
  bool left_at_plus_y = false;        // every left_ joint at +y of the middle, right_ at -y
  bool loops_shared = false;          // every joint edge one closed loop shared by its two segments
  std::optional<double> rms_m;        // align's RMS when run
  std::vector<std::string> problems;  // what falls short of issue 25's "must reach"
};

// Segments the variant (written into `dir`) and judges it; align only when `align`; with
// `round_trip`, `landmarks` writes the estimate and `segment --landmarks` reads it back.
WildOutcome RunWildVariant(const WildVariant& variant, const std::string& dir, bool align,
                           bool round_trip = false);

// The representative sample the CI test runs (a few seconds) and the corpus run by hand (every
// source x format with each single change from the base frame, plus the refusals).
std::vector<WildVariant> WildSample();
std::vector<WildVariant> WildCrossProduct();

}  // namespace mannequin::testing
