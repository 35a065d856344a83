void f(const double x[3], double& y) {
  const double w[3] = {1, 2, 3};
  y = 0;
  for (double wi : w) y += wi * x[0];
}
