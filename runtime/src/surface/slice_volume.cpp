// The volume of a solid from its slice areas, panel by panel (slice_volume.hpp).
#include "frontier/slice_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace frontier {

namespace {

// The 15-point Gauss-Kronrod rule on [-1, 1] (QUADPACK's qk15): the non-negative nodes, decreasing; the
// odd-numbered ones (and 0) are the nodes of the 7-point Gauss rule, whose weights follow.
constexpr std::array<double, 8> kNodes = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrod = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGauss = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Rule {
  std::array<double, 15> x{}, kronrod{}, gauss{};  // gauss is 0 at the Kronrod-only nodes
};

Rule make_rule() {
  Rule r;
  for (std::size_t i = 0; i < 8; ++i) {
    const double g = i % 2 == 1 ? kGauss[i / 2] : 0.0;
    r.x[i] = -kNodes[i], r.kronrod[i] = kKronrod[i], r.gauss[i] = g;
    r.x[14 - i] = kNodes[i], r.kronrod[14 - i] = kKronrod[i], r.gauss[14 - i] = g;
  }
  return r;
}

const Rule& rule() {
  static const Rule r = make_rule();
  return r;
}

// z = a + h phi(t) for t in [0, 1]: phi'(t) vanishes at a kRoot end, like t there, so that a square root
// of the distance to that end becomes linear in t and the integrand is smooth.
struct PanelMap {
  double a, h;
  bool root_a, root_b;
  double phi(double t) const {
    if (root_a && root_b) return t * t * (3 - 2 * t);
    if (root_a) return t * t;
    if (root_b) return 1 - (1 - t) * (1 - t);
    return t;
  }
  double dphi(double t) const {
    if (root_a && root_b) return 6 * t * (1 - t);
    if (root_a) return 2 * t;
    if (root_b) return 2 * (1 - t);
    return 1;
  }
};

// The polynomial through (z[i], f[i]) for the nodes with weight[i] != 0, at z (Lagrange's form: stable
// outside the nodes' range too, where it is used).
double interpolant(const std::array<double, 15>& z, const std::array<double, 15>& f,
                   const std::array<double, 15>& weight, double at) {
  double sum = 0;
  for (std::size_t j = 0; j < 15; ++j) {
    if (weight[j] == 0) continue;
    double basis = 1;
    for (std::size_t k = 0; k < 15; ++k)
      if (k != j && weight[k] != 0) basis *= (at - z[k]) / (z[j] - z[k]);
    sum += f[j] * basis;
  }
  return sum;
}

// The integral of p, a polynomial of degree 14 at most, between a and b: K15 (exact to degree 22).
double polynomial_integral(const std::function<double(double)>& p, double a, double b) {
  const Rule& r = rule();
  const double lo = std::min(a, b), half = 0.5 * std::abs(b - a);
  double sum = 0;
  for (std::size_t i = 0; i < 15; ++i) sum += half * r.kronrod[i] * p(lo + half * (r.x[i] + 1));
  return sum;
}

struct Cap {
  double pole = std::numeric_limits<double>::quiet_NaN();
  double value = 0;
};

// The continued area p from `end` outwards (direction +1 or -1) to its first root within `reach`, and its
// integral there; no root: pole NaN, value 0.
Cap cap_beyond(const std::function<double(double)>& p, double end, double direction, double reach) {
  Cap cap;
  constexpr int kScan = 256;  // steps of the search for a sign change
  const double p_end = p(end);
  if (!(p_end > 0)) return cap;
  double inside = end, outside = end;
  bool found = false;
  for (int k = 1; k <= kScan && !found; ++k) {
    outside = end + direction * reach * k / kScan;
    if (p(outside) <= 0) {
      found = true;
    } else {
      inside = outside;
    }
  }
  if (!found) return cap;
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (inside + outside);
    if (m == inside || m == outside) break;
    (p(m) > 0 ? inside : outside) = m;
  }
  cap.pole = inside;
  cap.value = polynomial_integral(p, end, cap.pole);
  return cap;
}

// The cubic through the four points (t[i], f[i]), at `at`.
double cubic_at(const std::array<double, 4>& t, const std::array<double, 4>& f, double at) {
  double sum = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    double basis = 1;
    for (std::size_t k = 0; k < 4; ++k)
      if (k != j) basis *= (at - t[k]) / (t[j] - t[k]);
    sum += f[j] * basis;
  }
  return sum;
}

// The values of A known on one side of a kink's bracket, in the panel's variable, nearest the bracket last.
struct Side {
  std::vector<double> t, f;
  void add(double at, double value) { t.push_back(at), f.push_back(value); }
  // The cubic through the four nearest, at `at`.
  double extrapolate(double at) const {
    std::array<double, 4> tt{}, ff{};
    for (std::size_t k = 0; k < 4; ++k) tt[k] = t[t.size() - 1 - k], ff[k] = f[f.size() - 1 - k];
    return cubic_at(tt, ff, at);
  }
};

// How far apart the two sides of the gap between nodes j and j + 1 are: the smaller of the misses of the
// cubic through the four nodes on one side at the first node on the other, each way. Where A is smooth both
// are of the order of its fourth derivative; across a kink both are of the jump (in A, or in A' times the
// gap), and in the gaps beside it one of the two cubics lies wholly on one side and misses by little.
double gap_miss(const std::array<double, 15>& t, const std::array<double, 15>& f, std::size_t j) {
  const std::array<double, 4> lt{t[j - 3], t[j - 2], t[j - 1], t[j]}, lf{f[j - 3], f[j - 2], f[j - 1], f[j]};
  const std::array<double, 4> rt{t[j + 1], t[j + 2], t[j + 3], t[j + 4]},
      rf{f[j + 1], f[j + 2], f[j + 3], f[j + 4]};
  return std::min(std::abs(cubic_at(lt, lf, t[j + 1]) - f[j + 1]), std::abs(cubic_at(rt, rf, t[j]) - f[j]));
}

// A gap whose miss stands this many times above the median gap's holds a kink (the median: a panel may
// hold several).
constexpr double kKinkContrast = 10;

// The bracket [z0, z1] of a kink of A inside `panel`, at most `width` wide, or nothing where the panel's
// nodes show none (A smooth but not yet resolved, or a kink too near an end to be seen from both sides:
// halving the panel brings it into view). The bracket is bisected in the panel's variable: the level in
// the middle lies on the side of the kink whose cubic its area agrees with better.
std::optional<std::array<double, 2>> find_kink(const std::function<double(double)>& area,
                                               const VolumePanel& panel, double width) {
  const Rule& r = rule();
  const PanelMap map{panel.a, panel.b - panel.a, panel.at_a == PanelEnd::kRoot,
                     panel.at_b == PanelEnd::kRoot};
  auto z_at = [&](double t) { return map.a + map.h * map.phi(t); };
  std::array<double, 15> t{}, f{};
  for (std::size_t i = 0; i < 15; ++i) t[i] = 0.5 * (r.x[i] + 1), f[i] = area(z_at(t[i]));
  std::vector<double> misses;
  for (std::size_t j = 3; j + 4 < 15; ++j) misses.push_back(gap_miss(t, f, j));
  const std::size_t best =
      3 + static_cast<std::size_t>(std::max_element(misses.begin(), misses.end()) - misses.begin());
  const double largest = misses[best - 3];
  std::nth_element(misses.begin(), misses.begin() + misses.size() / 2, misses.end());
  if (!(largest > kKinkContrast * misses[misses.size() / 2])) return std::nullopt;
  Side left, right;
  for (std::size_t i = 0; i <= best; ++i) left.add(t[i], f[i]);
  for (std::size_t i = 14; i > best; --i) right.add(t[i], f[i]);
  double lo = t[best], hi = t[best + 1];
  while (z_at(hi) - z_at(lo) > width) {
    const double m = 0.5 * (lo + hi);
    if (!(m > lo && m < hi)) break;
    const double value = area(z_at(m));
    if (std::abs(value - left.extrapolate(m)) <= std::abs(value - right.extrapolate(m))) {
      left.add(m, value), lo = m;
    } else {
      right.add(m, value), hi = m;
    }
  }
  return std::array<double, 2>{z_at(lo), z_at(hi)};
}

// The levels where integrate_panel evaluates the area of `panel`.
std::vector<double> panel_nodes(const VolumePanel& panel) {
  const Rule& r = rule();
  const PanelMap map{panel.a, panel.b - panel.a, panel.at_a == PanelEnd::kRoot,
                     panel.at_b == PanelEnd::kRoot};
  std::vector<double> z;
  for (std::size_t i = 0; i < 15; ++i) z.push_back(map.a + map.h * map.phi(0.5 * (r.x[i] + 1)));
  return z;
}

// Tells `prefetch` (when there is one) of the nodes of all `panels` at once.
void prefetch_panels(const Prefetch& prefetch, const std::vector<VolumePanel>& panels) {
  if (!prefetch) return;
  std::vector<double> levels;
  for (const VolumePanel& panel : panels) {
    const std::vector<double> z = panel_nodes(panel);
    levels.insert(levels.end(), z.begin(), z.end());
  }
  prefetch(levels);
}

}  // namespace

PanelIntegral integrate_panel(const std::function<double(double)>& area, const VolumePanel& panel,
                              const Prefetch& prefetch) {
  PanelIntegral out;
  out.panel = panel;
  const Rule& r = rule();
  const PanelMap map{panel.a, panel.b - panel.a, panel.at_a == PanelEnd::kRoot,
                     panel.at_b == PanelEnd::kRoot};
  std::array<double, 15> z{}, f{};
  const std::vector<double> nodes = panel_nodes(panel);
  std::copy(nodes.begin(), nodes.end(), z.begin());
  if (prefetch) prefetch(nodes);
  double kronrod = 0, gauss = 0;
  for (std::size_t i = 0; i < 15; ++i) {
    const double t = 0.5 * (r.x[i] + 1);
    f[i] = area(z[i]);
    out.nodes.push_back(z[i]);
    const double g = 0.5 * map.h * map.dphi(t) * f[i];
    kronrod += r.kronrod[i] * g;
    gauss += r.gauss[i] * g;
  }
  out.value = kronrod;
  out.error = std::abs(kronrod - gauss);
  // An extrapolated end: the cap on the interpolant of the 15 nodes, its error from that of the 7.
  const std::array<double, 15> all = r.kronrod;
  auto extrapolate = [&](double end, double direction, double& pole, double& value) {
    const Cap fine = cap_beyond([&](double at) { return interpolant(z, f, all, at); }, end, direction, map.h);
    const Cap coarse =
        cap_beyond([&](double at) { return interpolant(z, f, r.gauss, at); }, end, direction, map.h);
    if (!std::isfinite(fine.pole + fine.value) || !std::isfinite(coarse.pole + coarse.value)) {
      pole = std::numeric_limits<double>::quiet_NaN();
      value = 0;
      out.error += std::abs(interpolant(z, f, all, end)) * map.h;  // no pole found: as much as a panel more
      return;
    }
    pole = fine.pole;
    value = fine.value;
    out.value += value;
    out.error += std::abs(fine.value - coarse.value);
  };
  if (panel.at_a == PanelEnd::kExtrapolate) extrapolate(panel.a, -1, out.pole_a, out.cap_a);
  if (panel.at_b == PanelEnd::kExtrapolate) extrapolate(panel.b, +1, out.pole_b, out.cap_b);
  return out;
}

SliceVolume integrate_slice_areas(const std::function<double(double)>& area,
                                  const std::vector<VolumePanel>& panels, double tolerance, int max_splits,
                                  double kink_width, const Prefetch& prefetch) {
  SliceVolume out;
  auto counted = [&](double z) {
    ++out.evaluations;
    return area(z);
  };
  std::vector<VolumePanel> parts = panels;
  prefetch_panels(prefetch, parts);
  for (const VolumePanel& panel : parts) out.panels.push_back(integrate_panel(counted, panel, prefetch));
  // Adaptive: the panel with the largest estimate halved, while the total is above the tolerance.
  auto total_error = [&] {
    double e = 0;
    for (const PanelIntegral& p : out.panels) e += p.error;
    return e;
  };
  for (int split = 0; split < max_splits && total_error() > tolerance; ++split) {
    std::size_t worst = 0;
    for (std::size_t k = 1; k < out.panels.size(); ++k)
      if (out.panels[k].error > out.panels[worst].error) worst = k;
    const VolumePanel whole = parts[worst];
    const double middle = 0.5 * (whole.a + whole.b);
    std::array<double, 2> cut{middle, middle};
    if (kink_width > 0) {
      if (const auto kink = find_kink(counted, whole, kink_width)) cut = *kink;
    }
    const VolumePanel lower{whole.a, cut[0], whole.at_a, PanelEnd::kSmooth};
    const VolumePanel upper{cut[1], whole.b, PanelEnd::kSmooth, whole.at_b};
    const auto at = static_cast<std::ptrdiff_t>(worst);
    parts[worst] = upper;
    parts.insert(parts.begin() + at, lower);
    prefetch_panels(prefetch, {lower, upper});
    out.panels[worst] = integrate_panel(counted, upper, prefetch);
    out.panels.insert(out.panels.begin() + at, integrate_panel(counted, lower, prefetch));
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    out.volume += out.panels[k].value;
    out.error += out.panels[k].error;
    if (k + 1 == parts.size() || !(parts[k + 1].a > parts[k].b)) continue;
    // The gap across a bracketed breakpoint: the trapezoid, off by at most half the jump times the width.
    const double width = parts[k + 1].a - parts[k].b;
    const double lo = counted(parts[k].b), hi = counted(parts[k + 1].a);
    out.volume += 0.5 * width * (lo + hi);
    out.error += 0.5 * width * std::abs(hi - lo);
  }
  return out;
}

Integral integrate_like(const std::function<double(double)>& g, const SliceVolume& volume) {
  const Rule& r = rule();
  Integral out;
  for (std::size_t k = 0; k < volume.panels.size(); ++k) {
    const PanelIntegral& integral = volume.panels[k];
    const VolumePanel& panel = integral.panel;
    const PanelMap map{panel.a, panel.b - panel.a, panel.at_a == PanelEnd::kRoot,
                       panel.at_b == PanelEnd::kRoot};
    std::array<double, 15> z{}, f{};
    double kronrod = 0, gauss = 0;
    for (std::size_t i = 0; i < 15; ++i) {
      const double t = 0.5 * (r.x[i] + 1);
      z[i] = map.a + map.h * map.phi(t);
      f[i] = g(z[i]);
      kronrod += r.kronrod[i] * 0.5 * map.h * map.dphi(t) * f[i];
      gauss += r.gauss[i] * 0.5 * map.h * map.dphi(t) * f[i];
    }
    out.value += kronrod;
    out.error += std::abs(kronrod - gauss);
    // The caps out to the area's poles, on g's interpolants through the same nodes.
    const std::array<double, 15> all = r.kronrod;
    auto cap = [&](double end, double pole) {
      if (!std::isfinite(pole)) return;
      const double fine =
          polynomial_integral([&](double at) { return interpolant(z, f, all, at); }, end, pole);
      const double coarse =
          polynomial_integral([&](double at) { return interpolant(z, f, r.gauss, at); }, end, pole);
      out.value += fine;
      out.error += std::abs(fine - coarse);
    };
    if (panel.at_a == PanelEnd::kExtrapolate) cap(panel.a, integral.pole_a);
    if (panel.at_b == PanelEnd::kExtrapolate) cap(panel.b, integral.pole_b);
    if (k + 1 == volume.panels.size() || !(volume.panels[k + 1].panel.a > panel.b)) continue;
    const double width = volume.panels[k + 1].panel.a - panel.b;
    const double lo = g(panel.b), hi = g(volume.panels[k + 1].panel.a);
    out.value += 0.5 * width * (lo + hi);
    out.error += 0.5 * width * std::abs(hi - lo);
  }
  return out;
}

}  // namespace frontier
