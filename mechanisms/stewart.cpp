// A Gough-Stewart platform held at a constant orientation: six legs of variable length ρ_i, each from a base
// joint A_i to a platform joint at P + b_i, where P = (x, y, z) is the platform's reference point and the
// offsets b_i are fixed. Leg i closes when |P + b_i - A_i| = ρ_i, with ρ_i in [ρmin, ρmax] (prismatic,
// actuated).
//
// Six loop equations for three outputs: P is reachable when it lies in every spherical shell
// ρmin <= |P - (A_i - b_i)| <= ρmax, so every slice z = const of the workspace is an intersection of six
// annuli. The base joints are paired near 0°, 120° and 240° on a circle of radius 2, the platform's near
// 60°, 180° and 300° on a circle of radius 1. No start is declared.
#include <cmath>

#include "frontier/mechanism.hpp"

namespace {

// Angles in degrees of the base joints (radius 2) and of the platform joints (radius 1).
constexpr double kBaseAngle[6] = {-12.0, 12.0, 108.0, 132.0, 228.0, 252.0};
constexpr double kPlatformAngle[6] = {-48.0, 48.0, 72.0, 168.0, 192.0, 288.0};
constexpr double kBaseRadius = 2.0;
constexpr double kPlatformRadius = 1.0;
constexpr double kShortest = 2.0;  // ρmin
constexpr double kLongest = 3.0;   // ρmax

}  // namespace

// u = P; v = the legs' inputs, ρ_i = c + r sin v_i; RW_i = |P + b_i - A_i|^2 - ρ_i^2.
void ResidualW(const double u[3], const double v[6], double RW[6]) {
  const double c = 0.5 * (kShortest + kLongest);
  const double r = 0.5 * (kLongest - kShortest);
  for (int i = 0; i < 6; ++i) {
    const double a = kBaseAngle[i] * M_PI / 180;
    const double b = kPlatformAngle[i] * M_PI / 180;
    const double rho = c + r * sin(v[i]);
    const double dx = u[0] + kPlatformRadius * cos(b) - kBaseRadius * cos(a);
    const double dy = u[1] + kPlatformRadius * sin(b) - kBaseRadius * sin(a);
    RW[i] = dx * dx + dy * dy + u[2] * u[2] - rho * rho;
  }
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "Gough-Stewart platform at constant orientation, six legs in [2, 3]";
  m.outputs = {"x", "y", "z"};
  const char* names[6] = {"rho1", "rho2", "rho3", "rho4", "rho5", "rho6"};
  for (const char* name : names) m.joints.push_back(frontier::limited_joint(name, kShortest, kLongest, "m"));
  return m;
}
