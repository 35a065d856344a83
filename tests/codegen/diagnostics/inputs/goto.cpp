void f(double x, double& y) {
  y = x;
  goto done;
done:
  y = 2 * y;
}
