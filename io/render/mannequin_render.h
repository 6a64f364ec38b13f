// Rendered previews of a (posed) mannequin: two orthographic views side by side,
// front (camera on +x looking back, subject's left on the image's right) and side (camera on
// the subject's right, -y, so the facing direction +x points right), both with z up at one
// common scale. Polygons are flat shaded (ambient + two-sided Lambert with a light direction)
// and z-buffered; joint centres (filled dots) and alignment targets (crosses) are drawn on top
// of the body so hidden ones stay visible; a legend names the segment colours and markers, a
// caption gives the step. Also a contact sheet of several steps, a video, and a bar chart of
// alignment residuals. Lines, dots and text are drawn by OpenCV in the render plugin
// (draw_plugin.h, loaded by the first render); the polygons are rasterised here.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "body/mesh.h"
#include "io/mesh/segment_colours.h"
#include "io/render/image.h"

namespace mannequin {

// Marker colours, chosen outside the shaded palette so a test (or a viewer) can
// tell them from the body.
inline constexpr Bgr kJointMarkerBgr{255, 0, 255};   // magenta dot
inline constexpr Bgr kJointRimBgr{30, 30, 30};       // the dot's 1-px dark rim
inline constexpr Bgr kTargetMarkerBgr{0, 200, 255};  // amber cross
inline constexpr Bgr kBackgroundBgr{255, 255, 255};  // white

struct RenderPart {
  std::string name;            // legend label, e.g. "right_upper_arm"
  const Mesh* mesh = nullptr;  // world coordinates (scan axes)
  Rgb colour;                  // sRGB base colour
};

struct RenderScene {
  std::vector<RenderPart> parts;
  std::vector<Eigen::Vector3d> joint_centres;  // drawn as dots
  std::vector<Eigen::Vector3d> targets;        // alignment targets, drawn as crosses (optional)
  std::string caption;                         // e.g. "step 12"
  std::string joint_centres_label = "joint centre";  // legend text of the dots
  std::string targets_label = "alignment target";    // legend text of the crosses
  std::string others_label = "patches";              // legend text of the parts that are no segment
};

enum class RenderViews { kFrontAndSide, kFront, kSide };

struct RenderOptions {
  int width = 1200;                                // image width, pixels
  int height = 800;                                // image height, pixels
  RenderViews views = RenderViews::kFrontAndSide;  // which orthographic views
  bool legend = true;                              // legend strip on the right
  // Direction towards the light, scan axes (front, left, up); normalised when used.
  Eigen::Vector3d light_direction{0.6, -0.4, 0.7};
  double ambient = 0.3;           // share of the colour lit regardless of the light, 0..1
  double margin = 0.06;           // empty border around the body, share of the view size
  double pixels_per_metre = 0.0;  // common scale; 0: fit the scene into each view
  int marker_radius = 5;          // joint dot radius, pixels

  void Check() const;  // sizes >= 32 px, ambient in [0, 1], finite light, margin in [0, 0.4)
};

// Largest pixels-per-metre that fits every scene (each centred on its own bounds) into the
// views of `options`: gives a contact sheet or a video one common scale.
double FitScale(const std::vector<RenderScene>& scenes, const RenderOptions& options);

// The image of one scene.
Image RenderScene8(const RenderScene& scene, const RenderOptions& options);

// Where a world point lands in the image of RenderScene8 for the given view (0: first view,
// 1: second), in pixels (x right, y down); for tests and overlays.
Eigen::Vector2d ProjectToImage(const RenderScene& scene, const RenderOptions& options, int view,
                               const Eigen::Vector3d& p_in_world);

// A grid of the scenes (rows x columns chosen to suit the image's aspect), one scale for all,
// each cell captioned with its scene's caption; `options` gives the whole sheet's size.
Image RenderContactSheet(const std::vector<RenderScene>& scenes, const RenderOptions& options);

// PNG (png_encoder.h), written atomically. Throws Error when the image cannot be encoded.
void WritePng(const std::string& path, const Image& image);

// The codec WriteVideo uses for a file name's extension: "H.264" (.mp4, what browsers play;
// FFmpeg's libx264 on Debian), "VP9" (.webm, libvpx), "Motion JPEG" (.avi); "" for others.
std::string VideoCodecName(const std::string& path);

// `frame_count` frames of `size` (from `frame(i)`) through cv::VideoWriter
// (codec by VideoCodecName; H.264 and VP9 need an even width and height) in the video plugin
// (video_plugin.h, loaded on the first call), written to a temporary file beside `path` and
// renamed. Throws Error with a clear message when OpenCV has no usable encoder or backend for the
// extension, or the extension is neither. Frames are made one at a time, so long animations need
// little memory.
void WriteVideo(const std::string& path, int frame_count, const std::function<Image(int)>& frame,
                ImageSize size, double fps);

// Residual bar chart of an alignment report (SPEC 7: "joints": [{"name", "error"}], optional
// "rms", "max", "units"): one horizontal bar per joint, lengths in millimetres.
struct ResidualBar {
  std::string name;
  double error = 0.0;  // metres
};
struct ResidualChart {
  std::vector<ResidualBar> bars;
  double rms = -1.0;  // metres; < 0 when the report has none
  double max = -1.0;
  std::string units = "m";
};
// Parses the report JSON; `name` stands for the path in errors (missing keys, wrong types).
ResidualChart ParseResidualReport(const std::string& name, const std::string& json_text);
ResidualChart ReadResidualReport(const std::string& path);
Image RenderResidualChart(const ResidualChart& chart, int width, int height);

}  // namespace mannequin
