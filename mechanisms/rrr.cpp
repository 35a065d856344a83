// The planar RRR arm of the paper (its section 4.1): three revolute joints in series, link lengths
// l = (4, 2, 1), every joint angle limited to [-pi/3, pi/3] by the smooth map theta_i = pi/3 * sin(v_i).
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y): the end-effector; v: the joint inputs; RW: the two loop-closure residuals; p: the link lengths.
void ResidualW(const double u[2], const double v[3], double RW[2], const double p[3]) {
  const double t1 = M_PI / 3 * sin(v[0]);
  const double t2 = t1 + M_PI / 3 * sin(v[1]);
  const double t3 = t2 + M_PI / 3 * sin(v[2]);
  RW[0] = u[0] - (p[0] * cos(t1) + p[1] * cos(t2) + p[2] * cos(t3));
  RW[1] = u[1] - (p[0] * sin(t1) + p[1] * sin(t2) + p[2] * sin(t3));
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "planar RRR arm of the paper, l = (4, 2, 1), joints limited to [-pi/3, pi/3]";
  m.outputs = {"x", "y"};
  for (const char* name : {"theta1", "theta2", "theta3"})
    m.joints.push_back(frontier::limited_joint(name, -M_PI / 3, M_PI / 3));
  m.parameters = {{"l1", 4.0, "length of the first link"},
                  {"l2", 2.0, "length of the second link"},
                  {"l3", 1.0, "length of the third link"}};
  // The arm stretched along x, its normal xi = (1, 0): the paper's start.
  m.start = {7, 0, 0, 0, 0, 1, 0};
  return m;
}
