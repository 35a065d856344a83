// Corpus input for frontier-ad: constructs it cannot differentiate correctly, which it must report as
// errors instead of writing a wrong derivative. CMakeLists.txt runs the tool on each and expects the error.

// The body reads y (+=) but its size is unknown, so its tangent cannot be set to zero on entry.
void reads_unsized_output(double x, double* y, int n) {
  for (int i = 0; i < n; ++i) y[i] += x * i;
}

double recursive(double x, int n) { return n == 0 ? x : x * recursive(x, n - 1); }

double active_assignment_in_expression(double x) {
  double s = 0.0;
  double t = (s = x * x) + 1.0;
  return t;
}

double unknown_function(double x);
double calls_function_without_body(double x) { return unknown_function(x) * 2.0; }
