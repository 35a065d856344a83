// A Delta robot (Clavel's parallel arm): three actuated upper arms of length L at 0°, 120° and 240° on a base
// circle of radius R, each driving a parallelogram forearm of length l down to a platform joint at P + r e_i,
// where e_i is the arm's radial direction and P = (x, y, z) the platform's centre. The parallelograms keep
// the platform parallel to the base, so P is the whole of the output.
//
// Arm i swings in the vertical plane through e_i: its elbow is E_i = (R + L cos θ_i) e_i - L sin θ_i ẑ
// (θ_i > 0 below the base plane), and its loop closes when |P + r e_i - E_i| = l. Each arm angle is limited
// to [-π/6, π/2]. Three loop equations for three outputs; no start is declared.
#include <cmath>

#include "frontier/mechanism.hpp"

namespace {

constexpr double kBaseRadius = 1.0;      // R
constexpr double kPlatformRadius = 0.3;  // r
constexpr double kUpperArm = 1.0;        // L
constexpr double kForearm = 2.0;         // l

}  // namespace

// u = P; v = the arms' inputs, θ_i = c + r sin v_i; RW_i = |P + r e_i - E_i|^2 - l^2.
void ResidualW(const double u[3], const double v[3], double RW[3]) {
  const double c = M_PI / 6;  // the middle of [-π/6, π/2]
  const double h = M_PI / 3;  // its half-width
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    const double theta = c + h * sin(v[i]);
    const double reach = kBaseRadius + kUpperArm * cos(theta) - kPlatformRadius;
    const double dx = u[0] - reach * cos(a);
    const double dy = u[1] - reach * sin(a);
    const double dz = u[2] + kUpperArm * sin(theta);
    RW[i] = dx * dx + dy * dy + dz * dz - kForearm * kForearm;
  }
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "Delta robot, base radius 1, platform radius 0.3, arms 1 and 2, arm angles in [-pi/6, pi/2]";
  m.outputs = {"x", "y", "z"};
  for (const char* name : {"theta1", "theta2", "theta3"})
    m.joints.push_back(frontier::limited_joint(name, -M_PI / 6, M_PI / 2));
  return m;
}
