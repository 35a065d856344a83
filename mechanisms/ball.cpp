// A point on a telescopic leg: the leg turns about a ball joint at the origin, its azimuth and elevation
// free, and its length is rho = l (1 + sin v) / 2 in [0, l]. The workspace is the ball of radius l, volume
// 4 pi l^3 / 3, whose slices z = c are discs of area pi (l^2 - c^2): a solid with a closed-form volume and
// point poles, for the surface. Its other singular configurations (the leg along the z axis, where the
// azimuth does nothing, and rho = 0) meet a slice in a single point at most.
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y, z): the end-effector; v: azimuth, elevation, extension; RW: the closure; p: {l}.
void ResidualW(const double u[3], const double v[3], double RW[3], const double p[1]) {
  const double rho = 0.5 * p[0] * (1 + sin(v[2]));
  RW[0] = u[0] - rho * cos(v[1]) * cos(v[0]);
  RW[1] = u[1] - rho * cos(v[1]) * sin(v[0]);
  RW[2] = u[2] - rho * sin(v[1]);
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "telescopic leg on a ball joint, free azimuth and elevation, length in [0, l]: a ball";
  m.outputs = {"x", "y", "z"};
  m.joints = {frontier::free_joint("azimuth"), frontier::free_joint("elevation"),
              frontier::limited_joint("extension", 0, 1)};  // rho / l, the same map as above
  m.parameters = {{"l", 1.5, "the leg's full length"}};
  // No start point: each slice finds its own from samples of the joint space.
  return m;
}
