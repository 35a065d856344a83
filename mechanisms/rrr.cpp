// The planar RRR arm of the paper (its section 4.1): three revolute joints in series, link lengths
// l = (4, 2, 1), every joint angle limited to [-pi/3, pi/3] by the smooth map theta_i = pi/3 * sin(v_i).
#include <cmath>

// u = (x, y): the end-effector; v: the joint inputs; RW: the two loop-closure residuals.
void ResidualW(const double u[2], const double v[3], double RW[2]) {
  constexpr double l1 = 4.0, l2 = 2.0, l3 = 1.0;
  const double t1 = M_PI / 3 * sin(v[0]);
  const double t2 = t1 + M_PI / 3 * sin(v[1]);
  const double t3 = t2 + M_PI / 3 * sin(v[2]);
  RW[0] = u[0] - (l1 * cos(t1) + l2 * cos(t2) + l3 * cos(t3));
  RW[1] = u[1] - (l1 * sin(t1) + l2 * sin(t2) + l3 * sin(t3));
}
