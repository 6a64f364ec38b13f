#include "io/render/mannequin_render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/render/draw_plugin.h"
#include "io/render/png_encoder.h"
#include "io/render/video_plugin.h"
#include "io/report/align_report_reader.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

constexpr int kCaptionBand = 26;  // pixels above the views for the caption and view names
constexpr Bgr kTextBgr{40, 40, 40};

// The drawing calls (OpenCV in the render plugin, loaded by the first one).
const DrawPlugin& Draw() { return LoadDrawPlugin(); }

// A rectangle of pixels (x right, y down).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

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

Bgr Shade(const Rgb& colour, double intensity) {
  auto channel = [&](double c) {
    return static_cast<unsigned char>(std::clamp(c * intensity * 255.0 + 0.5, 0.0, 255.0));
  };
  return {channel(colour.b), channel(colour.g), channel(colour.r)};
}

// Fills one triangle with a flat colour where it is nearer than the z-buffer. Pixel centres
// (x + 0.5, y + 0.5) inside the triangle (edge functions of one sign) are covered.
void RasteriseTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       Bgr colour, const PixelRect& clip, Image& image, std::vector<float>& depth) {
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
    Bgr* row = image.row(y);
    float* zrow = depth.data() + static_cast<std::size_t>(y) * image.width();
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

void DrawView(const RenderScene& scene, const RenderOptions& options, int view, Image& image) {
  const Layout layout = LayoutOf(options);
  const Projection project = ProjectionOf(scene, options, view);
  const PixelRect clip{layout.view_width * view, layout.view_top, layout.view_width,
                       layout.view_height};
  std::vector<float> depth(static_cast<std::size_t>(image.width()) * image.height(),
                           -std::numeric_limits<float>::infinity());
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
      const Bgr colour = Shade(part.colour, options.ambient + (1 - options.ambient) * lambert);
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
    Draw().tilted_cross(image, {int(std::floor(q.x())), int(std::floor(q.y()))}, 2 * r + 6,
                        kTargetMarkerBgr, 2);
  }
  for (const auto& p : scene.joint_centres) {
    const Eigen::Vector3d q = project(p);
    const PixelPoint centre{int(std::floor(q.x())), int(std::floor(q.y()))};
    Draw().circle(image, centre, r + 1, kJointRimBgr, kFilled, Stroke::kSharp);
    Draw().circle(image, centre, r, kJointMarkerBgr, kFilled, Stroke::kSharp);
  }
}

void PutText(Image& image, const std::string& text, PixelPoint origin, double scale = 0.45) {
  Draw().text(image, text.c_str(), origin, scale, kTextBgr);
}

int TextWidth(const std::string& text, double scale) {
  return Draw().text_width(text.c_str(), scale);
}

void DrawLegend(const RenderScene& scene, const RenderOptions& options, Image& image) {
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
    const int available = layout.legend_width - 28;
    const int w = TextWidth(part->name, font);
    if (w > available) font = std::max(0.25, font * available / w);
  }
  for (const RenderPart* part : entries) {
    if (!room()) return;
    DrawRectangle(image, x, y - 10, 14, 12, Shade(part->colour, 1.0), kFilled);
    PutText(image, part->name, {x + 20, y}, font);
    y += line;
  }
  if (other && room()) {
    DrawRectangle(image, x, y - 10, 14, 12, Shade(other->colour, 1.0), kFilled);
    const std::string label = other_count > 1
                                  ? scene.others_label + " (" + std::to_string(other_count) + ")"
                                  : scene.others_label;
    PutText(image, label, {x + 20, y}, font);
    y += line;
  }
  y += 4;
  if (room() && !scene.joint_centres.empty()) {
    Draw().circle(image, {x + 7, y - 4}, options.marker_radius, kJointMarkerBgr, kFilled,
                  Stroke::kSharp);
    PutText(image, scene.joint_centres_label, {x + 20, y}, font);
    y += line;
  }
  if (room() && !scene.targets.empty()) {
    Draw().tilted_cross(image, {x + 7, y - 4}, 12, kTargetMarkerBgr, 2);
    PutText(image, scene.targets_label, {x + 20, y}, font);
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

Image RenderScene8(const RenderScene& scene, const RenderOptions& options) {
  options.Check();
  for (const auto& part : scene.parts) {
    if (part.mesh == nullptr) throw Error("render: part " + part.name + " has no mesh");
  }
  Image image(options.width, options.height, kBackgroundBgr);
  const Layout layout = LayoutOf(options);
  for (int v = 0; v < layout.view_count; ++v) DrawView(scene, options, v, image);
  if (layout.view_top > 0) {
    PutText(image, scene.caption, {8, 18}, 0.55);
    for (int v = 0; v < layout.view_count; ++v) {
      const char* name = IsSideView(options, v) ? "side (from the right)" : "front";
      // Centred under its view, smaller where the view is narrow (contact sheet cells).
      double scale = 0.4;
      int width = TextWidth(name, scale);
      if (width > layout.view_width - 8) {
        scale *= std::max(0.5, (layout.view_width - 8.0) / width);
        width = TextWidth(name, scale);
      }
      PutText(image, name,
              {layout.view_width * v + std::max(2, (layout.view_width - width) / 2),
               options.height - 8},
              scale);
    }
  }
  if (layout.view_count == 2) {
    Draw().line(image, {layout.view_width, layout.view_top},
                {layout.view_width, options.height - 1}, Bgr{210, 210, 210}, 1, Stroke::kSharp);
  }
  DrawLegend(scene, options, image);
  return image;
}

Image RenderContactSheet(const std::vector<RenderScene>& scenes, const RenderOptions& options) {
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
  Image sheet(options.width, options.height, kBackgroundBgr);
  for (int i = 0; i < n; ++i) {
    const Image tile = RenderScene8(scenes[i], cell);
    const int x = (i % best_columns) * cell.width;
    const int y = caption + (i / best_columns) * cell.height;
    sheet.Paste(tile, x, y);
    DrawRectangle(sheet, x, y, cell.width, cell.height, Bgr{215, 215, 215}, 1);
  }
  if (caption > 0) {
    PutText(sheet, std::to_string(n) + " steps, side view (from the right), one scale", {8, 18},
            0.55);
  }
  return sheet;
}

void WritePng(const std::string& path, const Image& image) {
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

void WriteVideo(const std::string& path, int frame_count, const std::function<Image(int)>& frame,
                ImageSize size, double fps) {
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
      const Image image = frame(i);
      if (image.size() != size) {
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

Image RenderResidualChart(const ResidualChart& chart, int width, int height) {
  if (width < 200 || height < 120 || width > 16384 || height > 16384)
    throw Error(ErrorLocation{"", 0, "size"}, "a residual chart needs at least 200 x 120 pixels");
  Image image(width, height, kBackgroundBgr);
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
  PutText(image, title.str(), {8, 22}, 0.55);
  for (int i = 0; i < n; ++i) {
    const auto& bar = chart.bars[i];
    const int y0 = static_cast<int>(top + i * slot + 0.15 * slot);
    const int y1 = static_cast<int>(top + (i + 1) * slot - 0.15 * slot);
    const double scale = std::clamp(slot / 30.0, 0.3, 0.45);
    PutText(image, bar.name, {6, (y0 + y1) / 2 + 5}, scale);
    Draw().rectangle(image, {label_width, y0},
                     {std::max(label_width + 1, int(x_of(bar.error))), std::max(y0 + 1, y1)},
                     Bgr{180, 119, 31}, kFilled);
    std::ostringstream value;
    value.setf(std::ios::fixed);
    value.precision(2);
    value << bar.error * 1000;
    PutText(image, value.str(), {int(x_of(bar.error)) + 4, (y0 + y1) / 2 + 5}, scale);
  }
  if (chart.rms >= 0) {
    const int x = static_cast<int>(x_of(chart.rms));
    for (int y = top; y < height - bottom; y += 8)
      Draw().line(image, {x, y}, {x, std::min(y + 4, height - bottom)}, Bgr{40, 40, 200}, 1,
                  Stroke::kSharp);
    PutText(image, "rms", {x - 10, height - bottom + 14}, 0.4);
  }
  Draw().line(image, {label_width, top}, {label_width, height - bottom}, Bgr{60, 60, 60}, 1,
              Stroke::kSharp);
  return image;
}

}  // namespace mannequin
