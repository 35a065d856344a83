// Golden input: a for loop whose header declares and updates an active variable, a switch, and an
// assignment used as a value, so that a review sees the shape frontier-ad writes for each.
double header_and_switch(double x, int mode) {
  double s = 0.0;
  for (double t = x; t < 2.0; t *= 1.5) {
    if (t < 0.5) continue;
    s += t;
  }
  switch (mode) {
    case 0:
      s = s * x;
      break;
    default:
      s = -s;
  }
  double r;
  return r = (s = s * s) + x;
}
