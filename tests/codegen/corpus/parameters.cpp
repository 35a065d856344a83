// Corpus input for frontier-ad: parameters by value, pointer, sized array, reference and const reference,
// inputs that are also outputs, outputs that do or do not depend on the independents.
//
// Checked by corpus_parameters_test.cpp (as written, and with `double` mapped to a dual-number type).
#include <cmath>

void scale_pointer(const double* x, double* y, int n) {
  for (int i = 0; i < n; ++i) y[i] = 2.0 * x[i] * x[(i + 1) % n];
}

void cross_product(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

void polar_to_cartesian(double r, double theta, double& x, double& y) {
  x = r * cos(theta);
  y = r * sin(theta);
}

double const_reference(const double& x, const double& y) { return x * x + x * y; }

double modified_by_value(double x) {
  x = x * x;
  x += 1.0;
  return x * 3.0;
}

// acc is an output only: its incoming value is not an independent.
void accumulate_into_reference(double x, double& acc) { acc += x * x; }

void accumulate_into_pointer(double x, double* acc) { *acc += x * 3.0; }

void in_place_array(double v[3]) {
  for (int i = 0; i < 3; ++i) v[i] = v[i] * v[i] + 1.0;
}

// v is both an independent and an output.
void in_place_reference(double& v, double w) { v = v * w + v; }

double value_and_output(double x, double* y) {
  *y = x * x;
  return sin(x);
}

double unused_independent(double x, [[maybe_unused]] double y) { return x * 2.0; }

void partially_constant_output(double x, double y[2]) {
  y[0] = x * x;
  y[1] = 3.0;
}

double finite_differences_of_array(const double a[4]) {
  double s = 0.0;
  for (int i = 0; i + 1 < 4; ++i) s += (a[i + 1] - a[i]) * (a[i + 1] - a[i]);
  return s;
}

// Only b depends on the independent x, so only b gets a tangent.
void output_without_dependency(double x, double y, double& a, double& b) {
  a = y * y;
  b = x * y;
}

void mixed_parameter_kinds(double s, const double* p, const double q[2], double& r, double out[2], int n) {
  r = s * p[0] + q[1];
  for (int i = 0; i < 2; ++i) out[i] = r * q[i] + n * p[i];
}

double element_of_output_read_back(double x, double y[3]) {
  y[0] = x;
  y[1] = y[0] * y[0];
  y[2] = y[1] + y[0];
  return y[2] * 2.0;
}

// y is written only on one branch; on the other its tangent is still an output, and zero.
void output_written_in_branch(double x, double& y) {
  if (x > 0.0) y = x * x;
}

// An output pointer without a declared size that the body reads (issue 24): the constant indices it uses tell
// that three elements need their tangent cleared on entry; out[2] is read before it is written.
void unsized_output_read_back(double x, double* out) {
  out[0] = x * x;
  out[1] = out[0] + x;
  out[2] += out[1] * x;
}

// out is handed whole to a routine that reads out[1] (+=): the routine's size for its parameter, 3, is how
// many elements of out need their tangent cleared, not the one element the body names itself.
void add_to_three(double x, double o[3]) {
  o[0] = x;
  o[1] += x * x;
  o[2] = 2.0 * x;
}

void unsized_output_through_call(double x, double* out) {
  add_to_three(x, out);
  out[0] += x;
}
