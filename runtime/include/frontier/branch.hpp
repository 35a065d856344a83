// A branch: a solution curve of R(U) = 0 followed by ANM patches, as a continuous representation U(s) in
// arclength s that can be evaluated, differentiated and sampled at any density.
//
// A branch ends when it closes on itself (it comes back to its start point with its start tangent), when it
// leaves the bounding box, or at the patch limit; each end is reported with its reason. Along the branch
// the sign of det [J; U_1^T] is recorded at every patch start: it changes across a simple bifurcation point,
// not at a fold, which is the paper's detector.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "frontier/box.hpp"
#include "frontier/patch.hpp"

namespace frontier {

/// A simple bifurcation point that a branch went through.
struct Crossing {
  Eigen::VectorXd U;        // located to rounding (bifurcation.hpp)
  Eigen::VectorXd tangent;  // the branch's direction through it
  double s = 0.0;           // arclength along the branch
  int corank = 1;           // 1: a simple bifurcation point; >= 2: the null space of J grew by two or more
};

struct BranchOptions {
  AnmOptions anm;
  int max_patches = 1000;
  std::optional<Box> box;
  double closure_distance = 1e-7;  // times the problem scale: how close the curve must come back
  /// Per unknown, a period (> 0) or none (0, or an empty vector): a free joint's v, with period 2 pi, closes
  /// its branch when it comes back to the start modulo the period.
  Eigen::VectorXd periods;
  /// The physical identity of a point (GraphOptions::identity), or empty: a branch also closes where it
  /// comes back to its start in it. A joint at its limit has v known only to about the square root of the
  /// tolerance (R is flat in v there), and a branch round a curve of such points misses its start in v by
  /// that much however exactly it comes back to the same configuration.
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> identity;
  // A bifurcation point seen ahead (the geometric series of its last coefficients) is stepped over from
  // this distance (times the scale) before it: patches shrink geometrically near it and would never reach
  // it. The step is bridged by a cubic Hermite piece, accurate to O(radius^4).
  double jump_radius = 1e-3;
  // Times the scale: how far the Newton correction may move the end of a series patch onto the curve (the
  // start of the next one); a patch whose end is farther is shortened. Near singular points the residual
  // tolerance allows ends far off the curve (|J| is small there), which would leave gaps in the branch.
  // 0 disables the check.
  double max_gap = 1e-9;
  // Points of co-rank >= 2 on the branch: det [J; U_1^T] only touches zero there (two singular values of
  // J vanish together), so no sign change reveals them. The second smallest singular value of J, relative
  // to the largest seen on the branch, is sampled at the start, quarters and end of every patch; a local
  // minimum below `corank_candidate` (or a sharp dip, a quarter below both neighbours) is minimised along
  // the patch, then refined by Gauss-Newton on the extended system of its co-rank (refine_singular_point,
  // to |R| <= 1e-12 times the scale); a refined point, or a minimum that reaches `corank_zero`, is
  // reported as a crossing of co-rank >= 2. Off by default: four SVDs of J per patch and a minimisation at
  // each candidate (two SVDs per patch made explore() 4x slower on a planar arm's graph).
  bool detect_corank = false;
  double corank_candidate = 0.25;
  double corank_zero = 1e-9;
  /// Called at every crossing; returning false ends the branch there (BranchEnd::kReachedTraced).
  std::function<bool(const Crossing&)> on_crossing;
  /// Asked before a crossing is located on `piece` between a = lo and a = hi: a point already located to
  /// rounding that lies on the piece there (a node of the graph the branch comes back to), which is then
  /// the crossing. Locating a simple bifurcation point costs several patches; the graph meets most of its
  /// nodes once per branch through them. Empty, or no point: the crossing is located.
  std::function<std::optional<Eigen::VectorXd>(const Patch& piece, double lo, double hi)> known_point;
};

enum class BranchEnd { kClosed, kLeftBox, kPatchLimit, kFailed, kReachedTraced };
const char* to_string(BranchEnd end);

/// A point of a branch where a test function changes sign.
struct BranchEvent {
  int patch;
  double a;  // within the patch
  double s;  // arclength along the branch
  Eigen::VectorXd U;
};

class Branch {
 public:
  std::vector<Patch> patches;  // the last one is cut where the branch ends; append() only, never edited
  BranchEnd end = BranchEnd::kFailed;
  std::string message;  // why it ended, for a person
  std::vector<Crossing> crossings;

  double length() const { return starts_.empty() ? 0.0 : starts_.back() + lengths_.back(); }
  /// U at arclength s in [0, length()].
  Eigen::VectorXd at(double s) const;
  /// U at each arclength of `s`, which must be ascending: the same points as at(), found by walking the
  /// patches once and inverting the arclength from the previous point, for the cost of a few points.
  /// Throws std::invalid_argument when `s` is not ascending.
  std::vector<Eigen::VectorXd> at_each(const std::vector<double>& s) const;
  /// Unit tangent dU/ds at arclength s.
  Eigen::VectorXd tangent(double s) const;
  /// Points at most `spacing` apart in arclength, both ends included.
  std::vector<Eigen::VectorXd> samples(double spacing) const;
  /// Where `g(U, dU/da)` changes sign, located to rounding by bisection on the patches' polynomials.
  std::vector<BranchEvent> events(
      const std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)>& g) const;
  /// Patch indices i such that det changes sign between patch i and patch i + 1.
  std::vector<int> determinant_sign_changes() const;

  // Construction (by trace_branch).
  void append(Patch p);
  /// Arclength from the start of patch i to its parameter a.
  double arclength_in_patch(std::size_t i, double a) const;
  /// Arclength of patch i (cached when it was appended).
  double patch_length(std::size_t i) const { return lengths_[i]; }

 private:
  // Patch and parameter a at arclength s.
  std::pair<std::size_t, double> locate(double s) const;
  // |dU/da| of patch i at a, and the arclength of patch i between a0 and a1 by one Gauss-Legendre rule.
  double speed(std::size_t i, double a) const;
  double arclength_between(std::size_t i, double a0, double a1) const;
  // The same in `pieces` equal parts, each by the Gauss-Legendre rule.
  double arclength_by_pieces(std::size_t i, double a0, double a1, int pieces) const;
  std::vector<double> starts_;   // arclength at each patch start
  std::vector<double> lengths_;  // arclength of each patch, by quadrature once when it is appended
  // |dU/da|² of each appended patch as a polynomial in a (degree 2K - 2, from the Gram matrix of the
  // coefficients): the arclength quadrature evaluates it instead of the n-vector derivative.
  std::vector<std::vector<double>> speed2_;
};

/// A cubic Hermite piece from P to Q with unit tangents tP and tQ, parametrised on [0, |Q - P|].
Patch hermite_bridge(const Residual& residual, const Eigen::VectorXd& P, const Eigen::VectorXd& tP,
                     const Eigen::VectorXd& Q, const Eigen::VectorXd& tQ);

/// A polynomial piece from the point N to the start V of `series`, a patch whose direction U_1 points back
/// towards N: the series to `order`, with one more term that makes it end exactly at N, parametrised on
/// [0, <N - V, U_1>]. A bridge off a node whose own tangent is poor (a degenerate node): it leaves the
/// curve by the series' remainder at N whatever the tangent there, where a Hermite bridge leaves it by
/// the tangent's error times the length.
Patch bridge_from_point(const Residual& residual, const Eigen::VectorXd& N, const Patch& series, int order);

/// Follows the curve through U0 in the direction of `tangent` (which need not be exact). `lead_in`, when
/// given, is a piece that ends at U0 (from a bifurcation point) and becomes the branch's first patch.
Branch trace_branch(const Residual& residual, const Eigen::VectorXd& U0, const Eigen::VectorXd& tangent,
                    const BranchOptions& options, const Patch* lead_in = nullptr);

}  // namespace frontier
