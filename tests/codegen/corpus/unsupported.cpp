// Corpus input for frontier-ad: constructs it cannot differentiate correctly, which it must report as
// errors instead of writing a wrong derivative. CMakeLists.txt runs the tool on each and expects the error.

// The body reads y (+=) but its size is unknown, so its tangent cannot be set to zero on entry.
void reads_unsized_output(double x, double* y, int n) {
  for (int i = 0; i < n; ++i) y[i] += x * i;
}

double recursive(double x, int n) { return n == 0 ? x : x * recursive(x, n - 1); }

// An assignment used as a value is written as a statement before the one that uses it; in a branch of ?:
// it happens only on a condition, which such a statement cannot express.
double active_assignment_in_conditional_branch(double x) {
  double s = 0.0;
  double t = x > 0.0 ? (s = x * x) : 1.0;
  return t + s;
}

double unknown_function(double x);
double calls_function_without_body(double x) { return unknown_function(x) * 2.0; }
