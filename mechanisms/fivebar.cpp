// A planar five-bar: two actuated revolute joints on the base at A1 = (-d/2, 0) and A2 = (d/2, 0), each
// driving a proximal link of length a; two distal links of length b join the proximal links' ends
// B_i = A_i + a (cos q_i, sin q_i) at the end-effector P. The passive joints are eliminated: leg i closes
// when |P - B_i| = b.
//
// Without joint limits the workspace is the intersection of the two annuli a - b <= |P - A_i| <= a + b, whose
// boundary circles are the serial singularities (leg i stretched or folded). The parallel singularities are
// where the two distal links are aligned (P, B1 and B2 on one line): R_u, whose rows are 2 (P - B_i), is
// singular there.
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y): the end-effector; v = (q1, q2): the actuated joints; RW: one closure residual per leg;
// p = {d, a, b}: the base width and the proximal and distal lengths.
void ResidualW(const double u[2], const double v[2], double RW[2], const double p[3]) {
  const double b1x = -p[0] / 2 + p[1] * cos(v[0]);
  const double b1y = p[1] * sin(v[0]);
  const double b2x = p[0] / 2 + p[1] * cos(v[1]);
  const double b2y = p[1] * sin(v[1]);
  RW[0] = (u[0] - b1x) * (u[0] - b1x) + (u[1] - b1y) * (u[1] - b1y) - p[2] * p[2];
  RW[1] = (u[0] - b2x) * (u[0] - b2x) + (u[1] - b2y) * (u[1] - b2y) - p[2] * p[2];
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "planar five-bar, base d = 1, proximal a = 2, distal b = 1.6, actuated joints unlimited";
  m.outputs = {"x", "y"};
  m.joints = {frontier::free_joint("q1"), frontier::free_joint("q2")};
  m.parameters = {{"d", 1.0, "distance between the two base joints"},
                  {"a", 2.0, "length of the proximal links"},
                  {"b", 1.6, "length of the distal links"}};
  return m;
}
