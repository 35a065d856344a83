// Forward kinematics written out independently of the importer, as the URDF specification and the DH
// conventions define them, for the tests' robots: 4x4 homogeneous transforms, rotations by Rodrigues'
// formula and roll-pitch-yaw as Rz(yaw) Ry(pitch) Rx(roll).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace frontier::import::oracle {

inline Eigen::Matrix4d translation(double x, double y, double z) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(0, 3) = x, T(1, 3) = y, T(2, 3) = z;
  return T;
}

// The turn by q about the axis (ax, ay, az), normalised here.
inline Eigen::Matrix4d turn(double ax, double ay, double az, double q) {
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  const double x = ax / n, y = ay / n, z = az / n, c = std::cos(q), s = std::sin(q), C = 1 - c;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(0, 0) = c + x * x * C, T(0, 1) = x * y * C - z * s, T(0, 2) = x * z * C + y * s;
  T(1, 0) = y * x * C + z * s, T(1, 1) = c + y * y * C, T(1, 2) = y * z * C - x * s;
  T(2, 0) = z * x * C - y * s, T(2, 1) = z * y * C + x * s, T(2, 2) = c + z * z * C;
  return T;
}

inline Eigen::Matrix4d rpy(double roll, double pitch, double yaw) {
  return turn(0, 0, 1, yaw) * turn(0, 1, 0, pitch) * turn(1, 0, 0, roll);
}

// <origin xyz rpy>.
inline Eigen::Matrix4d origin(double x, double y, double z, double roll, double pitch, double yaw) {
  return translation(x, y, z) * rpy(roll, pitch, yaw);
}

inline Eigen::Matrix4d dh_standard(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
  return T;
}

inline Eigen::Matrix4d dh_modified(double alpha, double a, double theta, double d) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st, 0, a, st * ca, ct * ca, -sa, -sa * d, st * sa, ct * sa, ca, ca * d, 0, 0, 0, 1;
  return T;
}

inline Eigen::Vector3d point(const Eigen::Matrix4d& T) { return T.block<3, 1>(0, 3); }

// The flange of data/spatial_arm.urdf, transform by transform as the file says, its mimic joint j4 =
// 0.5 j2 + 0.1.
inline Eigen::Vector3d spatial_arm(double q1, double q2, double slide) {
  const double q4 = 0.5 * q2 + 0.1;
  const Eigen::Matrix4d T = origin(0.1, -0.2, 0.3, 0, 0, 0.5) * origin(0, 0, 0.4, 0.1, 0.2, 0.3) *
                            turn(0, 0, 1, q1) * origin(0.05, 0, 0.2, -M_PI / 2, 0, 0) *
                            turn(0.6, 0, 0.8, q2) * origin(0.3, 0.1, 0, 0, 0.4, 0) *
                            translation(slide, 0, 0) * origin(0, 0, 0.25, 0, 0, 0) * turn(0, 1, 0, q4) *
                            origin(0.2, 0, 0.05, 0, 0.3, 0);
  return point(T);
}

}  // namespace frontier::import::oracle
