// The SVG figures of traced curves: boundary.svg, slices.svg and singularities.svg.
#include "output/boundary_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "output/svg_figure.hpp"

namespace frontier::output {

namespace {

using nlohmann::json;

constexpr const char* kOuter = "#0b2e59";
constexpr const char* kInterior = "#7a7a7a";
constexpr const char* kParallel = "#c0392b";
constexpr const char* kRegion = "#d6e6f5";
constexpr const char* kBifurcation = "#e74c3c";
constexpr const char* kDegenerate = "#e67e22";

// The plane points of a piece: its slice coordinates when it has them, else the first two unknowns.
std::vector<Eigen::Vector2d> piece_points(const json& piece) {
  std::vector<Eigen::Vector2d> out;
  const bool plane = piece.contains("plane");
  for (const json& q : plane ? piece["plane"] : piece["samples"])
    out.emplace_back(q[0].get<double>(), q[1].get<double>());
  return out;
}

// The plane point of a graph point of `doc`.
Eigen::Vector2d point_in_plane(const json& doc, const json& point) {
  const json& U = point["U"];
  if (!doc.contains("slice")) return {U[0].get<double>(), U[1].get<double>()};
  Eigen::Vector3d u, o, e1, e2;
  for (int i = 0; i < 3; ++i) {
    u[i] = U[i].get<double>();
    o[i] = doc["slice"]["origin"][i].get<double>();
    e1[i] = doc["slice"]["e1"][i].get<double>();
    e2[i] = doc["slice"]["e2"][i].get<double>();
  }
  return {e1.dot(u - o), e2.dot(u - o)};
}

struct Bounds {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  void add(const Eigen::Vector2d& p) {
    xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  }
  void add(const json& doc) {
    for (const json& b : doc["branches"])
      for (const json& piece : b["pieces"])
        for (const Eigen::Vector2d& p : piece_points(piece)) add(p);
  }
};

std::vector<std::vector<Eigen::Vector2d>> region_outlines(const json& doc) {
  std::vector<std::vector<Eigen::Vector2d>> outlines;
  if (!doc.contains("workspace")) return outlines;
  for (const json& loop : doc["workspace"]["loops"]) {
    outlines.emplace_back();
    for (const json& q : loop["outline"])
      outlines.back().emplace_back(q[0].get<double>(), q[1].get<double>());
  }
  return outlines;
}

// Bifurcation and degenerate points of `doc`, numbered once per position in the plane; returns how many.
int mark_points(PlaneFigure& figure, const json& doc, double span, bool numbered,
                const std::string& colour = "") {
  std::vector<Eigen::Vector2d> placed;
  int number = 0;
  for (const json& p : doc["points"]) {
    if (p["type"] == "end" || p.contains("mirror_of")) continue;
    const Eigen::Vector2d q = point_in_plane(doc, p);
    if (std::any_of(placed.begin(), placed.end(),
                    [&](const Eigen::Vector2d& r) { return (r - q).norm() < 1e-6 * span; }))
      continue;
    placed.push_back(q);
    ++number;
    const std::string fill = !colour.empty()             ? colour
                             : p["type"] == "degenerate" ? kDegenerate
                                                         : kBifurcation;
    figure.marker(q, fill, numbered ? std::to_string(number) : "");
  }
  return number;
}

std::string axis_label(const json& doc, int axis) {
  const std::string unit = doc["mechanism"].value("output_unit", "");
  std::string name;
  if (doc.contains("slice")) {
    name = doc["slice"]["axes"][axis].get<std::string>();
  } else {
    const json& outputs = doc["mechanism"]["outputs"];
    name = static_cast<int>(outputs.size()) > axis ? outputs[axis].get<std::string>()
                                                   : "u" + std::to_string(axis + 1);
  }
  return unit.empty() ? name : name + " [" + unit + "]";
}

// Pieces of the given kinds, drawn in one style.
void draw_pieces(PlaneFigure& figure, const json& doc, const std::vector<std::string>& kinds,
                 const std::string& stroke, double width) {
  for (const json& b : doc["branches"]) {
    for (const json& piece : b["pieces"]) {
      if (std::find(kinds.begin(), kinds.end(), piece["kind"].get<std::string>()) == kinds.end()) continue;
      figure.polyline(piece_points(piece), stroke, width);
    }
  }
}

// A colour per level, from blue through green to orange.
std::string level_colour(std::size_t i, std::size_t n) {
  static const char* kPalette[] = {"#1f4e9c", "#2a7ab9", "#2f9e8f", "#4caf50",
                                   "#9bbd3c", "#e0a526", "#e0672b", "#b5312b"};
  const std::size_t m = sizeof kPalette / sizeof kPalette[0];
  const std::size_t k = n <= 1 ? 0 : (i * (m - 1) + (n - 1) / 2) / (n - 1);
  return kPalette[std::min(k, m - 1)];
}

}  // namespace

std::string boundary_svg(const json& doc) {
  Bounds box;
  box.add(doc);
  const std::string what = doc.contains("slice")
                               ? "Workspace slice " + doc["slice"]["label"].get<std::string>() + ": "
                               : "Workspace boundary: ";
  PlaneFigure figure(box.xmin, box.xmax, box.ymin, box.ymax,
                     what + doc["mechanism"]["name"].get<std::string>(),
                     doc["mechanism"]["description"].get<std::string>());
  figure.region(region_outlines(doc), kRegion);
  figure.axes(axis_label(doc, 0), axis_label(doc, 1));
  // Interior barriers first, thin; the outer boundary over them, bold.
  draw_pieces(figure, doc, {"interior", "unclassified"}, kInterior, 1.0);
  draw_pieces(figure, doc, {"parallel"}, kParallel, 1.4);
  draw_pieces(figure, doc, {"outer"}, kOuter, 2.6);
  const double span = std::max(box.xmax - box.xmin, box.ymax - box.ymin);
  const int drawn = mark_points(figure, doc, span, true);

  figure.legend_swatch(kRegion, "reachable");
  figure.legend_line(kOuter, 2.6, "outer boundary");
  figure.legend_line(kInterior, 1.0, "interior barrier");
  figure.legend_marker(kBifurcation, "bifurcation point");
  figure.legend_gap();
  const json& stats = doc["stats"];
  const std::string unit = doc["mechanism"].value("output_unit", "");
  figure.legend_text(fmt::format("{} branches", stats["branches"].get<int>()));
  figure.legend_text(fmt::format("{} points ({} drawn)", stats["points"].get<int>(), drawn));
  figure.legend_text(
      fmt::format("{} patches, order {}", stats["patches"].get<int>(), doc["settings"]["order"].get<int>()));
  figure.legend_text(fmt::format("max |R| = {:.1e}", stats["max_residual"].get<double>()));
  if (doc.contains("workspace"))
    figure.legend_text(fmt::format("area = {:.6f} {}²", doc["workspace"]["area"].get<double>(), unit));
  return figure.str();
}

std::string slices_svg(const std::vector<json>& docs) {
  Bounds box;
  for (const json& d : docs) box.add(d);
  const json* first = docs.empty() ? nullptr : &docs.front();
  const std::string family =
      first && first->contains("slice") ? (*first)["slice"]["family"].get<std::string>() : "";
  PlaneFigure figure(
      box.xmin, box.xmax, box.ymin, box.ymax,
      "Workspace slices" + (first ? ": " + (*first)["mechanism"]["name"].get<std::string>() : ""),
      family == "phi" ? "planes through the vertical axis, in their (r, z) coordinates"
                      : "horizontal planes seen from above, projected on (x, y)");
  if (first) figure.axes(axis_label(*first, 0), axis_label(*first, 1));
  const double span = std::max(box.xmax - box.xmin, box.ymax - box.ymin);
  // Interior barriers thin and dashed, outer boundaries bold, each level in its colour; then the points.
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const std::string colour = level_colour(i, docs.size());
    draw_pieces(figure, docs[i], {"interior", "unclassified", "point"}, colour, 0.8);
    draw_pieces(figure, docs[i], {"outer"}, colour, 2.2);
  }
  int points = 0;
  for (const json& d : docs) points += mark_points(figure, d, span, false, kBifurcation);
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const json& d = docs[i];
    std::string text = d["slice"]["label"].get<std::string>();
    if (d.contains("workspace")) text += fmt::format(": area {:.4f}", d["workspace"]["area"].get<double>());
    figure.legend_line(level_colour(i, docs.size()), 2.2, text);
  }
  figure.legend_gap();
  figure.legend_marker(kBifurcation, fmt::format("bifurcation points ({})", points));
  figure.legend_text("bold: outer boundary");
  figure.legend_text("thin: interior barriers");
  return figure.str();
}

std::string singularities_svg(const json& serial, const json& parallel) {
  Bounds box;
  if (!serial.is_null()) box.add(serial);
  if (!parallel.is_null()) box.add(parallel);
  const json& any = serial.is_null() ? parallel : serial;
  PlaneFigure figure(box.xmin, box.xmax, box.ymin, box.ymax,
                     "Singularities: " + any["mechanism"]["name"].get<std::string>(),
                     any["mechanism"]["description"].get<std::string>());
  if (!serial.is_null()) figure.region(region_outlines(serial), kRegion);
  figure.axes(axis_label(any, 0), axis_label(any, 1));
  const double span = std::max(box.xmax - box.xmin, box.ymax - box.ymin);
  if (!serial.is_null()) {
    draw_pieces(figure, serial, {"interior", "unclassified"}, kInterior, 1.0);
    draw_pieces(figure, serial, {"outer"}, kOuter, 2.6);
  }
  if (!parallel.is_null()) draw_pieces(figure, parallel, {"parallel", "unclassified"}, kParallel, 1.6);
  int points = 0;
  if (!serial.is_null()) points += mark_points(figure, serial, span, false);
  if (!parallel.is_null()) points += mark_points(figure, parallel, span, false, kDegenerate);
  figure.legend_swatch(kRegion, "reachable");
  figure.legend_line(kOuter, 2.6, "serial: outer boundary");
  figure.legend_line(kInterior, 1.0, "serial: interior barrier");
  figure.legend_line(kParallel, 1.6, "parallel singularity");
  figure.legend_marker(kBifurcation, "bifurcation (serial)");
  figure.legend_marker(kDegenerate, "bifurcation (parallel)");
  figure.legend_gap();
  if (!serial.is_null() && serial.contains("workspace"))
    figure.legend_text(fmt::format("area = {:.6f}", serial["workspace"]["area"].get<double>()));
  figure.legend_text(fmt::format("{} points drawn", points));
  return figure.str();
}

}  // namespace frontier::output
