void f(const double x[2], double y[2]) {
  double m[2][2] = {{1, 2}, {3, 4}};
  y[0] = m[0][0] * x[0];
  y[1] = x[1];
}
