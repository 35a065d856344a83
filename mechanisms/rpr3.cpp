// A planar 3-RPR platform held at a constant orientation: three legs of variable length ρ_i, each from a
// base joint A_i to a platform joint at P + b_i, where P = (x, y) is the platform's reference point and the
// offsets b_i are fixed (the orientation does not change). Leg i closes when |P + b_i - A_i| = ρ_i, with
// ρ_i in [ρmin_i, ρmax_i] (prismatic, actuated).
//
// Three loop equations for two outputs: P is reachable when it lies in every annulus
// ρmin_i <= |P - (A_i - b_i)| <= ρmax_i, so the workspace is the intersection of three annuli and its
// boundary is made of their circles. No start is declared: one is found from the loop equations.
#include <cmath>

#include "frontier/mechanism.hpp"

namespace {

constexpr double kBase[6] = {0.0, 0.0, 4.0, 0.0, 1.5, 3.5};       // A_i = (kBase[2i], kBase[2i + 1])
constexpr double kOffset[6] = {-0.5, -0.3, 0.5, -0.3, 0.0, 0.6};  // b_i, the same way
constexpr double kShortest[3] = {1.0, 1.2, 0.8};                  // ρmin_i
constexpr double kLongest[3] = {4.0, 4.2, 3.8};                   // ρmax_i

}  // namespace

// u = P; v = the legs' inputs, ρ_i = c_i + r_i sin v_i; RW_i = |P + b_i - A_i|^2 - ρ_i^2.
void ResidualW(const double u[2], const double v[3], double RW[3]) {
  for (int i = 0; i < 3; ++i) {
    const double c = 0.5 * (kShortest[i] + kLongest[i]);
    const double r = 0.5 * (kLongest[i] - kShortest[i]);
    const double rho = c + r * sin(v[i]);
    const double dx = u[0] + kOffset[2 * i] - kBase[2 * i];
    const double dy = u[1] + kOffset[2 * i + 1] - kBase[2 * i + 1];
    RW[i] = dx * dx + dy * dy - rho * rho;
  }
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "planar 3-RPR platform at constant orientation, legs in [1, 4], [1.2, 4.2], [0.8, 3.8]";
  m.outputs = {"x", "y"};
  const char* names[3] = {"rho1", "rho2", "rho3"};
  for (int i = 0; i < 3; ++i)
    m.joints.push_back(frontier::limited_joint(names[i], kShortest[i], kLongest[i], "m"));
  return m;
}
