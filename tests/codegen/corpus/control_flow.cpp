// Corpus input for frontier-ad: branches and loops (if/else, for, while, do, break, continue, early return).
//
// Checked by corpus_control_flow_test.cpp, which includes this file as written and with `double` mapped to
// a dual-number type. Branch conditions depend on active values on purpose; the test keeps its points away
// from the places where a branch or an iteration count changes.
#include <algorithm>
#include <cmath>

double if_else(double x, double y) {
  double r = 0.0;
  if (x > y) {
    r = x * x - y;
  } else {
    r = y * y + x;
  }
  return r;
}

double if_without_else(double x) {
  double r = x;
  if (x > 0.0) r = r * x;
  return r;
}

double else_if_chain(double x) {
  double r;
  if (x < -1.0) {
    r = -x;
  } else if (x < 1.0) {
    r = x * x * 0.5 + 0.5;
  } else {
    r = x;
  }
  return r;
}

double for_loop_accumulation(double x) {
  double s = 0.0;
  for (int i = 0; i < 5; ++i) s += s * 0.1 + x * i;
  return s;
}

double for_loop_power(double x, int n) {
  double p = 1.0;
  for (int i = 0; i < n; i++) {
    p *= x;
  }
  return p;
}

double nested_loops(double x, double y) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) {
      s += x * i + y * j + x * y;
    }
  }
  return s;
}

double while_loop_with_break(double x) {
  double s = 1.0;
  int i = 0;
  while (true) {
    s = s * x + 1.0;
    if (i >= 4) break;
    ++i;
  }
  return s;
}

// The number of iterations depends on an active value (fixed on the test's domain).
double while_loop_on_value(double x) {
  double s = x;
  int steps = 0;
  while (s < 10.0) {
    s = s * 1.5 + x;
    ++steps;
  }
  return s + steps * x;
}

double do_while_loop(double x) {
  double s = 0.5;
  int k = 0;
  do {
    s = s * x + k;
    k++;
  } while (k < 4);
  return s;
}

double for_loop_with_continue(double x) {
  double s = 0.0;
  for (int i = 0; i < 6; ++i) {
    if (i % 2 == 0) continue;
    s += x * x * i;
  }
  return s;
}

double for_loop_with_active_break(double x) {
  double s = 0.0;
  for (int i = 0; i < 10; ++i) {
    s += x * i;
    if (s > 5.0) break;
  }
  return s;
}

double while_loop_with_continue(double x) {
  double s = x;
  int i = 0;
  while (i < 5) {
    ++i;
    if (i == 2) continue;
    s = s * 0.5 + x * x;
  }
  return s;
}

double early_return(double x) {
  if (x > 1.0) return x * x;
  if (x < -1.0) return -x;
  return 2.0 * x - 1.0 + (x * x + 1.0) * 0.0;
}

double return_inside_loop(double x) {
  double s = x;
  for (int i = 0; i < 20; ++i) {
    s = s * s;
    if (s > 100.0) return s + i;
  }
  return -s;
}

double local_array_in_loop(double x, double y) {
  double w[4];
  for (int i = 0; i < 4; ++i) w[i] = x * i + y;
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += w[i] * w[i];
  return s;
}

double conditional_in_loop(double x) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += i % 2 == 0 ? x * i : x * x;
  return s;
}

double loop_with_passive_bound(double x, double limit) {
  double s = 0.0;
  double t = 0.0;
  while (t < limit) {
    s += x * t;
    t += 1.0;
  }
  return s;
}

// A local declared inside the loop body gets a fresh tangent in every iteration.
double local_declared_in_loop(double x) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    double t = x * i;
    s += t * t;
  }
  return s;
}

// An active variable declared in the loop header (issue 24): its tangent lives as long as the loop, and the
// number of iterations depends on x (fixed on the test's domain).
double for_loop_active_variable(double x) {
  double s = 0.0;
  for (double t = x; t < 3.0; t += 0.5) s += t * t;
  return s;
}

// An increment that changes an active variable, beside a passive one; `continue` must run it too.
double for_loop_active_increment(double x) {
  double s = 0.0;
  int i = 0;
  for (double t = 1.0; i < 5; t *= x, ++i) {
    if (i == 2) continue;
    s += t;
  }
  return s;
}

// Cases with several labels, fall-through, a local and a default; the mode selects the branch.
double switch_on_integer(double x, int mode) {
  double r = x;
  switch (mode) {
    case 0:
      r = x * x;
      break;
    case 1:
    case 2:
      r = sin(x) + r;
      [[fallthrough]];
    case 3: {
      const double w = r * x;
      r += w;
      break;
    }
    default:
      r = -x;
  }
  return r * 2.0;
}

// A switch in a loop: its break leaves the switch, its continue goes on with the loop.
double switch_in_loop(double x) {
  double s = 0.0;
  for (int i = 0; i < 6; ++i) {
    switch (i % 3) {
      case 0:
        s += x;
        break;
      case 1:
        continue;
      default:
        s *= x;
    }
    s += 0.5;
  }
  return s;
}

// A loop condition that assigns an active variable: computed at the top of every iteration (while) or after
// the body and before each continue (do).
double loop_condition_assigns(double x) {
  double s = x;
  int k = 0;
  while ((s = s * 1.5 + x) < 10.0) ++k;
  do {
    ++k;
    if (k % 2 == 0) continue;
    s -= 0.25 * x;
  } while ((s = s * 0.5) > 1.0);
  return s + k;
}

// An else-if whose condition assigns an active variable: the assignment belongs to the else branch.
double else_if_condition_assigns(double x) {
  double s = x;
  if (x > 1.5) {
    s = 2.0 * x;
  } else if ((s = s * x) > 1.0) {
    s += x;
  }
  return s;
}

// A passive header whose increment is a comma expression with a temporary in it (std::min binds its
// arguments to references): found by bench/random-ad-corpus (seed 20240602), which frontier-ad refused.
double for_header_comma_with_temporary(double x) {
  double s = 0.0;
  int k = 0;
  for (double u = 1.0; k < 3; ++k, u *= std::min(0.5, 0.75)) s += u * x;
  return s;
}
