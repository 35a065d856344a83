void f(double x, int mode, double& y) {
  switch (mode) {
    case 0: y = x; break;
    default: y = -x;
  }
}
