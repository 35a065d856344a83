// Input written as a template on its scalar type, returning its value: the tangent goes to scaled_norm_retd.
#include <cmath>

template <class S>
S scaled_norm(const S x[3], double scale) {
  S sum = 0;
  for (int i = 0; i < 3; ++i) sum += x[i] * x[i];
  return scale * std::sqrt(sum);
}
