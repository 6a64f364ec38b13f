#pragma once
// Lines, circles, rectangles, markers and Hershey text through OpenCV's imgproc, which lives in
// a plugin (io/render/draw/) loaded by the first render of a process. Why: linking OpenCV core
// and imgproc makes every process map them and what they pull in (OpenGL, X11, ...), ~12 ms of
// CPU at each start of the CLI (bench/README.md, "Issue 27: the `centroids` command"), whatever
// the command, and a batch starts the CLI once per step. The rasteriser, layout and PNG encoder
// need no OpenCV and stay in io_render.
//
// Each entry draws into `image` exactly as the OpenCV call named beside it does (same
// arguments, shift 0), so pictures are unchanged by the move.

#include "io/render/image.h"

namespace mannequin {

struct PixelPoint {
  int x = 0;  // pixels, right
  int y = 0;  // pixels, down
};

// OpenCV's line types: kSharp cv::LINE_8, kSmooth cv::LINE_AA.
enum class Stroke { kSharp, kSmooth };

// Thickness that fills a circle or rectangle (cv::FILLED).
inline constexpr int kFilled = -1;

// The plugin's table; its one exported symbol, mannequin_render_plugin(), returns it. Bump the
// version when the layout changes, so a stale plugin beside a new binary is refused, not misread.
inline constexpr int kDrawPluginVersion = 1;
struct DrawPlugin {
  int version = kDrawPluginVersion;
  // cv::line
  void (*line)(Image& image, PixelPoint from, PixelPoint to, Bgr colour, int thickness,
               Stroke stroke) = nullptr;
  // cv::circle
  void (*circle)(Image& image, PixelPoint centre, int radius, Bgr colour, int thickness,
                 Stroke stroke) = nullptr;
  // cv::rectangle between two opposite corners (both drawn), LINE_8
  void (*rectangle)(Image& image, PixelPoint corner, PixelPoint opposite, Bgr colour,
                    int thickness) = nullptr;
  // cv::drawMarker with cv::MARKER_TILTED_CROSS, LINE_8
  void (*tilted_cross)(Image& image, PixelPoint centre, int size, Bgr colour,
                       int thickness) = nullptr;
  // cv::polylines of one open polyline of `count` points
  void (*polyline)(Image& image, const PixelPoint* points, int count, Bgr colour, int thickness,
                   Stroke stroke) = nullptr;
  // cv::putText, FONT_HERSHEY_SIMPLEX, thickness 1, LINE_AA; `origin` is the baseline's left end
  void (*text)(Image& image, const char* text, PixelPoint origin, double scale,
               Bgr colour) = nullptr;
  // The width cv::getTextSize gives `text` as `text` draws it, pixels
  int (*text_width)(const char* text, double scale) = nullptr;
};

// The loaded plugin. Looks, in order, at $MANNEQUIN_RENDER_PLUGIN, under
// <executable>/../lib/mannequin/ (an installed CLI, even in a moved prefix), in this build tree
// and under the configured install prefix; when none loads, this and every later call throw a
// one-line Error naming every place it looked.
const DrawPlugin& LoadDrawPlugin();

// cv::rectangle of a cv::Rect(x, y, width, height) through the plugin: the corners (x, y) and
// (x + width - 1, y + height - 1), nothing when it is empty.
void DrawRectangle(Image& image, int x, int y, int width, int height, Bgr colour, int thickness);

}  // namespace mannequin
