// Corpus input for frontier-ad: arithmetic operators, assignments, constants, casts and passive variables.
//
// Every function here is differentiated at build time (see CMakeLists.txt) and checked against finite
// differences and dual numbers by corpus_arithmetic_test.cpp, which also includes this file twice: once as
// written and once with `double` mapped to a dual-number type. So the code must stay valid for both.
#include <cmath>

constexpr double kGravity = 9.81;
const double kHalf = 0.5;

double sum_and_difference(double x, double y) { return x + y - 2.0 * x; }

double product_of_three(double x, double y) { return x * y * x; }

double quotient(double x, double y) { return (x + 1.0) / (y * y + 1.0); }

double quotient_of_products(double x, double y) { return (x * y) / (x - y * y); }

double unary_signs(double x) { return -x * -(x + 1.0) + (+x); }

double compound_add_sub(double x, double y) {
  double s = x;
  s += y * y;
  s -= x * y;
  s += 2.0;
  return s;
}

double compound_mul_div(double x, double y) {
  double s = x + 1.0;
  s *= y;
  s /= x * x + 2.0;
  s *= 3.0;
  s /= 2.0;
  return s;
}

double self_assignment(double x) {
  double s = x;
  s = s * s + s;
  s = s / (1.0 + s * s);
  s = s - s * x;
  return s;
}

double conditional_expression(double x, double y) { return x > y ? x * y : x - y; }

double nested_conditional(double x) { return x < -0.5 ? x * x : (x < 0.5 ? 2.0 * x : x * x * x); }

double literal_and_constexpr(double x) {
  constexpr double k = 2.5;
  const double c = 0.5;
  return k * x + c * x * x + M_PI * x + 1e-1 * x;
}

double global_constants(double x, double y) { return kGravity * x * y + kHalf * y; }

double integer_parameter(double x, int n) {
  const int half = n / 2;
  return n * x + x / n + half * x * x;
}

double explicit_casts(double x) {
  const int n = static_cast<int>(3.9);
  const double s = static_cast<double>(n) * x;
  return s + double(n) * x * x + static_cast<double>(x);
}

double increments(double x) {
  double s = x * x;
  s++;
  ++s;
  s--;
  int k = 0;
  ++k;
  k++;
  return s * k;
}

double boolean_flag(double x, double y) {
  const bool bigger = x > y;
  double r = x * 2.0;
  if (bigger && !(y > 10.0)) r = y * y;
  return r;
}

double long_expression(double x, double y, double z) {
  return (x * y - z) * (x + y * z) / (1.0 + x * x) - (z - x) * (y - 1.0) * 0.25 + x / y / z;
}

// Generated names (tmp, nd, nbdirs, xd) must not collide with the user's.
double name_collisions(double x, double xd, double tmp, double nd) {
  const double nbdirs = x * xd + tmp;
  return nbdirs * nd + x * x;
}

// Only x is an independent: y contributes to the value but not to the tangent.
double independent_subset(double x, double y) { return x * y + y * y; }

double passive_locals(double x) {
  double scale = 3.0;
  scale = scale * 2.0;
  double offset = scale - 1.0;
  return scale * x + offset;
}

// Divisions by integers: the tangent's 1 / n must not be an integer division.
double division_by_integer(double x, int n) {
  double s = x / 2 + x / 4.0;
  s /= n;
  s /= 2;
  return s + x / (n * 2);
}

constexpr int kCount = 3;
const double kWeights[3] = {1.0, 2.0, 3.0};
constexpr double kOffsets[2] = {0.5, 1.5};

double constant_arrays(double x) {
  double s = 0.0;
  for (int i = 0; i < kCount; ++i) s += kWeights[i] * x * x + kOffsets[i % 2];
  return s;
}

// The integer part is piecewise constant: its derivative is zero between the jumps.
double floating_to_integer_cast(double x) {
  const int k = static_cast<int>(x * 3.0);
  return k * x + x;
}

// y is not an independent, but it is assigned an active value.
double by_value_parameter_made_active(double x, double y) {
  y = y * x;
  return y + x;
}

double multiple_declarators(double x) {
  double a = x, b = a * 2.0;
  return a * b;
}

double self_multiply_and_divide(double x) {
  double s = x;
  s *= s;
  s /= s + 1.0;
  return s;
}

// Assignments used as values (issue 24): the inner assignment happens first, and its variable is the value.
double assignment_as_value(double x, double y) {
  double s;
  double r;
  r = (s = x * y) + 1.0;
  double t = (s += x) * r;
  return t * s;
}

double return_of_assignment(double x) {
  double r;
  return r = x * x + 1.0;
}

double chained_assignment(double x) {
  double a;
  double b;
  a = b = x * 2.0;
  double c = 1.0;
  a += c *= b;
  return a * b + c;
}

// A character literal compared with a passive char, as a mode flag.
double character_literal(double x, char mode) {
  if (mode == 'a') return x * x;
  const char other = 'b';
  return mode == other ? sin(x) : x;
}

// Passive values that change a variable, inside an expression that has a derivative: their text would be
// written twice (as the factor of a partial derivative and in the primal statement), so each runs once, before
// the statement. Found by the random differential test (s0 = (s2 = -s2) * x[0] negated s2 twice).
double passive_side_effects_in_product(double x) {
  double s = 1.0;
  int k = 0;
  double r = 0.0;
  for (int i = 0; i < 3; ++i) r += (s = -s) * x + x * (k++);
  return r + k;
}
