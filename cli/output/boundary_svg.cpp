// The SVG figure of a planar workspace boundary.
#include "output/boundary_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace frontier::output {

namespace {

using nlohmann::json;

// A step of 1, 2 or 5 times a power of ten giving about `count` ticks over `span`.
double tick_step(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

std::string escape(const std::string& s) {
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

}  // namespace

std::string boundary_svg(const json& doc) {
  constexpr double kPlot = 640, kLeft = 70, kTop = 60, kBottom = 60, kRight = 200;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const json& b : doc["branches"]) {
    for (const json& piece : b["pieces"]) {
      for (const json& U : piece["samples"]) {
        xmin = std::min(xmin, U[0].get<double>());
        xmax = std::max(xmax, U[0].get<double>());
        ymin = std::min(ymin, U[1].get<double>());
        ymax = std::max(ymax, U[1].get<double>());
      }
    }
  }
  if (!(xmin <= xmax)) xmin = -1, xmax = 1, ymin = -1, ymax = 1;
  const double span = std::max({xmax - xmin, ymax - ymin, 1e-9});
  const double pad = 0.06 * span;
  xmin -= pad, xmax += pad, ymin -= pad, ymax += pad;
  const double k = kPlot / std::max(xmax - xmin, ymax - ymin);
  const double width = kLeft + k * (xmax - xmin) + kRight, height = kTop + k * (ymax - ymin) + kBottom;
  auto X = [&](double x) { return kLeft + k * (x - xmin); };
  auto Y = [&](double y) { return kTop + k * (ymax - y); };

  const std::string unit = doc["mechanism"].value("output_unit", "");
  const auto& outputs = doc["mechanism"]["outputs"];
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} "
      "{:.0f}\" "
      "font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\">\n",
      width, height, width, height);
  svg += fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"white\"/>\n", width, height);
  svg += fmt::format(
      "<text x=\"{:.1f}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">Workspace boundary: {}</text>\n",
      kLeft, escape(doc["mechanism"]["name"].get<std::string>()));
  svg += fmt::format("<text x=\"{:.1f}\" y=\"42\" fill=\"#444\">{}</text>\n", kLeft,
                     escape(doc["mechanism"]["description"].get<std::string>()));

  // The reachable region: outer loops counter-clockwise, holes clockwise, so the nonzero rule fills it.
  if (doc.contains("workspace")) {
    std::string d;
    for (const json& loop : doc["workspace"]["loops"]) {
      bool first = true;
      for (const json& q : loop["outline"]) {
        d += fmt::format("{}{:.2f},{:.2f} ", first ? "M" : "L", X(q[0].get<double>()), Y(q[1].get<double>()));
        first = false;
      }
      if (!first) d += "Z ";
    }
    svg += "<path fill=\"#d6e6f5\" fill-rule=\"nonzero\" stroke=\"none\" d=\"" + d + "\"/>\n";
  }

  // Axes: a frame with ticks and labels.
  const double step = tick_step(std::max(xmax - xmin, ymax - ymin), 8);
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#888\"/>\n",
      X(xmin), Y(ymax), k * (xmax - xmin), k * (ymax - ymin));
  for (double t = std::ceil(xmin / step) * step; t <= xmax; t += step) {
    svg +=
        fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>\n",
                    X(t), Y(ymin), Y(ymax));
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", X(t),
                       Y(ymin) + 18, std::fabs(t) < 1e-12 ? 0.0 : t);
  }
  for (double t = std::ceil(ymin / step) * step; t <= ymax; t += step) {
    svg +=
        fmt::format("<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>\n",
                    X(xmin), X(xmax), Y(t));
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", X(xmin) - 6,
                       Y(t) + 4, std::fabs(t) < 1e-12 ? 0.0 : t);
  }
  const std::string ux = outputs.size() > 0 ? outputs[0].get<std::string>() : "u1";
  const std::string uy = outputs.size() > 1 ? outputs[1].get<std::string>() : "u2";
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{} [{}]</text>\n",
                     X(0.5 * (xmin + xmax)), Y(ymin) + 40, escape(ux), escape(unit));
  svg += fmt::format(
      "<text x=\"{0:.1f}\" y=\"{1:.1f}\" text-anchor=\"middle\" transform=\"rotate(-90 {0:.1f} "
      "{1:.1f})\">{2} [{3}]</text>\n",
      X(xmin) - 45, Y(0.5 * (ymin + ymax)), escape(uy), escape(unit));

  // Curves: interior barriers first, thin; the outer boundary over them, bold.
  for (const char* kind : {"interior", "unclassified", "outer"}) {
    const bool outer = std::string(kind) == "outer";
    for (const json& b : doc["branches"]) {
      for (const json& piece : b["pieces"]) {
        if (piece["kind"] != kind) continue;
        std::string pts;
        for (const json& U : piece["samples"])
          pts += fmt::format("{:.2f},{:.2f} ", X(U[0].get<double>()), Y(U[1].get<double>()));
        svg += fmt::format(
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\" "
            "points=\"{}\"/>\n",
            outer ? "#0b2e59" : "#7a7a7a", outer ? "2.6" : "1.0", pts);
      }
    }
  }

  // Bifurcation and degenerate points, numbered once per position in the plane.
  std::vector<std::pair<double, double>> placed;
  int number = 0;
  for (const json& p : doc["points"]) {
    if (p["type"] == "end" || p.contains("mirror_of")) continue;
    const double x = p["U"][0].get<double>(), y = p["U"][1].get<double>();
    bool seen = false;
    for (const auto& [px, py] : placed) seen = seen || std::hypot(px - x, py - y) < 1e-6 * span;
    if (seen) continue;
    placed.emplace_back(x, y);
    ++number;
    const bool degenerate = p["type"] == "degenerate";
    svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"{}\" stroke=\"black\"/>\n", X(x),
                       Y(y), degenerate ? "#e67e22" : "#e74c3c");
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\">{}</text>\n", X(x) + 5, Y(y) - 5,
                       number);
  }

  // Legend and figures.
  const double lx = X(xmax) + 20;
  double ly = Y(ymax) + 10;
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"24\" height=\"12\" fill=\"#d6e6f5\"/>"
      "<text x=\"{:.1f}\" y=\"{:.1f}\">reachable</text>\n",
      lx, ly, lx + 32, ly + 11);
  ly += 24;
  svg += fmt::format(
      "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#0b2e59\" "
      "stroke-width=\"2.6\"/>"
      "<text x=\"{3:.1f}\" y=\"{4:.1f}\">outer boundary</text>\n",
      lx, lx + 24, ly + 6, lx + 32, ly + 10);
  ly += 24;
  svg += fmt::format(
      "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#7a7a7a\" "
      "stroke-width=\"1\"/>"
      "<text x=\"{3:.1f}\" y=\"{4:.1f}\">interior barrier</text>\n",
      lx, lx + 24, ly + 6, lx + 32, ly + 10);
  ly += 24;
  svg += fmt::format(
      "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"#e74c3c\" stroke=\"black\"/>"
      "<text x=\"{:.1f}\" y=\"{:.1f}\">bifurcation point</text>\n",
      lx + 12, ly + 6, lx + 32, ly + 10);
  ly += 36;
  const json& stats = doc["stats"];
  std::vector<std::string> lines = {
      fmt::format("{} branches", stats["branches"].get<int>()),
      fmt::format("{} points ({} drawn)", stats["points"].get<int>(), number),
      fmt::format("{} patches, order {}", stats["patches"].get<int>(), doc["settings"]["order"].get<int>()),
      fmt::format("max |R| = {:.1e}", stats["max_residual"].get<double>())};
  if (doc.contains("workspace"))
    lines.push_back(fmt::format("area = {:.6f} {}²", doc["workspace"]["area"].get<double>(), unit));
  for (const std::string& line : lines) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#333\">{}</text>\n", lx, ly, escape(line));
    ly += 18;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace frontier::output
