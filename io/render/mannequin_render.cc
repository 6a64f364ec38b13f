#include "io/render/mannequin_render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/render/png_encoder.h"
#include "io/render/video_plugin.h"
#include "io/report/align_report_reader.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

constexpr int kCaptionBand = 26;  // pixels above the views for the caption and view names
const cv::Scalar kTextBgr(40, 40, 40);

struct Layout {
  int legend_width = 0;
  int view_count = 2;
  int view_width = 0;
  int view_top = 0;
  int view_height = 0;
};

Layout LayoutOf(const RenderOptions& options) {
  Layout layout;
  if (options.legend) {
    layout.legend_width = std::clamp(options.width / 5, 120, 220);
    if (options.width - layout.legend_width < 96) layout.legend_width = 0;
  }
  layout.view_count = options.views == RenderViews::kFrontAndSide ? 2 : 1;
  layout.view_width = (options.width - layout.legend_width) / layout.view_count;
  layout.view_top = options.height >= 160 ? kCaptionBand : 0;
  layout.view_height = options.height - layout.view_top;
  return layout;
}

bool IsSideView(const RenderOptions& options, int view) {
  return options.views == RenderViews::kSide ||
         (options.views == RenderViews::kFrontAndSide && view == 1);
}

// (horizontal image coordinate, vertical up, depth towards the camera) of a world point.
Eigen::Vector3d ViewCoordinates(bool side, const Eigen::Vector3d& p) {
  // Front: camera on +x looking along -x with z up: image right = +y, nearer = larger x.
  // Side: camera on -y looking along +y with z up: image right = +x, nearer = smaller y.
  return side ? Eigen::Vector3d(p.x(), p.z(), -p.y()) : Eigen::Vector3d(p.y(), p.z(), p.x());
}

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  void Add(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool Empty() const { return !(min.x() <= max.x()); }
};

Bounds SceneBounds(const RenderScene& scene) {
  Bounds bounds;
  for (const auto& part : scene.parts)
    for (const auto& p : part.mesh->nodes) bounds.Add(p);
  for (const auto& p : scene.joint_centres) bounds.Add(p);
  for (const auto& p : scene.targets) bounds.Add(p);
  if (bounds.Empty()) bounds.Add(Eigen::Vector3d::Zero());
  return bounds;
}

// Scale that fits `bounds` into one view of `options`.
double FitBounds(const Bounds& bounds, const RenderOptions& options) {
  const Layout layout = LayoutOf(options);
  double scale = std::numeric_limits<double>::infinity();
  for (int v = 0; v < layout.view_count; ++v) {
    const bool side = IsSideView(options, v);
    const double du = side ? bounds.max.x() - bounds.min.x() : bounds.max.y() - bounds.min.y();
    const double dz = bounds.max.z() - bounds.min.z();
    const double usable_w = layout.view_width * (1 - 2 * options.margin);
    const double usable_h = layout.view_height * (1 - 2 * options.margin);
    scale = std::min({scale, usable_w / std::max(du, 1e-6), usable_h / std::max(dz, 1e-6)});
  }
  return scale;
}

struct Projection {
  double scale = 1;
  double centre_u = 0, centre_z = 0;  // world view coordinates at the view's centre
  double pixel_x0 = 0, pixel_y0 = 0;  // the view's centre in pixels
  bool side = false;

  // Pixel (x right, y down) and depth (larger is nearer).
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d v = ViewCoordinates(side, p);
    return {pixel_x0 + scale * (v.x() - centre_u), pixel_y0 - scale * (v.y() - centre_z), v.z()};
  }
};

Projection ProjectionOf(const RenderScene& scene, const RenderOptions& options, int view) {
  const Layout layout = LayoutOf(options);
  const Bounds bounds = SceneBounds(scene);
  Projection projection;
  projection.side = IsSideView(options, view);
  projection.scale =
      options.pixels_per_metre > 0 ? options.pixels_per_metre : FitBounds(bounds, options);
  const Eigen::Vector3d lo = ViewCoordinates(projection.side, bounds.min);
  const Eigen::Vector3d hi = ViewCoordinates(projection.side, bounds.max);
  projection.centre_u = 0.5 * (lo.x() + hi.x());
  projection.centre_z = 0.5 * (bounds.min.z() + bounds.max.z());
  projection.pixel_x0 = layout.view_width * (view + 0.5);
  projection.pixel_y0 = layout.view_top + 0.5 * layout.view_height;
  return projection;
}

cv::Vec3b Shade(const Rgb& colour, double intensity) {
  auto channel = [&](double c) {
    return static_cast<unsigned char>(std::clamp(c * intensity * 255.0 + 0.5, 0.0, 255.0));
  };
  return {channel(colour.b), channel(colour.g), channel(colour.r)};
}

// Fills one triangle with a flat colour where it is nearer than the z-buffer. Pixel centres
// (x + 0.5, y + 0.5) inside the triangle (edge functions of one sign) are covered.
void RasteriseTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const cv::Vec3b& colour, const cv::Rect& clip, cv::Mat& image,
                       cv::Mat& depth) {
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(clip.x, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
  const int x1 = std::min(clip.x + clip.width - 1,
                          static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
  const int y0 = std::max(clip.y, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
  const int y1 = std::min(clip.y + clip.height - 1,
                          static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
  const double inv = 1.0 / area;
  // Barycentric weights are linear in the pixel centre (px, py): evaluated at the start of each
  // row, then stepped by their constant x derivatives.
  const double dw0_dx = (b.y() - c.y()) * inv;
  const double dw1_dx = (c.y() - a.y()) * inv;
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    const double px = x0 + 0.5;
    double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) * inv;
    double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) * inv;
    auto* row = image.ptr<cv::Vec3b>(y);
    auto* zrow = depth.ptr<float>(y);
    for (int x = x0; x <= x1; ++x, w0 += dw0_dx, w1 += dw1_dx) {
      const double w2 = 1.0 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const float z = static_cast<float>(w0 * a.z() + w1 * b.z() + w2 * c.z());
      if (z <= zrow[x]) continue;
      zrow[x] = z;
      row[x] = colour;
    }
  }
}

void DrawView(const RenderScene& scene, const RenderOptions& options, int view, cv::Mat& image) {
  const Layout layout = LayoutOf(options);
  const Projection project = ProjectionOf(scene, options, view);
  const cv::Rect clip(layout.view_width * view, layout.view_top, layout.view_width,
                      layout.view_height);
  cv::Mat depth(image.size(), CV_32F, cv::Scalar(-std::numeric_limits<float>::infinity()));
  const Eigen::Vector3d light = options.light_direction.normalized();
  std::vector<Eigen::Vector3d> projected;
  for (const RenderPart& part : scene.parts) {
    const Mesh& mesh = *part.mesh;
    projected.resize(mesh.nodes.size());
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) projected[i] = project(mesh.nodes[i]);
    for (const Polygon& polygon : mesh.polygons) {
      const auto& n = polygon.nodes;
      // Polygon normal: a quad's from its diagonals (its mean normal), a triangle's own.
      const Eigen::Vector3d unit =
          polygon.size == 4 ? Eigen::Vector3d((mesh.nodes[n[2]] - mesh.nodes[n[0]])
                                                  .cross(mesh.nodes[n[3]] - mesh.nodes[n[1]]))
                            : Eigen::Vector3d((mesh.nodes[n[1]] - mesh.nodes[n[0]])
                                                  .cross(mesh.nodes[n[2]] - mesh.nodes[n[0]]));
      const double length = unit.norm();
      // Two-sided Lambert: segments are open at their edges, so inner faces show through.
      const double lambert = length > 0 ? std::abs(unit.dot(light)) / length : 0.0;
      const cv::Vec3b colour =
          Shade(part.colour, options.ambient + (1 - options.ambient) * lambert);
      RasteriseTriangle(projected[n[0]], projected[n[1]], projected[n[2]], colour, clip, image,
                        depth);
      if (polygon.size == 4)
        RasteriseTriangle(projected[n[0]], projected[n[2]], projected[n[3]], colour, clip, image,
                          depth);
    }
  }
  // Markers on top of the body so that joint centres inside it stay visible.
  const int r = options.marker_radius;
  for (const auto& p : scene.targets) {
    const Eigen::Vector3d q = project(p);
    cv::drawMarker(image, cv::Point(int(std::floor(q.x())), int(std::floor(q.y()))),
                   cv::Scalar(kTargetMarkerBgr), cv::MARKER_TILTED_CROSS, 2 * r + 6, 2, cv::LINE_8);
  }
  for (const auto& p : scene.joint_centres) {
    const Eigen::Vector3d q = project(p);
    const cv::Point centre(int(std::floor(q.x())), int(std::floor(q.y())));
    cv::circle(image, centre, r + 1, cv::Scalar(kJointRimBgr), cv::FILLED, cv::LINE_8);
    cv::circle(image, centre, r, cv::Scalar(kJointMarkerBgr), cv::FILLED, cv::LINE_8);
  }
}

void PutText(cv::Mat& image, const std::string& text, cv::Point origin, double scale = 0.45) {
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, kTextBgr, 1, cv::LINE_AA);
}

void DrawLegend(const RenderScene& scene, const RenderOptions& options, cv::Mat& image) {
  const Layout layout = LayoutOf(options);
  if (layout.legend_width == 0) return;
  const int x = options.width - layout.legend_width + 8;
  int y = layout.view_top + 14;
  const int line = 17;
  auto room = [&] { return y + line < options.height; };
  // Canonical segments first, then the patches (any other part) as one entry, counted.
  std::vector<const RenderPart*> entries;
  const RenderPart* other = nullptr;
  int other_count = 0;
  for (const auto& part : scene.parts) {
    if (SegmentIndex(part.name)) {
      entries.push_back(&part);
    } else {
      if (!other) other = &part;
      ++other_count;
    }
  }
  // One font size that fits the longest label into the strip.
  double font = 0.45;
  for (const RenderPart* part : entries) {
    int baseline = 0;
    const int available = layout.legend_width - 28;
    const int w = cv::getTextSize(part->name, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).width;
    if (w > available) font = std::max(0.25, font * available / w);
  }
  for (const RenderPart* part : entries) {
    if (!room()) return;
    cv::rectangle(image, cv::Rect(x, y - 10, 14, 12), cv::Scalar(Shade(part->colour, 1.0)),
                  cv::FILLED);
    PutText(image, part->name, cv::Point(x + 20, y), font);
    y += line;
  }
  if (other && room()) {
    cv::rectangle(image, cv::Rect(x, y - 10, 14, 12), cv::Scalar(Shade(other->colour, 1.0)),
                  cv::FILLED);
    const std::string label = other_count > 1
                                  ? scene.others_label + " (" + std::to_string(other_count) + ")"
                                  : scene.others_label;
    PutText(image, label, cv::Point(x + 20, y), font);
    y += line;
  }
  y += 4;
  if (room() && !scene.joint_centres.empty()) {
    cv::circle(image, cv::Point(x + 7, y - 4), options.marker_radius, cv::Scalar(kJointMarkerBgr),
               cv::FILLED);
    PutText(image, scene.joint_centres_label, cv::Point(x + 20, y), font);
    y += line;
  }
  if (room() && !scene.targets.empty()) {
    cv::drawMarker(image, cv::Point(x + 7, y - 4), cv::Scalar(kTargetMarkerBgr),
                   cv::MARKER_TILTED_CROSS, 12, 2);
    PutText(image, scene.targets_label, cv::Point(x + 20, y), font);
  }
}

}  // namespace

void RenderOptions::Check() const {
  if (width < 32 || height < 32 || width > 16384 || height > 16384)
    throw Error(ErrorLocation{"", 0, "size"}, "width and height must be 32 to 16384 pixels");
  if (!(ambient >= 0 && ambient <= 1))
    throw Error(ErrorLocation{"", 0, "ambient"}, "must be between 0 and 1");
  if (!light_direction.allFinite() || light_direction.norm() == 0)
    throw Error(ErrorLocation{"", 0, "light direction"}, "must be a finite non-zero vector");
  if (!(margin >= 0 && margin < 0.4))
    throw Error(ErrorLocation{"", 0, "margin"}, "must be in [0, 0.4)");
  if (!(std::isfinite(pixels_per_metre) && pixels_per_metre >= 0))
    throw Error(ErrorLocation{"", 0, "scale"}, "must be finite and not negative");
  if (marker_radius < 1 || marker_radius > 100)
    throw Error(ErrorLocation{"", 0, "marker radius"}, "must be 1 to 100 pixels");
}

double FitScale(const std::vector<RenderScene>& scenes, const RenderOptions& options) {
  // Each scene is centred on its own bounds, so only the extents matter: fit the largest.
  double scale = std::numeric_limits<double>::infinity();
  for (const auto& scene : scenes) scale = std::min(scale, FitBounds(SceneBounds(scene), options));
  return std::isfinite(scale) ? scale : 1.0;
}

Eigen::Vector2d ProjectToImage(const RenderScene& scene, const RenderOptions& options, int view,
                               const Eigen::Vector3d& p_in_world) {
  const Eigen::Vector3d q = ProjectionOf(scene, options, view)(p_in_world);
  return {q.x(), q.y()};
}

cv::Mat RenderScene8(const RenderScene& scene, const RenderOptions& options) {
  options.Check();
  for (const auto& part : scene.parts) {
    if (part.mesh == nullptr) throw Error("render: part " + part.name + " has no mesh");
  }
  cv::Mat image(options.height, options.width, CV_8UC3, cv::Scalar(kBackgroundBgr));
  const Layout layout = LayoutOf(options);
  for (int v = 0; v < layout.view_count; ++v) DrawView(scene, options, v, image);
  if (layout.view_top > 0) {
    PutText(image, scene.caption, cv::Point(8, 18), 0.55);
    for (int v = 0; v < layout.view_count; ++v) {
      const char* name = IsSideView(options, v) ? "side (from the right)" : "front";
      // Centred under its view, smaller where the view is narrow (contact sheet cells).
      double scale = 0.4;
      int baseline = 0;
      int width = cv::getTextSize(name, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
      if (width > layout.view_width - 8) {
        scale *= std::max(0.5, (layout.view_width - 8.0) / width);
        width = cv::getTextSize(name, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
      }
      PutText(image, name,
              cv::Point(layout.view_width * v + std::max(2, (layout.view_width - width) / 2),
                        options.height - 8),
              scale);
    }
  }
  if (layout.view_count == 2) {
    cv::line(image, cv::Point(layout.view_width, layout.view_top),
             cv::Point(layout.view_width, options.height - 1), cv::Scalar(210, 210, 210));
  }
  DrawLegend(scene, options, image);
  return image;
}

cv::Mat RenderContactSheet(const std::vector<RenderScene>& scenes, const RenderOptions& options) {
  options.Check();
  if (scenes.empty()) throw Error("contact sheet: no steps to render");
  const int n = static_cast<int>(scenes.size());
  const int caption = options.height >= 160 ? kCaptionBand : 0;
  // The grid whose cells give the figures the largest common scale.
  int best_columns = 1;
  double best_scale = -1;
  RenderOptions cell = options;
  cell.views = RenderViews::kSide;
  cell.legend = false;
  for (int columns = 1; columns <= n; ++columns) {
    const int rows = (n + columns - 1) / columns;
    cell.width = options.width / columns;
    cell.height = (options.height - caption) / rows;
    if (cell.width < 32 || cell.height < 32) continue;
    const double scale = FitScale(scenes, cell);
    if (scale > best_scale) {
      best_scale = scale;
      best_columns = columns;
    }
  }
  if (best_scale < 0) throw Error("contact sheet: too many steps for the image size");
  const int rows = (n + best_columns - 1) / best_columns;
  cell.width = options.width / best_columns;
  cell.height = (options.height - caption) / rows;
  cell.pixels_per_metre = options.pixels_per_metre > 0 ? options.pixels_per_metre : best_scale;
  cv::Mat sheet(options.height, options.width, CV_8UC3, cv::Scalar(kBackgroundBgr));
  for (int i = 0; i < n; ++i) {
    const cv::Mat tile = RenderScene8(scenes[i], cell);
    const cv::Rect where((i % best_columns) * cell.width,
                         caption + (i / best_columns) * cell.height, cell.width, cell.height);
    tile.copyTo(sheet(where));
    cv::rectangle(sheet, where, cv::Scalar(215, 215, 215));
  }
  if (caption > 0) {
    PutText(sheet, std::to_string(n) + " steps, side view (from the right), one scale",
            cv::Point(8, 18), 0.55);
  }
  return sheet;
}

void WritePng(const std::string& path, const cv::Mat& image) {
  WriteStringAtomically(path, EncodePng(image));
}

namespace {

std::string LowerExtension(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  return extension;
}

}  // namespace

std::string VideoCodecName(const std::string& path) {
  const std::string extension = LowerExtension(path);
  if (extension == ".mp4") return "H.264";
  if (extension == ".webm") return "VP9";
  if (extension == ".avi") return "Motion JPEG";
  return "";
}

void WriteVideo(const std::string& path, int frame_count, const std::function<cv::Mat(int)>& frame,
                cv::Size size, double fps) {
  if (!(std::isfinite(fps) && fps > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "must be a finite number above 0");
  if (frame_count <= 0) throw Error(ErrorLocation{path, 0, ""}, "no steps to write");
  const fs::path target(path);
  const std::string extension = LowerExtension(path);
  int fourcc = 0;
  if (extension == ".mp4") {
    fourcc = FourCc('a', 'v', 'c', '1');  // H.264: what every browser plays in MP4
  } else if (extension == ".webm") {
    fourcc = FourCc('V', 'P', '9', '0');
  } else if (extension == ".avi") {
    fourcc = FourCc('M', 'J', 'P', 'G');
  } else {
    throw Error(ErrorLocation{path, 0, "video"}, "expected a .mp4, .webm or .avi file name");
  }
  if (extension != ".avi" && (size.width % 2 != 0 || size.height % 2 != 0))
    throw Error(ErrorLocation{path, 0, "video"},
                VideoCodecName(path) + " needs an even width and height, got " +
                    std::to_string(size.width) + " x " + std::to_string(size.height));
  WriteNamedFileAtomically(path, [&](const std::string& temporary) {
    std::unique_ptr<VideoSink> writer(LoadVideoPlugin().open(temporary, fourcc, fps, size));
    if (writer == nullptr) {
      throw Error(ErrorLocation{path, 0, "video"},
                  "OpenCV has no usable encoder for " + extension +
                      " on this system (its videoio backend, e.g. FFmpeg, is missing); write a "
                      "contact sheet (--sheet N) or try .avi (Motion JPEG)");
    }
    for (int i = 0; i < frame_count; ++i) {
      const cv::Mat image = frame(i);
      if (image.size() != size || image.type() != CV_8UC3) {
        writer->Close();
        throw Error(ErrorLocation{path, 0, "video"},
                    "frame " + std::to_string(i) + " has a different size than the video");
      }
      writer->Write(image);
    }
    writer->Close();
  });
}

ResidualChart ResidualChartOf(const AlignReportSummary& report) {
  ResidualChart chart;
  for (const AlignReportJoint& joint : report.joints)
    chart.bars.push_back({joint.name, joint.error});
  chart.rms = report.rms.value_or(-1.0);
  chart.max = report.max.value_or(-1.0);
  return chart;
}

ResidualChart ParseResidualReport(const std::string& name, const std::string& json_text) {
  return ResidualChartOf(ParseAlignReport(name, json_text));
}

ResidualChart ReadResidualReport(const std::string& path) {
  return ResidualChartOf(ReadAlignReport(path));
}

cv::Mat RenderResidualChart(const ResidualChart& chart, int width, int height) {
  if (width < 200 || height < 120 || width > 16384 || height > 16384)
    throw Error(ErrorLocation{"", 0, "size"}, "a residual chart needs at least 200 x 120 pixels");
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(kBackgroundBgr));
  const int top = 36, bottom = 30, label_width = std::min(160, width / 3), right = 80;
  const int n = static_cast<int>(chart.bars.size());
  const double slot = double(height - top - bottom) / n;
  double largest = std::max(chart.max, 0.0);
  for (const auto& bar : chart.bars) largest = std::max(largest, bar.error);
  if (largest <= 0) largest = 1e-3;
  const double span = width - label_width - right;
  auto x_of = [&](double error) { return label_width + span * error / largest; };
  std::ostringstream title;
  title.setf(std::ios::fixed);
  title.precision(2);
  title << "alignment residuals per joint (mm)";
  if (chart.rms >= 0) title << ", rms " << chart.rms * 1000;
  if (chart.max >= 0) title << ", max " << chart.max * 1000;
  PutText(image, title.str(), cv::Point(8, 22), 0.55);
  for (int i = 0; i < n; ++i) {
    const auto& bar = chart.bars[i];
    const int y0 = static_cast<int>(top + i * slot + 0.15 * slot);
    const int y1 = static_cast<int>(top + (i + 1) * slot - 0.15 * slot);
    const double scale = std::clamp(slot / 30.0, 0.3, 0.45);
    PutText(image, bar.name, cv::Point(6, (y0 + y1) / 2 + 5), scale);
    cv::rectangle(image, cv::Point(label_width, y0),
                  cv::Point(std::max(label_width + 1, int(x_of(bar.error))), std::max(y0 + 1, y1)),
                  cv::Scalar(180, 119, 31), cv::FILLED);
    std::ostringstream value;
    value.setf(std::ios::fixed);
    value.precision(2);
    value << bar.error * 1000;
    PutText(image, value.str(), cv::Point(int(x_of(bar.error)) + 4, (y0 + y1) / 2 + 5), scale);
  }
  if (chart.rms >= 0) {
    const int x = static_cast<int>(x_of(chart.rms));
    for (int y = top; y < height - bottom; y += 8)
      cv::line(image, cv::Point(x, y), cv::Point(x, std::min(y + 4, height - bottom)),
               cv::Scalar(40, 40, 200), 1);
    PutText(image, "rms", cv::Point(x - 10, height - bottom + 14), 0.4);
  }
  cv::line(image, cv::Point(label_width, top), cv::Point(label_width, height - bottom),
           cv::Scalar(60, 60, 60));
  return image;
}

}  // namespace mannequin
