// Corpus input for frontier-ad: every math function of the derivative table, each inside a small
// expression so that the chain rule is exercised too.
//
// Checked by corpus_math_functions_test.cpp (as written, and with `double` mapped to a dual-number type);
// the test's points stay inside each function's domain and away from kinks and ties.
#include <algorithm>
#include <cmath>

using std::abs;

double math_sin(double x) { return sin(x * x + 1.0); }
double math_cos(double x) { return cos(2.0 * x) * x; }
double math_tan(double x) { return tan(x) + x; }
double math_asin(double x) { return asin(x * 0.5); }
double math_acos(double x) { return acos(x) * 2.0; }
double math_atan(double x) { return atan(x * x - 1.0); }
double math_atan2(double y, double x) { return atan2(y, x * 2.0); }
double math_sinh(double x) { return sinh(x) * x; }
double math_cosh(double x) { return cosh(x - 0.5); }
double math_tanh(double x) { return tanh(3.0 * x); }
double math_exp(double x) { return exp(-x * x); }
double math_log(double x) { return log(x * x + 0.5); }
double math_log10(double x) { return log10(x) * x; }
double math_sqrt(double x, double y) { return sqrt(x * x + y * y); }
double math_cbrt(double x) { return cbrt(x); }
double math_pow_active_base(double x) { return pow(x, 3.0) + pow(x, 2); }
double math_pow_active_exponent(double y) { return pow(2.0, y); }
double math_pow_both_active(double x, double y) { return pow(x, y); }
double math_hypot(double x, double y) { return hypot(x, y * 2.0); }
double math_fabs(double x) { return fabs(x - 0.25) * x; }
double math_abs(double x) { return abs(x) + x; }
double math_fmin(double x, double y) { return fmin(x, y) * 2.0; }
double math_fmax(double x, double y) { return fmax(x * x, y); }
double math_std_min(double x, double y) { return std::min(x, y) + x; }
double math_std_max(double x, double y) { return std::max(x, y) * y; }
double math_composition(double x) { return exp(sin(x)) * log(2.0 + cos(x)) / sqrt(1.0 + x * x); }
double math_constant_argument(double x) { return sin(0.5) * x + cos(x) * exp(1.0); }
double math_pow_integer_arguments(double x) { return pow(2, x) + pow(x, 2) + sqrt(2.0) * x; }
