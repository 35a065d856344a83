void ResidualW(const double* u, const double v[2], double RW[2]) {
  RW[0] = u[0] - v[0];
  RW[1] = u[1] - v[1];
}
