// PlaneFigure: the page layout and the SVG elements of Frontier's plane figures.
#include "output/svg_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace frontier::output {

namespace {

// Marker labels: their size on the page, and the rings of places tried around a marker for a label that
// would overlap another (kLabelDirections places a ring, each ring kLabelStep farther out).
constexpr double kFontSize = 11, kCharWidth = 6.5, kMarkerRadius = 4;
constexpr int kLabelRings = 6, kLabelDirections = 8;
constexpr double kLabelStep = 7;

// A step of 1, 2 or 5 times a power of ten giving about `count` ticks over `span`.
double tick_step(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

std::string dash_attribute(const std::string& dash) {
  return dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"";
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

PlaneFigure::PlaneFigure(double xmin, double xmax, double ymin, double ymax, std::string title,
                         std::string subtitle)
    : title_(std::move(title)), subtitle_(std::move(subtitle)) {
  if (!(std::isfinite(xmin) && std::isfinite(xmax) && std::isfinite(ymin) && std::isfinite(ymax) &&
        xmin <= xmax && ymin <= ymax)) {
    xmin = ymin = -1;
    xmax = ymax = 1;
  }
  const double span = std::max({xmax - xmin, ymax - ymin, 1e-9});
  const double pad = 0.06 * span;
  xmin_ = xmin - pad, xmax_ = xmax + pad, ymin_ = ymin - pad, ymax_ = ymax + pad;
  k_ = kPlot / std::max(xmax_ - xmin_, ymax_ - ymin_);
  legend_y_ = Y(ymax_) + 10;
}

void PlaneFigure::region(const std::vector<std::vector<Eigen::Vector2d>>& outlines, const std::string& fill) {
  std::string d;
  for (const auto& outline : outlines) {
    bool first = true;
    for (const Eigen::Vector2d& q : outline) {
      d += fmt::format("{}{:.2f},{:.2f} ", first ? "M" : "L", X(q.x()), Y(q.y()));
      first = false;
    }
    if (!first) d += "Z ";
  }
  if (!d.empty())
    body_ += "<path fill=\"" + fill + "\" fill-rule=\"nonzero\" stroke=\"none\" d=\"" + d + "\"/>\n";
}

void PlaneFigure::axes(const std::string& x_label, const std::string& y_label) {
  const double step = tick_step(std::max(xmax_ - xmin_, ymax_ - ymin_), 8);
  body_ += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#888\"/>\n",
      X(xmin_), Y(ymax_), k_ * (xmax_ - xmin_), k_ * (ymax_ - ymin_));
  for (double t = std::ceil(xmin_ / step) * step; t <= xmax_; t += step) {
    body_ +=
        fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>\n",
                    X(t), Y(ymin_), Y(ymax_));
    body_ += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", X(t),
                         Y(ymin_) + 18, std::fabs(t) < 1e-12 ? 0.0 : t);
  }
  for (double t = std::ceil(ymin_ / step) * step; t <= ymax_; t += step) {
    body_ +=
        fmt::format("<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>\n",
                    X(xmin_), X(xmax_), Y(t));
    body_ += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", X(xmin_) - 6,
                         Y(t) + 4, std::fabs(t) < 1e-12 ? 0.0 : t);
  }
  body_ += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                       X(0.5 * (xmin_ + xmax_)), Y(ymin_) + 40, xml_escape(x_label));
  body_ += fmt::format(
      "<text x=\"{0:.1f}\" y=\"{1:.1f}\" text-anchor=\"middle\" transform=\"rotate(-90 {0:.1f} "
      "{1:.1f})\">{2}</text>\n",
      X(xmin_) - 45, Y(0.5 * (ymin_ + ymax_)), xml_escape(y_label));
}

void PlaneFigure::polyline(const std::vector<Eigen::Vector2d>& points, const std::string& stroke,
                           double width, const std::string& dash) {
  std::string pts;
  for (const Eigen::Vector2d& q : points) pts += fmt::format("{:.2f},{:.2f} ", X(q.x()), Y(q.y()));
  body_ += fmt::format(
      "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{} stroke-linejoin=\"round\" "
      "points=\"{}\"/>\n",
      stroke, width, dash_attribute(dash), pts);
}

bool PlaneFigure::free(const PageBox& box) const {
  return std::none_of(occupied_.begin(), occupied_.end(), [&](const PageBox& o) { return o.overlaps(box); });
}

void PlaneFigure::marker(const Eigen::Vector2d& p, const std::string& fill, const std::string& label) {
  const double cx = X(p.x()), cy = Y(p.y());
  body_ += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"{}\" stroke=\"black\"/>\n", cx, cy,
                       fill);
  occupied_.push_back(
      PageBox{cx - kMarkerRadius, cy - kMarkerRadius, cx + kMarkerRadius, cy + kMarkerRadius});
  if (label.empty()) return;
  // The label's box with its baseline's left end at (x, y): font-size 11, digits about 6.2 wide.
  const double width = kCharWidth * static_cast<double>(label.size()), height = kFontSize;
  auto box_at = [&](double x, double y) { return PageBox{x, y - height, x + width, y}; };
  double x = cx + 5, y = cy - 5;  // the first choice: up and to the right
  bool placed = free(box_at(x, y));
  for (int ring = 1; ring <= kLabelRings && !placed; ++ring) {
    const double r = 6.0 + kLabelStep * (ring - 1);
    for (int k = 0; k < kLabelDirections && !placed; ++k) {
      const double angle = 2 * M_PI * k / kLabelDirections - M_PI / 4;
      // The box is placed so that its nearest side faces the marker in that direction.
      const double dx = r * std::cos(angle), dy = r * std::sin(angle);
      const double bx = dx >= 0 ? cx + dx : cx + dx - width;
      const double by = dy <= 0 ? cy + dy : cy + dy + height;
      if (free(box_at(bx, by))) x = bx, y = by, placed = true;
    }
  }
  const PageBox box = box_at(x, y);
  occupied_.push_back(box);
  const double lx = std::clamp(cx, box.x0, box.x1), ly = std::clamp(cy, box.y0, box.y1);
  if (std::hypot(lx - cx, ly - cy) > 8) {
    body_ += fmt::format(
        "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#666\" "
        "stroke-width=\"0.5\"/>\n",
        cx, cy, lx, ly);
  }
  body_ +=
      fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\">{}</text>\n", x, y, xml_escape(label));
}

void PlaneFigure::legend_swatch(const std::string& fill, const std::string& text) {
  const double lx = X(xmax_) + 20;
  body_ += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"24\" height=\"12\" fill=\"{}\"/><text x=\"{:.1f}\" "
      "y=\"{:.1f}\">{}</text>\n",
      lx, legend_y_, fill, lx + 32, legend_y_ + 11, xml_escape(text));
  legend_y_ += 24;
}

void PlaneFigure::legend_line(const std::string& stroke, double width, const std::string& text,
                              const std::string& dash) {
  const double lx = X(xmax_) + 20;
  body_ += fmt::format(
      "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\" "
      "stroke-width=\"{4}\"{5}/>"
      "<text x=\"{6:.1f}\" y=\"{7:.1f}\">{8}</text>\n",
      lx, lx + 24, legend_y_ + 6, stroke, width, dash_attribute(dash), lx + 32, legend_y_ + 10,
      xml_escape(text));
  legend_y_ += 24;
}

void PlaneFigure::legend_marker(const std::string& fill, const std::string& text) {
  const double lx = X(xmax_) + 20;
  body_ += fmt::format(
      "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"black\"/><text x=\"{:.1f}\" "
      "y=\"{:.1f}\">{}</text>\n",
      lx + 12, legend_y_ + 6, fill, lx + 32, legend_y_ + 10, xml_escape(text));
  legend_y_ += 24;
}

void PlaneFigure::legend_text(const std::string& text) {
  body_ += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#333\">{}</text>\n", X(xmax_) + 20, legend_y_,
                       xml_escape(text));
  legend_y_ += 18;
}

std::string PlaneFigure::str() const {
  const double width = kLeft + k_ * (xmax_ - xmin_) + kRight;
  const double height = std::max(kTop + k_ * (ymax_ - ymin_) + kBottom, legend_y_ + 20);
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} "
      "{1:.0f}\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\">\n",
      width, height);
  svg += fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"white\"/>\n", width, height);
  svg += fmt::format("<text x=\"{:.1f}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{}</text>\n", kLeft,
                     xml_escape(title_));
  svg += fmt::format("<text x=\"{:.1f}\" y=\"42\" fill=\"#444\">{}</text>\n", kLeft, xml_escape(subtitle_));
  return svg + body_ + "</svg>\n";
}

}  // namespace frontier::output
