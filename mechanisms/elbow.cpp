// A spatial elbow arm: a yaw joint about the vertical axis carries a shoulder and an elbow that turn about
// horizontal axes, both within limits, links l1 and l2. The workspace is the solid of revolution of the
// shoulder-elbow arm's planar region (in the radius-height half-plane) about the vertical axis: its slices
// z = c are annuli, or sets of annuli, whose radii are the planar region's section at height c, and its
// volume is 2 pi times the region's first moment about the axis (Pappus). The limits keep the region off
// the axis (radius > 0) and the elbow off its straight and folded configurations, so that its only
// singular configurations are the four joint limits; the top of the region is a smooth arc (the slices
// thin out like a square root there) and its bottom a corner where two limits meet.
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y, z): the wrist; v: yaw, shoulder, elbow; RW: the closure; p: {l1, l2}.
void ResidualW(const double u[3], const double v[3], double RW[3], const double p[2]) {
  const double shoulder = 0.6 * sin(v[1]);     // in [-0.6, 0.6]
  const double elbow = 0.8 + 0.6 * sin(v[2]);  // in [0.2, 1.4]
  const double r = p[0] * cos(shoulder) + p[1] * cos(shoulder + elbow);
  const double h = p[0] * sin(shoulder) + p[1] * sin(shoulder + elbow);
  RW[0] = u[0] - r * cos(v[0]);
  RW[1] = u[1] - r * sin(v[0]);
  RW[2] = u[2] - h;
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "yaw, shoulder and elbow with limits, links l1 and l2: a solid of revolution";
  m.outputs = {"x", "y", "z"};
  m.joints = {frontier::free_joint("yaw"), frontier::limited_joint("shoulder", -0.6, 0.6),
              frontier::limited_joint("elbow", 0.2, 1.4)};
  m.parameters = {{"l1", 1.0, "the upper arm"}, {"l2", 0.8, "the forearm"}};
  return m;
}
