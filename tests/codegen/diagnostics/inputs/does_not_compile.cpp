void f(double x, double& y) { y = x * undeclared_gain; }
