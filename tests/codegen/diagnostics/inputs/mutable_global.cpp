double gain = 2.0;
void f(double x, double& y) { y = gain * x; }
