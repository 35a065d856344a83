// A value-returning helper called with an active argument, a loop accumulating into an output array, and a
// passive constant.
#include <cmath>

constexpr double kScale = 0.5;

double radius(double a, double b) { return std::sqrt(a * a + b * b); }

void polar(const double p[2], double out[2]) {
  out[0] = kScale * radius(p[0], p[1]);
  out[1] = 0;
  for (int i = 0; i < 2; ++i) out[1] += std::atan2(p[1], p[0]) / (i + 1);
}
