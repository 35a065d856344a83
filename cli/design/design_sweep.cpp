// Design sweeps: the grid, the designs computed on a pool of threads, the table and the figure.
#include "design/design_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "frontier/parallel_for.hpp"
#include "frontier/seconds_since.hpp"
#include "number_text.hpp"
#include "output/svg_figure.hpp"

namespace frontier::design {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find(separator, begin)) != std::string::npos; begin = end + 1)
    parts.push_back(text.substr(begin, end - begin));
  parts.push_back(text.substr(begin));
  return parts;
}

// The axes' values of design `id`, the first axis fastest.
std::vector<double> design_values(const std::vector<Axis>& axes, std::size_t id) {
  std::vector<double> values;
  for (const Axis& a : axes) {
    values.push_back(a.values[id % a.values.size()]);
    id /= a.values.size();
  }
  return values;
}

Design compute_design(const MechanismModel& mechanism, const std::vector<Axis>& axes, std::size_t id,
                      Measure measure, const MeasureOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Design d;
  d.id = id;
  d.values = design_values(axes, id);
  std::map<std::string, double> parameters;
  for (std::size_t k = 0; k < axes.size(); ++k) parameters[axes[k].name] = d.values[k];
  Measured m = measure_design(mechanism, parameters, measure, options);
  d.value = m.value;
  d.gradient = std::move(m.gradient);
  d.status = std::move(m.status);
  d.message = std::move(m.message);
  d.seconds = seconds_since(t0);
  return d;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

std::string number(double x) { return std::isfinite(x) ? fmt::format("{:.17g}", x) : ""; }

// The figure's plot area on the page, and the ranges it shows: the first varying axis across, the measure
// (or the second varying axis) up.
constexpr double kLeft = 80, kTop = 50, kWidth = 560, kHeight = 400;
struct Frame {
  double x0, x1, a0, a1;
  double X(double x) const { return kLeft + kWidth * (x - x0) / (x1 - x0); }
  double Y(double a) const { return kTop + kHeight * (a1 - a) / (a1 - a0); }
};

Frame frame_of(const Axis& across, const std::vector<Design>& designs) {
  Frame f{across.values.front(), across.values.back(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  for (const Design& d : designs)
    if (std::isfinite(d.value)) f.a0 = std::min(f.a0, d.value), f.a1 = std::max(f.a1, d.value);
  if (!(f.a1 > f.a0)) f.a0 = (std::isfinite(f.a0) ? f.a0 : 0) - 0.5, f.a1 = f.a0 + 1;
  return f;
}

// The measure against the one varying axis: a line through the designs, designs that are not ok in red.
std::string line_plot(const Frame& f, std::size_t ax, const std::vector<Design>& designs,
                      const std::string& measure) {
  std::string points, marks;
  for (const Design& d : designs) {
    if (!std::isfinite(d.value)) continue;
    points += fmt::format("{:.2f},{:.2f} ", f.X(d.values[ax]), f.Y(d.value));
    marks += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", f.X(d.values[ax]),
                         f.Y(d.value), d.status == "ok" ? "#1f4e9c" : "#b5312b");
  }
  return fmt::format("<polyline fill=\"none\" stroke=\"#1f4e9c\" points=\"{}\"/>\n{}", points, marks) +
         fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"end\">{:.6g}</text>\n", kLeft - 6,
                     kTop + 4, f.a1) +
         fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"end\">{:.6g}</text>\n", kLeft - 6,
                     kTop + kHeight, f.a0) +
         fmt::format("<text x=\"20\" y=\"{:.0f}\">{}</text>\n", kTop + kHeight / 2, measure);
}

// The measure over two varying axes: a cell per design, from blue (smallest) to orange (largest), grey where
// there is none.
std::string colour_map(const Frame& f, std::size_t ax, std::size_t across, const Axis& up, std::size_t ay,
                       const std::vector<Design>& designs, const std::string& measure) {
  const double y0 = up.values.front(), y1 = up.values.back();
  const double cw = kWidth / static_cast<double>(across),
               ch = kHeight / static_cast<double>(up.values.size());
  std::string body;
  for (const Design& d : designs) {
    const double fx = (d.values[ax] - f.x0) / (f.x1 - f.x0), fy = (d.values[ay] - y0) / (y1 - y0);
    const double t = std::isfinite(d.value) ? (d.value - f.a0) / (f.a1 - f.a0) : -1;
    const std::string fill =
        t < 0 ? "#bbbbbb"
              : fmt::format("rgb({},{},{})", static_cast<int>(30 + 200 * t), static_cast<int>(80 + 100 * t),
                            static_cast<int>(200 - 170 * t));
    body += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n",
                        kLeft + fx * (kWidth - cw), kTop + (1 - fy) * (kHeight - ch), cw, ch, fill);
  }
  return body +
         fmt::format("<text x=\"20\" y=\"{:.0f}\">{} from {:.6g} to {:.6g}</text>\n", kTop + kHeight / 2,
                     output::xml_escape(up.name), y0, y1) +
         fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\">{} from {:.6g} (blue) to {:.6g} (orange)</text>\n",
                     kLeft, kTop + kHeight + 40, measure, f.a0, f.a1);
}

}  // namespace

Axis parse_axis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--param: '" + text + "' is not of the form P=V or P=LO:HI:N");
  Axis axis{text.substr(0, eq), {}};
  const std::vector<std::string> parts = split(text.substr(eq + 1), ':');
  const std::string what = "--param " + axis.name;
  if (parts.size() == 1) {
    axis.values.push_back(cli::parse_finite(parts[0], what));
    return axis;
  }
  if (parts.size() != 3) throw std::invalid_argument(what + ": give V or LO:HI:N");
  const double lo = cli::parse_finite(parts[0], what), hi = cli::parse_finite(parts[1], what);
  const double n = cli::parse_finite(parts[2], what);
  if (!(n >= 1 && n <= 100000 && std::floor(n) == n))
    throw std::invalid_argument(what + ": N must be a whole number from 1 to 100000");
  const int count = static_cast<int>(n);
  for (int i = 0; i < count; ++i) axis.values.push_back(count == 1 ? lo : lo + (hi - lo) * i / (count - 1));
  return axis;
}

Shard parse_shard(const std::string& text) {
  const std::vector<std::string> parts = split(text, '/');
  if (parts.size() != 2) throw std::invalid_argument("--shard: '" + text + "' is not of the form I/K");
  const double i = cli::parse_finite(parts[0], "--shard"), k = cli::parse_finite(parts[1], "--shard");
  if (!(k >= 1 && i >= 1 && i <= k && std::floor(i) == i && std::floor(k) == k))
    throw std::invalid_argument("--shard: I/K needs whole numbers with 1 <= I <= K");
  return Shard{static_cast<int>(i) - 1, static_cast<int>(k)};
}

std::vector<Design> run_sweep(const MechanismModel& mechanism, const std::vector<Axis>& axes, Shard shard,
                              int jobs, Measure measure, const MeasureOptions& options) {
  std::size_t total = 1;
  for (const Axis& a : axes) total *= a.values.size();
  std::vector<std::size_t> ids;
  for (std::size_t id = static_cast<std::size_t>(shard.index); id < total;
       id += static_cast<std::size_t>(shard.count))
    ids.push_back(id);
  std::vector<Design> designs(ids.size());
  parallel_for(ids.size(), jobs, [&](std::size_t k) {
    designs[k] = compute_design(mechanism, axes, ids[k], measure, options);
  });
  return designs;
}

std::string sweep_csv(const MechanismModel& mechanism, const std::vector<Axis>& axes,
                      const std::vector<Design>& designs, Measure measure, bool header) {
  std::string out;
  if (header) {
    for (const Axis& a : axes) out += a.name + ",";
    out += to_string(measure);
    for (const Parameter& p : mechanism.spec().parameters) out += ",d_" + to_string(measure) + "_d_" + p.name;
    out += ",status,seconds,message\n";
  }
  for (const Design& d : designs) {
    for (double v : d.values) out += number(v) + ",";
    out += number(d.value);
    for (double x : d.gradient) out += "," + number(x);
    out += fmt::format(",{},{:.4f},{}\n", d.status, d.seconds, csv_field(d.message));
  }
  return out;
}

std::string sweep_svg(const std::string& mechanism, const std::vector<Axis>& axes,
                      const std::vector<Design>& designs, Measure measure) {
  std::vector<std::size_t> varying;
  for (std::size_t k = 0; k < axes.size(); ++k)
    if (axes[k].values.size() > 1) varying.push_back(k);
  if (varying.empty() || designs.empty()) return "";
  const Frame f = frame_of(axes[varying[0]], designs);
  const std::string what = to_string(measure);
  std::string body = varying.size() == 1 ? line_plot(f, varying[0], designs, what)
                                         : colour_map(f, varying[0], axes[varying[0]].values.size(),
                                                      axes[varying[1]], varying[1], designs, what);
  body += fmt::format(
      "<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"middle\">{} from {:.6g} to {:.6g}</text>\n",
      kLeft + kWidth / 2, kTop + kHeight + 22, output::xml_escape(axes[varying[0]].name), f.x0, f.x1);
  const std::string title = fmt::format("{}: workspace {} over {} designs", mechanism, what, designs.size());
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "font-family=\"sans-serif\" "
      "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{:.0f}\" y=\"30\" "
      "font-size=\"15\">{}</text>\n<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "fill=\"none\" stroke=\"black\"/>\n{}</svg>\n",
      kLeft + kWidth + 40, kTop + kHeight + 60, kLeft, output::xml_escape(title), kLeft, kTop, kWidth,
      kHeight, body);
}

}  // namespace frontier::design
