// A planar 2R arm whose workspace area is known in closed form: l = (1, 0.6), q1 in [-pi/2, pi/2],
// q2 in [pi/6, 5pi/6]; the area is (b1 - a1) l1 l2 (cos a2 - cos b2) = pi * 0.6 * sqrt(3) = 3.264839...
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y): the end-effector; v: the joint inputs, q_i = c_i + r_i sin(v_i); p: the link lengths.
void ResidualW(const double u[2], const double v[2], double RW[2], const double p[2]) {
  const double q1 = M_PI / 2 * sin(v[0]);
  const double q2 = M_PI / 2 + M_PI / 3 * sin(v[1]);
  RW[0] = u[0] - (p[0] * cos(q1) + p[1] * cos(q1 + q2));
  RW[1] = u[1] - (p[0] * sin(q1) + p[1] * sin(q1 + q2));
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "planar 2R arm, l = (1, 0.6), q1 in [-pi/2, pi/2], q2 in [pi/6, 5pi/6]: area 3.264839";
  m.outputs = {"x", "y"};
  m.joints = {frontier::limited_joint("q1", -M_PI / 2, M_PI / 2),
              frontier::limited_joint("q2", M_PI / 6, 5 * M_PI / 6)};
  m.parameters = {{"l1", 1.0, "length of the first link"}, {"l2", 0.6, "length of the second link"}};
  // No start point: one is found from samples of the joint space.
  return m;
}
