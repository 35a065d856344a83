// residual.cpp: the boundary residual of points of the RRR arm in Frontier's own boundary system.
//
// Reads points u1 u2 v1 v2 v3 xi1 xi2, one per line (whitespace-separated; '#' lines are skipped), from
// the file given as the first argument, evaluates the boundary residual (RW, (R_v)^T xi, xi.xi - 1) with
// the code frontier-ad generated from mechanisms/rrr.cpp (generated/rrr.hpp), in double precision, and
// prints one JSON object: the number of points, the largest |R|_inf and the point where it occurs. With a
// second argument it also writes |R|_inf of every point, one per line, to that file.
//
// With --sigma-min (before the file) it also reports, for points meant to be branch points, the largest
// over the points of the smallest singular value of the 6x7 Jacobian of the residual: zero at an exact
// branch point, and growing in proportion to the distance along the curve of a point that is on the curve
// but not at the branch point, which the residual alone cannot see. The Jacobian is taken by central
// differences of the generated residual (step 1e-6, error ~1e-11, far below the values that matter).
//
// The AUTO peer's own Fortran residual is not used here on purpose: the figure is meant to say how well
// AUTO's points solve the system Frontier solves, so it comes from the same generated code.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <Eigen/Dense>

#include "rrr.hpp"

namespace {

// The boundary residual (RW, (R_v)^T Xi, Xi.Xi - 1) at one point. The only call of the generated routine:
// if its signature changes, this is the one place to adapt.
Eigen::Matrix<double, 6, 1> boundary_system(const double x[7]) {
  const double u[2] = {x[0], x[1]};
  const double v[3] = {x[2], x[3], x[4]};
  const double Xi[2] = {x[5], x[6]};
  // Seeding vd with the identity makes RWd the Jacobian R_v and RWtXid the vector (R_v)^T Xi.
  const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double links[3] = {4.0, 2.0, 1.0};  // the parameters p of mechanisms/rrr.cpp, at their defaults
  double RW[2], RWd[6], RWtXi = 0.0, RWtXid[3], nXi = 0.0;
  frontier::mechanisms::rrr::ResidualW_d<double>(u, v, vd, Xi, RW, RWd, RWtXi, RWtXid, nXi, links, 3);
  Eigen::Matrix<double, 6, 1> r;
  r << RW[0], RW[1], RWtXid[0], RWtXid[1], RWtXid[2], nXi;
  return r;
}

double boundary_residual(const double x[7]) { return boundary_system(x).cwiseAbs().maxCoeff(); }

double jacobian_sigma_min(const double x[7]) {
  constexpr double h = 1e-6;
  Eigen::Matrix<double, 6, 7> J;
  for (int k = 0; k < 7; ++k) {
    double xp[7], xm[7];
    for (int i = 0; i < 7; ++i) xp[i] = xm[i] = x[i];
    xp[k] += h;
    xm[k] -= h;
    J.col(k) = (boundary_system(xp) - boundary_system(xm)) / (2 * h);
  }
  // The SVD of the tall transpose (7x6), dynamic-size: Eigen's fixed-size SVD of the wide 6x7 matrix gave
  // wrong singular values here (and a may-be-uninitialized warning from its preconditioner).
  const Eigen::MatrixXd Jt = J.transpose();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Jt).singularValues()(5);
}

void print_number(double value) {
  if (std::isfinite(value)) {
    std::printf("%.6e", value);
  } else {
    std::printf("null");  // JSON has no NaN
  }
}

}  // namespace

int main(int argc, char** argv) {
  int arg = 1;
  const bool sigma = argc > arg && std::string(argv[arg]) == "--sigma-min";
  if (sigma) ++arg;
  if (argc <= arg) {
    std::cerr << "usage: residual [--sigma-min] POINTS [PER_POINT_OUT]\n";
    return 2;
  }
  std::ifstream in(argv[arg]);
  if (!in) {
    std::cerr << "residual: cannot read " << argv[arg] << "\n";
    return 2;
  }
  std::ofstream per_point;
  if (argc > arg + 1) per_point.open(argv[arg + 1]);
  double sigma_max = 0.0;
  long count = 0, worst_line = -1, line_no = 0;
  double worst = 0.0, worst_x[7] = {0, 0, 0, 0, 0, 0, 0};
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double x[7];
    int n = 0;
    while (n < 7 && fields >> x[n]) ++n;
    if (n != 7) {
      std::cerr << "residual: line " << line_no << " does not hold 7 numbers\n";
      return 2;
    }
    const double r = boundary_residual(x);
    if (sigma) sigma_max = std::fmax(sigma_max, jacobian_sigma_min(x));
    if (per_point.is_open()) per_point << r << "\n";
    // A NaN must not hide behind a comparison: the first NaN becomes the worst point and stays it.
    if (worst_line < 0 || (!std::isnan(worst) && (std::isnan(r) || r > worst))) {
      worst = r;
      worst_line = line_no;
      for (int i = 0; i < 7; ++i) worst_x[i] = x[i];
    }
    ++count;
  }
  std::printf("{\"points\": %ld, \"max_residual\": ", count);
  print_number(worst);
  std::printf(", \"worst_line\": %ld, \"worst_point\": [", worst_line);
  for (int i = 0; i < 7; ++i) std::printf("%s%.17g", i ? ", " : "", worst_x[i]);
  std::printf("]");
  if (sigma) {
    std::printf(", \"max_sigma_min\": ");
    print_number(sigma_max);
  }
  std::printf("}\n");
  return 0;
}
