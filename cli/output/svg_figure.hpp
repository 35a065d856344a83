// A plane figure in SVG: data coordinates mapped to the page at equal scale on both axes, a frame with
// ticks and axis labels, polylines, markers and a legend column on the right. boundary.svg, slices.svg and
// singularities.svg are drawn with it, so that they look alike and their layout is written once.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace frontier::output {

/// Escapes the characters that XML text may not hold.
std::string xml_escape(const std::string& s);

class PlaneFigure {
 public:
  /// A figure showing at least [xmin, xmax] x [ymin, ymax] (empty or non-finite bounds: [-1, 1]^2).
  PlaneFigure(double xmin, double xmax, double ymin, double ymax, std::string title, std::string subtitle);

  double X(double x) const { return kLeft + k_ * (x - xmin_); }
  double Y(double y) const { return kTop + k_ * (ymax_ - y); }

  /// A filled region of closed outlines (nonzero rule: counter-clockwise loops filled, clockwise holes not).
  void region(const std::vector<std::vector<Eigen::Vector2d>>& outlines, const std::string& fill);
  void axes(const std::string& x_label, const std::string& y_label);
  void polyline(const std::vector<Eigen::Vector2d>& points, const std::string& stroke, double width,
                const std::string& dash = "");
  /// A round marker with a small label next to it, placed where it overlaps no earlier label or marker
  /// (the first free spot of a ring of candidates around the marker, farther out ring by ring; a label
  /// set away from its marker gets a thin leader line to it).
  void marker(const Eigen::Vector2d& p, const std::string& fill, const std::string& label);

  // The legend column, top to bottom.
  void legend_swatch(const std::string& fill, const std::string& text);
  void legend_line(const std::string& stroke, double width, const std::string& text,
                   const std::string& dash = "");
  void legend_marker(const std::string& fill, const std::string& text);
  void legend_text(const std::string& text);
  void legend_gap(double height = 12) { legend_y_ += height; }

  /// The document.
  std::string str() const;

 private:
  static constexpr double kPlot = 640, kLeft = 70, kTop = 60, kBottom = 60, kRight = 220;
  double xmin_, xmax_, ymin_, ymax_, k_;
  /// A rectangle of the page, for the labels' placement.
  struct PageBox {
    double x0, y0, x1, y1;
    bool overlaps(const PageBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  };
  bool free(const PageBox& box) const;
  std::string title_, subtitle_, body_;
  double legend_y_;
  std::vector<PageBox> occupied_;  // labels and markers drawn so far
};

}  // namespace frontier::output
