// Corpus input for frontier-ad: functions written as `template <class S>` on their scalar type.
//
// Checked by corpus_templates_test.cpp, which instantiates them on double (finite differences) and on a
// dual-number type (forward mode) directly: no macro trick is needed for templates.
#include <algorithm>
#include <cmath>

template <class S>
S template_polynomial(S x, S y) {
  return x * x * y + 3.0 * y - x;
}

template <class S>
void template_rotation(const S v[2], S angle, S out[2]) {
  const S c = cos(angle);
  const S s = sin(angle);
  out[0] = c * v[0] - s * v[1];
  out[1] = s * v[0] + c * v[1];
}

template <class S>
S template_with_double_constant(S x) {
  const double k = 1.5;
  constexpr double m = 2.0;
  return k * x * x + m;
}

template <class S>
S template_helper(S a) {
  return a * sqrt(a + 1.0);
}

template <class S>
S template_calling_template(S x) {
  return template_helper(x) + template_helper(x * x);
}

template <class S>
S template_loop_min(const S a[4]) {
  S m = a[0];
  for (int i = 1; i < 4; ++i) m = std::min(m, a[i]);
  return m * a[3];
}

template <class S>
void template_reference_output(S x, S& y, S* z) {
  y = x * x;
  *z = y + x;
}

template <class S>
S template_local_array(S x) {
  S w[3] = {x, x * x, 1.0};
  S s = 0.0;
  for (int i = 0; i < 3; ++i) s += w[i] * (i + 1);
  return s;
}
