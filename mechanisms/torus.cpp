// A point on a telescopic arm that turns about the vertical axis (yaw) and about a horizontal axis at
// distance a from it (roll), its length rho = b (1 + sin v) / 2 in [0, b]: the workspace is the solid torus
// of tube radius b about the circle of radius a, volume 2 pi^2 a b^2, whose slices z = c are annuli of area
// 4 pi a sqrt(b^2 - c^2). At its top and bottom the slices stay wide and grow thin (the annulus's width
// goes like the square root of the distance to the rim), unlike a ball's, which shrink to a point; the
// arm at rho = 0 is singular on the core circle, an interior barrier of the slice z = 0.
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y, z): the end-effector; v: yaw, roll, extension; RW: the closure; p: {a, b}.
void ResidualW(const double u[3], const double v[3], double RW[3], const double p[2]) {
  const double rho = 0.5 * p[1] * (1 + sin(v[2]));
  const double r = p[0] + rho * cos(v[1]);
  RW[0] = u[0] - r * cos(v[0]);
  RW[1] = u[1] - r * sin(v[0]);
  RW[2] = u[2] - rho * sin(v[1]);
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "telescopic arm on a yaw and a roll joint, length in [0, b] at distance a: a solid torus";
  m.outputs = {"x", "y", "z"};
  m.joints = {frontier::free_joint("yaw"), frontier::free_joint("roll"),
              frontier::limited_joint("extension", 0, 1)};  // rho / b, the same map as above
  m.parameters = {{"a", 2.0, "the radius of the core circle"}, {"b", 0.75, "the arm's full length"}};
  return m;
}
