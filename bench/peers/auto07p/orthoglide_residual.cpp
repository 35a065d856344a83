// orthoglide_residual.cpp: the boundary residual of points of an Orthoglide z-slice in Frontier's own
// boundary system, the counterpart of residual.cpp for orthoglide.f90.
//
// Reads points x y z v1 v2 v3 xi1 xi2 xi3, one per line ('#' lines are skipped), from the file given as the
// first argument, evaluates the boundary residual (RW, (R_v)^T xi, xi.xi - 1; 7 equations) with the code
// frontier-ad generated from mechanisms/orthoglide.cpp (generated/orthoglide.hpp), in double precision, and
// prints one JSON object: the number of points, the largest |R|_inf and the point where it occurs. The slice
// equation z - c is not part of Frontier's boundary system; analyze.py checks it apart.
//
// With --sigma-min (before the file) it also reports the largest over the points of the smallest singular
// value of the 8x9 Jacobian of the slice system (the boundary system and z - c; central differences, step
// 1e-6): zero at an exact branch point, and zero all along a curve where the slice system is singular.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "orthoglide.hpp"

namespace {

constexpr int kN = 9;  // unknowns
constexpr int kE = 7;  // equations of the boundary system

// The boundary residual at one point: the only call of the generated routine.
Eigen::Matrix<double, kE, 1> boundary_system(const double x[kN]) {
  const double u[3] = {x[0], x[1], x[2]};
  const double v[3] = {x[3], x[4], x[5]};
  const double Xi[3] = {x[6], x[7], x[8]};
  const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // seeding with the identity: RWtXid = (R_v)^T Xi
  const double leg[1] = {1.0};                       // the parameter l of mechanisms/orthoglide.cpp
  double RW[3], RWd[9], RWtXi = 0.0, RWtXid[3], nXi = 0.0;
  frontier::mechanisms::orthoglide::ResidualW_d<double>(u, v, vd, Xi, RW, RWd, RWtXi, RWtXid, nXi, leg, 3);
  Eigen::Matrix<double, kE, 1> r;
  r << RW[0], RW[1], RW[2], RWtXid[0], RWtXid[1], RWtXid[2], nXi;
  return r;
}

double slice_sigma_min(const double x[kN]) {
  constexpr double h = 1e-6;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(kE + 1, kN);
  for (int k = 0; k < kN; ++k) {
    double xp[kN], xm[kN];
    for (int i = 0; i < kN; ++i) xp[i] = xm[i] = x[i];
    xp[k] += h;
    xm[k] -= h;
    J.block(0, k, kE, 1) = (boundary_system(xp) - boundary_system(xm)) / (2 * h);
  }
  J(kE, 2) = 1.0;  // z - c
  const Eigen::MatrixXd Jt = J.transpose();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Jt).singularValues()(kE);
}

void print_number(double value) {
  if (std::isfinite(value)) {
    std::printf("%.6e", value);
  } else {
    std::printf("null");
  }
}

}  // namespace

int main(int argc, char** argv) {
  int arg = 1;
  const bool sigma = argc > arg && std::string(argv[arg]) == "--sigma-min";
  if (sigma) ++arg;
  if (argc <= arg) {
    std::cerr << "usage: orthoglide_residual [--sigma-min] POINTS\n";
    return 2;
  }
  std::ifstream in(argv[arg]);
  if (!in) {
    std::cerr << "orthoglide_residual: cannot read " << argv[arg] << "\n";
    return 2;
  }
  double sigma_max = 0.0, worst = 0.0, worst_x[kN] = {};
  long count = 0, worst_line = -1, line_no = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double x[kN];
    int n = 0;
    while (n < kN && fields >> x[n]) ++n;
    if (n != kN) {
      std::cerr << "orthoglide_residual: line " << line_no << " does not hold 9 numbers\n";
      return 2;
    }
    const double r = boundary_system(x).cwiseAbs().maxCoeff();
    if (sigma) sigma_max = std::fmax(sigma_max, slice_sigma_min(x));
    if (worst_line < 0 || (!std::isnan(worst) && (std::isnan(r) || r > worst))) {
      worst = r;
      worst_line = line_no;
      for (int i = 0; i < kN; ++i) worst_x[i] = x[i];
    }
    ++count;
  }
  std::printf("{\"points\": %ld, \"max_residual\": ", count);
  print_number(worst);
  std::printf(", \"worst_line\": %ld, \"worst_point\": [", worst_line);
  for (int i = 0; i < kN; ++i) std::printf("%s%.17g", i ? ", " : "", worst_x[i]);
  std::printf("]");
  if (sigma) {
    std::printf(", \"max_sigma_min\": ");
    print_number(sigma_max);
  }
  std::printf("}\n");
  return 0;
}
