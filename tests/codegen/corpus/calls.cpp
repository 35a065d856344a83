// Corpus input for frontier-ad: calls between functions of the file, with value returns, output
// parameters and different activity patterns (each pattern gets its own routine).
//
// Checked by corpus_calls_test.cpp (as written, and with `double` mapped to a dual-number type).
#include <cmath>

double square(double v) { return v * v; }

double multiply(double a, double b) { return a * b; }

void sin_and_cos(double a, double& s, double& c) {
  s = sin(a);
  c = cos(a);
}

double sum3(const double a[3]) { return a[0] + a[1] + a[2]; }

void double_in_place(double& v) { v = 2.0 * v; }

void fill_pair(double x, double out[2]) {
  out[0] = x * x;
  out[1] = x + 1.0;
}

double modifies_its_copy(double v) {
  v = v * v;
  return v + 1.0;
}

double level3(double v) { return v * v + 1.0; }
double level2(double v) { return level3(v) * v; }
double level1(double v) { return level2(v) + level3(v * 2.0); }

double call_returning_value(double x, double y) { return square(x) + square(x * y); }

double call_with_outputs(double x) {
  double s = 0.0;
  double c = 0.0;
  sin_and_cos(x, s, c);
  return s * c + s;
}

// multiply is called with every activity pattern: (active, passive), (passive, active), both, neither.
double several_activity_patterns(double x, double y) {
  return multiply(x, 2.0) + multiply(3.0, x) + multiply(x, x) + multiply(y, 1.5);
}

double nested_calls(double x) { return square(square(x) + 1.0); }

double call_with_local_array(double x) {
  const double a[3] = {x, x * x, 2.0};
  return sum3(a);
}

void call_in_loop(const double x[3], double y[3]) {
  for (int i = 0; i < 3; ++i) y[i] = square(x[i]) + multiply(x[i], x[(i + 2) % 3]);
}

double call_on_array_element(double x) {
  double a[2] = {x, x * 3.0};
  double_in_place(a[1]);
  return a[0] * a[1];
}

double call_with_output_array(double x) {
  double p[2] = {0.0, 0.0};
  fill_pair(x, p);
  return p[0] - p[1];
}

double call_in_condition(double x) {
  if (square(x) > 1.0) return x * 3.0;
  return x;
}

double call_with_expression_argument(double x, double y) { return square(x + y) + square(x - 1.0); }

double call_of_callee_modifying_copy(double x) { return modifies_its_copy(x * 2.0); }

double call_chain(double x) { return level1(x); }

double call_as_statement_on_reference(double x) {
  double v = x * x;
  double_in_place(v);
  double_in_place(v);
  return v;
}

double call_in_compound_assignment(double x) {
  double s = 1.0;
  s += square(x);
  s *= square(x + 1.0);
  return s;
}

// tmpd looks like the name generated code gives the tangent of a call's result.
double call_result_name_collision(double x) {
  const double tmpd = 1.5;
  return square(x) * tmpd;
}

// The same variable as a by-value input and an in/out reference: the input is a copy taken before the call.
void shift_by(double a, double& b) {
  b = b * b;
  b += a;
}
double aliased_arguments(double x) {
  double s = x * 2.0;
  shift_by(s, s);
  double w[2] = {x, x + 1.0};
  shift_by(w[1], w[1]);
  return s + w[1] * w[0];
}

// A call whose value is passive but which changes an active array through its output argument: the
// statement's left-hand side needs no tangent, the call still goes through its tangent routine.
double doubles_and_measures(double out[1], double c) {
  out[0] = 2.0 * out[0];
  return log(1.5 + c * c);  // unqualified, so that the dual-number route finds its overload
}
double active_output_in_passive_statement(double x) {
  double buffer[1] = {x * x};
  double measure = 0.0;
  measure += doubles_and_measures(buffer, 0.78);
  if (measure > 100.0) return 0.0;  // never, on the test domain: the value only steers control flow
  return buffer[0] + x;
}

// A by-value parameter handed on as a reference output: the routine works on a copy of its tangent.
double parameter_as_output_argument(double v) {
  double_in_place(v);
  return v * v;
}
