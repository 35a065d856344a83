#include <cmath>
void f(double x, double& y) { y = std::erf(x); }
