// The plugin behind io/render/draw_plugin.h, the only code of the CLI's that links OpenCV core
// and imgproc. Loaded with dlopen by the first render of a process. Each entry wraps the image's
// pixels in a cv::Mat header (no copy) and makes the OpenCV call its table entry names.
#include <opencv2/imgproc.hpp>
#include <vector>

#include "io/render/draw_plugin.h"

namespace {

using mannequin::Bgr;
using mannequin::Image;
using mannequin::PixelPoint;
using mannequin::Stroke;

cv::Mat Wrap(Image& image) {
  return cv::Mat(image.height(), image.width(), CV_8UC3, image.data(), image.stride());
}
cv::Point Point(PixelPoint p) { return {p.x, p.y}; }
cv::Scalar Colour(Bgr c) { return cv::Scalar(c.b, c.g, c.r); }
int LineType(Stroke stroke) { return stroke == Stroke::kSmooth ? cv::LINE_AA : cv::LINE_8; }

void Line(Image& image, PixelPoint from, PixelPoint to, Bgr colour, int thickness, Stroke stroke) {
  cv::Mat mat = Wrap(image);
  cv::line(mat, Point(from), Point(to), Colour(colour), thickness, LineType(stroke));
}

void Circle(Image& image, PixelPoint centre, int radius, Bgr colour, int thickness, Stroke stroke) {
  cv::Mat mat = Wrap(image);
  cv::circle(mat, Point(centre), radius, Colour(colour), thickness, LineType(stroke));
}

void Rectangle(Image& image, PixelPoint corner, PixelPoint opposite, Bgr colour, int thickness) {
  cv::Mat mat = Wrap(image);
  cv::rectangle(mat, Point(corner), Point(opposite), Colour(colour), thickness, cv::LINE_8);
}

void TiltedCross(Image& image, PixelPoint centre, int size, Bgr colour, int thickness) {
  cv::Mat mat = Wrap(image);
  cv::drawMarker(mat, Point(centre), Colour(colour), cv::MARKER_TILTED_CROSS, size, thickness,
                 cv::LINE_8);
}

void Polyline(Image& image, const PixelPoint* points, int count, Bgr colour, int thickness,
              Stroke stroke) {
  std::vector<cv::Point> line;
  line.reserve(count);
  for (int i = 0; i < count; ++i) line.push_back(Point(points[i]));
  cv::Mat mat = Wrap(image);
  cv::polylines(mat, line, false, Colour(colour), thickness, LineType(stroke));
}

void Text(Image& image, const char* text, PixelPoint origin, double scale, Bgr colour) {
  cv::Mat mat = Wrap(image);
  cv::putText(mat, text, Point(origin), cv::FONT_HERSHEY_SIMPLEX, scale, Colour(colour), 1,
              cv::LINE_AA);
}

int TextWidth(const char* text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const mannequin::DrawPlugin*
mannequin_render_plugin() {
  static const mannequin::DrawPlugin plugin{mannequin::kDrawPluginVersion,
                                            &Line,
                                            &Circle,
                                            &Rectangle,
                                            &TiltedCross,
                                            &Polyline,
                                            &Text,
                                            &TextWidth};
  return &plugin;
}
