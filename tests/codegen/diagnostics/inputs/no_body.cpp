double external_model(double a);
void f(double x, double& y) { y = 3 * external_model(x); }
