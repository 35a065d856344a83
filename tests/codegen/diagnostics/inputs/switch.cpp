void f(double x, int mode, double& y) {
  switch (mode) {
    case 0:
      if (x > 0) {
        case 1: y = x;
      }
      break;
    default: y = -x;
  }
}
