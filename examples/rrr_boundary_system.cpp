// Evaluates the RRR boundary system that frontier-ad generated from mechanisms/rrr.cpp (the paper's
// eq. 5 and 6) at the paper's start point and at a point off the boundary, and prints what the
// continuation will work with: RW, the Jacobian R_v (the tangent seeded with the identity), (R_v)^T xi
// and xi.xi - 1.
#include <cstdio>

#include "rrr.hpp"

namespace {

constexpr double kLinks[3] = {4.0, 2.0, 1.0};  // the parameters of mechanisms/rrr.cpp

void show(const char* title, const double u[2], const double v[3], const double xi[2]) {
  const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // nbdirs = 3 directions: the identity
  double rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
  frontier::mechanisms::rrr::ResidualW_d(u, v, vd, xi, rw, rwd, rwtxi, rwtxid, nxi, kLinks, 3);
  std::printf("%s\n  u = (%g, %g), v = (%g, %g, %g), xi = (%g, %g)\n", title, u[0], u[1], v[0], v[1], v[2],
              xi[0], xi[1]);
  std::printf("  RW           = (% .3e, % .3e)\n", rw[0], rw[1]);
  std::printf("  R_v          = [% .6f % .6f % .6f]\n                 [% .6f % .6f % .6f]\n", rwd[0], rwd[1],
              rwd[2], rwd[3], rwd[4], rwd[5]);
  std::printf("  (R_v)^T xi   = (% .3e, % .3e, % .3e)\n", rwtxid[0], rwtxid[1], rwtxid[2]);
  std::printf("  xi.xi - 1    = % .3e\n\n", nxi);
}

}  // namespace

int main() {
  const double u0[2] = {7, 0}, v0[3] = {0, 0, 0}, xi0[2] = {1, 0};
  show("The paper's start point, the arm stretched along x (on the boundary: every residual is 0):", u0, v0, xi0);
  // Another configuration: its end-effector position from the residual itself (RW = u - position).
  const double v1[3] = {0.3, -0.2, 0.5}, xi1[2] = {0.6, 0.8}, origin[2] = {0, 0};
  double minus_position[2];
  frontier::mechanisms::rrr::ResidualW(origin, v1, minus_position, kLinks);
  const double u1[2] = {-minus_position[0], -minus_position[1]};
  show("A configuration inside the workspace (RW = 0, but (R_v)^T xi is not: no motion is impeded):", u1, v1,
       xi1);
  return 0;
}
