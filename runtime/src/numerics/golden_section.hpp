// Golden-section search: the one-dimensional minimiser of the runtime's searches along a curve (a fold's
// speed minimum, a test function's dip, the closest point of a patch, a chord's farthest arc point). It
// needs no derivative and one new evaluation a step, and it converges to a local minimum of any function
// that is unimodal in the bracket, V-shaped ones included, where Newton's method would not.
#pragma once

#include <cmath>

namespace frontier::numerics {

struct GoldenSection {
  int max_iterations = 100;
  // The search stops once the bracket [lo, hi] is at most width * (reference + |hi|) wide, or
  // width * reference with `relative` false.
  double width = 1e-15;
  double reference = 1;
  bool relative = true;
  // On equal values the minimum is taken to lie left of the right inner point (the bracket keeps [lo, x2]).
  bool ties_left = false;
};

/// The middle of the bracket that golden-section search for a minimum of f in [lo, hi] ends with.
template <class F>
double golden_section_minimum(const F& f, double lo, double hi, const GoldenSection& options) {
  constexpr double kGolden = 0.6180339887498949;  // (sqrt(5) - 1) / 2
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  const auto wide = [&options](double a, double b) {
    return b - a > options.width * (options.reference + (options.relative ? std::fabs(b) : 0.0));
  };
  for (int it = 0; it < options.max_iterations && wide(lo, hi); ++it) {
    if (f1 < f2 || (options.ties_left && f1 == f2)) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - kGolden * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + kGolden * (hi - lo), f2 = f(x2);
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace frontier::numerics
