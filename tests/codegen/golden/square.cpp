// The smallest case: a scalar input by value, a scalar output by reference.
void square(double x, double& y) { y = x * x; }
