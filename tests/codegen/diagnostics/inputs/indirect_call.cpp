double twice(double a) { return 2 * a; }
void f(double x, double& y) {
  double (*g)(double) = twice;
  y = g(x);
}
