// Instruments the probe copy of the random corpus: where the corpus has a kink or a branch on a real value,
// the probe copy calls one of these functions instead, which computes the same result and records how far the
// argument is from the kink and which side of it the evaluation went.
//
// The test uses this to keep finite differences honest: a test point is used only if every kink argument is at
// least a margin away from its kink at the point, and if every point of the difference stencil takes the same
// sides of the same kinks (the same `signature`), so that the function is smooth on the whole stencil.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace rprobe {

struct KinkRecord {
  double margin = std::numeric_limits<double>::infinity();  // the smallest distance to a kink seen
  std::uint64_t signature = 1469598103934665603ull;         // FNV-1a hash of the sides taken, in order
  int kinks = 0;                                            // how many kinks were evaluated
};

inline KinkRecord& kink_record() {
  static KinkRecord record;
  return record;
}

inline void reset_kinks() { kink_record() = KinkRecord{}; }

// Records one kink: its argument's distance to the kink and the side (any small integer) taken.
inline void note(double distance, std::int64_t side) {
  KinkRecord& r = kink_record();
  r.margin = std::min(r.margin, std::fabs(distance));
  r.signature = (r.signature ^ static_cast<std::uint64_t>(side + 7)) * 1099511628211ull;
  ++r.kinks;
}

inline bool klt(double a, double b) { note(a - b, a < b); return a < b; }
inline bool kle(double a, double b) { note(a - b, a <= b); return a <= b; }
inline bool kgt(double a, double b) { note(a - b, a > b); return a > b; }
inline bool kge(double a, double b) { note(a - b, a >= b); return a >= b; }

inline double kfabs(double a) { note(a, a >= 0); return std::fabs(a); }
inline double kabs(double a) { note(a, a >= 0); return std::abs(a); }
inline double kfmin(double a, double b) { note(a - b, b < a); return std::fmin(a, b); }
inline double kfmax(double a, double b) { note(a - b, a < b); return std::fmax(a, b); }
inline double kmin(double a, double b) { note(a - b, b < a); return std::min(a, b); }
inline double kmax(double a, double b) { note(a - b, a < b); return std::max(a, b); }

// static_cast<int>(a): a step at every integer; the side is the integer itself.
inline int kint(double a) {
  const int i = static_cast<int>(a);
  note(a - std::round(a), i);
  return i;
}

}  // namespace rprobe
