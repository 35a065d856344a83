void f(double x, int n, double& y) { y = n * x; }
