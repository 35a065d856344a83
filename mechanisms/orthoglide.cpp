// The Orthoglide of the paper (its section 4.2): a translational parallel robot whose end-effector
// P = (x, y, z) is joined by three legs of length l to three prismatic joints, each moving along one
// coordinate axis, rho_i in [0, 2] written rho_i = 1 + sin(v_i). Leg i closes when |P - rho_i e_i| = l.
//
// The workspace is the intersection of three capsules of radius l around the segments [0, 2 e_i]. Its
// boundary is made of cylinders of radius l (a leg orthogonal to its axis) and of spheres of radius l around
// the joints at their limits (rho_i = 0 or 2); the sphere around the origin lies inside the other two
// capsules, so where it is not outer boundary it is an interior barrier.
#include <cmath>

#include "frontier/mechanism.hpp"

// u = (x, y, z): the end-effector; v: the joint inputs; RW: one closure residual per leg; p: {l}.
void ResidualW(const double u[3], const double v[3], double RW[3], const double p[1]) {
  const double r1 = 1 + sin(v[0]);
  const double r2 = 1 + sin(v[1]);
  const double r3 = 1 + sin(v[2]);
  RW[0] = (u[0] - r1) * (u[0] - r1) + u[1] * u[1] + u[2] * u[2] - p[0] * p[0];
  RW[1] = u[0] * u[0] + (u[1] - r2) * (u[1] - r2) + u[2] * u[2] - p[0] * p[0];
  RW[2] = u[0] * u[0] + u[1] * u[1] + (u[2] - r3) * (u[2] - r3) - p[0] * p[0];
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "Orthoglide: three legs of length l on prismatic joints along x, y, z, rho_i in [0, 2]";
  m.outputs = {"x", "y", "z"};
  for (const char* name : {"rho1", "rho2", "rho3"})
    m.joints.push_back(frontier::limited_joint(name, 0, 2, "m"));
  m.parameters = {{"l", 1.0, "length of the legs"}};
  // No start point: each slice finds its own from samples of the joint space.
  return m;
}
