// The volume of a solid from the areas of its z-slices, V = integral of A(z) dz, to about the accuracy of
// the areas themselves. A(z) is only piecewise smooth: where a slice's loops change in number, or an arc of
// its boundary appears or vanishes (another active condition takes over), A or one of its derivatives
// jumps, and a rule of high order across such a point converges no faster than the trapezoid. So the extent
// is cut into panels at those points (the caller finds those the slices' shapes show; a crease of the surface
// that lies in a level plane shows in no slice, and is found from A itself when a panel is split),
// and each panel is integrated by the 15-point Gauss-Kronrod rule, whose embedded 7-point Gauss rule gives
// the error estimate |K15 - G7| (an overestimate where A is smooth: K15 is then far better than G7).
//
// The ends of the solid need more care, in one of two ways (PanelEnd):
//  - kRoot: the last slice computed is at the end, where A may vanish like the square root of the distance
//    to it (a rim, as at a torus's top: the annulus's width goes like sqrt(z_top - z)). The substitution
//    z = end -+ h s^2 makes the integrand smooth in s (a power t^(1/2) becomes s, and dz brings another s),
//    and it is harmless where A is smooth.
//  - kExtrapolate: the solid goes on beyond the end, where its slices are too small to compute (a pole, the
//    slices shrinking to a point). There A is at most O(distance) (a slice's area is below its diameter
//    squared, and the diameter goes to 0 with the distance) and smooth in z: A is continued by the
//    interpolant through the panel's 15 nodes to its first root beyond the end, the pole, and the cap is
//    integrated on it; the same with the 7 Gauss nodes gives the cap's error estimate.
// Between two panels a gap (a breakpoint bracketed by two computed slices) is integrated by the trapezoid,
// with |A(b) - A(a)| times its width over two as the bound on its error (A monotone across it).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace frontier {

enum class PanelEnd {
  kSmooth,       // A is smooth up to this end (a breakpoint seen from one side)
  kRoot,         // the end of the solid: A may behave like sqrt(distance) there
  kExtrapolate,  // the solid goes on beyond, to where A vanishes: A continued to its root (the pole)
};

struct VolumePanel {
  double a = 0, b = 0;
  PanelEnd at_a = PanelEnd::kSmooth, at_b = PanelEnd::kSmooth;
};

struct PanelIntegral {
  VolumePanel panel;
  double value = 0;  // over [a, b] by K15, plus the caps
  double error = 0;  // |K15 - G7| plus the caps' estimates
  // For an extrapolated end: where the continued A vanishes (NaN if it does not, within one panel width
  // beyond; the cap is then 0 and its error the end slice's area times the panel's width), and the cap.
  double pole_a = 0, pole_b = 0, cap_a = 0, cap_b = 0;
  std::vector<double> nodes;  // the levels where A was evaluated
};

/// Told the levels a panel is about to ask `area` for, all at once, before it asks: a caller whose areas are
/// dear may compute them together (on every core), then answer each call from what it has.
using Prefetch = std::function<void(const std::vector<double>& levels)>;

/// `area` must be finite at the 15 Kronrod nodes of the panel (under the substitution of a kRoot end).
PanelIntegral integrate_panel(const std::function<double(double)>& area, const VolumePanel& panel,
                              const Prefetch& prefetch = nullptr);

struct SliceVolume {
  double volume = 0, error = 0;
  std::vector<PanelIntegral> panels;
  int evaluations = 0;  // calls of `area`
};

/// Consecutive panels (panels[k].b <= panels[k + 1].a), and the gaps between them by the trapezoid. While
/// the panels' error estimates add up to more than `tolerance`, the panel with the largest is split (at
/// most `max_splits` times, 30 evaluations each): where A is smooth halving shrinks |K15 - G7| by far, and
/// where one slice's area is off (a slice traced wrongly, though complete), its node is no longer one.
/// With `kink_width` > 0 the split is first sought at a kink of A that the panel's nodes show (a jump of A
/// or A' that no slice's shape reveals, as where a crease of the surface lies in a level plane): the gap
/// between two nodes where cubics through the nodes on either side disagree by far the most is bisected
/// (an evaluation a step) down to `kink_width`, and becomes a gap between the two parts. `panels` in the
/// result are the final ones. `prefetch` hears of each panel's nodes before they are evaluated.
SliceVolume integrate_slice_areas(const std::function<double(double)>& area,
                                  const std::vector<VolumePanel>& panels, double tolerance = 0,
                                  int max_splits = 0, double kink_width = 0,
                                  const Prefetch& prefetch = nullptr);

/// A value and an estimate of its error.
struct Integral {
  double value = 0, error = 0;
};

/// The integral over z of another function of the slices, g (a derivative of their areas, say), by the rule
/// that gave `volume`: its final panels, their nodes and substitutions, the caps out to the poles found for
/// the areas (on g's interpolant through the same nodes) and the trapezoid over the gaps. g is evaluated
/// at those levels only, so that it needs no slices that `volume` did not compute. The error estimate is
/// |K15 - G7| per panel, plus the caps' and the gaps' as for the areas.
Integral integrate_like(const std::function<double(double)>& g, const SliceVolume& volume);

}  // namespace frontier
