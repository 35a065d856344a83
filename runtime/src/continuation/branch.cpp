// Branches: patch sequences with arclength, closure, bounding box and events.
#include "frontier/branch.hpp"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "frontier/bifurcation.hpp"
#include "frontier/gauss_legendre.hpp"
#include "numerics/golden_section.hpp"

namespace frontier {

namespace {

constexpr int kQuadraturePieces = 8;

// Bisection to rounding on [lo, hi] of a function with f(lo) and f(hi) of opposite signs.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0;
       i < 200 && hi - lo > 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm == 0) return mid;
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

const char* to_string(BranchEnd end) {
  switch (end) {
    case BranchEnd::kClosed:
      return "closed";
    case BranchEnd::kLeftBox:
      return "left the bounding box";
    case BranchEnd::kPatchLimit:
      return "patch limit";
    case BranchEnd::kFailed:
      return "failed";
    case BranchEnd::kReachedTraced:
      return "reached a part already traced";
  }
  return "?";
}

namespace {

// The coefficients q_m of |dU/da|² = Σ_m q_m a^m for U(a) = Σ_k a^k U_k: with D_j = (j + 1) U_{j+1},
// q_m = Σ_{i+j=m} <D_i, D_j>.
std::vector<double> squared_speed(const Patch& p) {
  const Eigen::Index K = p.coefficients.cols() - 1;
  if (K < 1) return {0.0};
  // |U'(a)|² = Σ_{i,j} (i+1)(j+1) <U_{i+1}, U_{j+1}> a^{i+j}: the Gram matrix is symmetric, so each pair
  // i < j is counted twice from one dot product.
  const Eigen::Index n = p.coefficients.rows();
  const double* c = p.coefficients.data() + n;  // column k + 1 holds U_{k+1}
  std::vector<double> q(static_cast<std::size_t>(2 * K - 1), 0.0);
  for (Eigen::Index i = 0; i < K; ++i) {
    const double* ui = c + i * n;
    for (Eigen::Index j = i; j < K; ++j) {
      const double* uj = c + j * n;
      double g = 0.0;
      for (Eigen::Index r = 0; r < n; ++r) g += ui[r] * uj[r];
      g *= static_cast<double>((i + 1) * (j + 1));
      q[static_cast<std::size_t>(i + j)] += i == j ? g : 2.0 * g;
    }
  }
  // Coefficients that grow fast with the order (a patch ending near a singular point) can overflow in
  // these products where the series itself does not: then the arclength comes from the derivative.
  for (const double v : q) {
    if (!std::isfinite(v)) return {};
  }
  return q;
}

double horner(const std::vector<double>& q, double a) {
  double v = 0.0;
  for (auto c = q.rbegin(); c != q.rend(); ++c) v = v * a + *c;
  return v;
}

}  // namespace

double Branch::arclength_in_patch(std::size_t i, double a) const {
  return arclength_by_pieces(i, 0.0, a, kQuadraturePieces);
}

void Branch::append(Patch p) {
  starts_.push_back(patches.empty() ? 0.0 : starts_.back() + lengths_.back());
  speed2_.resize(patches.size());  // (patches added without append() have no polynomial)
  // A Padé patch's speed is no polynomial: its arclength comes from the derivative itself.
  speed2_.push_back(p.rational() ? std::vector<double>() : squared_speed(p));
  patches.push_back(std::move(p));
  lengths_.push_back(arclength_in_patch(patches.size() - 1, patches.back().a_max));
}

std::pair<std::size_t, double> Branch::locate(double s) const {
  if (patches.empty()) throw std::logic_error("an empty branch has no points");
  std::size_t i = 0;
  while (i + 1 < patches.size() && starts_[i + 1] <= s) ++i;
  const double target = s - starts_[i];
  // Invert the arclength in the patch: s(a) is increasing, s'(a) = |U'(a)|.
  double a = std::clamp(target, 0.0, patches[i].a_max);
  for (int it = 0; it < 50; ++it) {
    const double f = arclength_in_patch(i, a) - target;
    const double d = patches[i].derivative(a).norm();
    const double step = f / d;
    a = std::clamp(a - step, 0.0, patches[i].a_max);
    if (std::fabs(step) <= 1e-15 * std::max(1.0, a)) break;
  }
  return {i, a};
}

Eigen::VectorXd Branch::at(double s) const {
  const auto [i, a] = locate(s);
  return patches[i].at(a);
}

double Branch::speed(std::size_t i, double a) const {
  if (i < speed2_.size() && !speed2_[i].empty()) return std::sqrt(std::max(0.0, horner(speed2_[i], a)));
  // A patch put in `patches` without append(), or a Padé patch (whose speed is no polynomial): the
  // derivative itself.
  return patches[i].derivative(a).norm();
}

double Branch::arclength_between(std::size_t i, double a0, double a1) const {
  // In pieces no longer than arclength_in_patch()'s, an eighth of the patch: the same accuracy.
  const double a_max = patches[i].a_max;
  const int pieces =
      a_max > 0 ? std::max(1, static_cast<int>(std::ceil(kQuadraturePieces * (a1 - a0) / a_max))) : 1;
  return arclength_by_pieces(i, a0, a1, pieces);
}

double Branch::arclength_by_pieces(std::size_t i, double a0, double a1, int pieces) const {
  const double h = (a1 - a0) / pieces;
  double s = 0.0;
  for (int piece = 0; piece < pieces; ++piece) {
    const double mid = a0 + h * (piece + 0.5);
    for (int g = 0; g < kGaussLegendrePoints; ++g)
      s += kGaussLegendreWeights[g] * 0.5 * h * speed(i, mid + 0.5 * h * kGaussLegendreNodes[g]);
  }
  return s;
}

std::vector<Eigen::VectorXd> Branch::at_each(const std::vector<double>& s) const {
  if (!std::is_sorted(s.begin(), s.end()))
    throw std::invalid_argument("Branch::at_each: the arclengths are not ascending");
  std::vector<Eigen::VectorXd> out;
  if (s.empty()) return out;
  if (patches.empty()) throw std::logic_error("an empty branch has no points");
  // The walk: patch i, its parameter a and the arclength from the patch's start to a, which grows by the
  // arclength from one point to the next.
  std::size_t i = 0;
  double a = 0.0, along = 0.0;
  for (const double target_s : s) {
    while (i + 1 < patches.size() && starts_[i + 1] <= target_s) {
      ++i;
      a = along = 0.0;
    }
    const double target = target_s - starts_[i];
    double x = std::clamp(a + (target - along) / std::max(speed(i, a), 1e-300), a, patches[i].a_max);
    for (int it = 0; it < 50; ++it) {
      const double f = along + arclength_between(i, a, x) - target;
      const double step = f / speed(i, x);
      const double next = std::clamp(x - step, a, patches[i].a_max);
      const bool done = std::fabs(next - x) <= 1e-15 * std::max(1.0, next);
      x = next;
      if (done) break;
    }
    along += arclength_between(i, a, x);
    a = x;
    out.push_back(patches[i].at(a));
  }
  return out;
}

Eigen::VectorXd Branch::tangent(double s) const {
  const auto [i, a] = locate(s);
  return patches[i].derivative(a).normalized();
}

std::vector<Eigen::VectorXd> Branch::samples(double spacing) const {
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const double len = patch_length(i);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    // Equal steps in a are close to equal in arclength within a patch; check the spacing with a margin.
    for (int j = 0; j < pieces; ++j) out.push_back(patches[i].at(patches[i].a_max * j / pieces));
  }
  if (!patches.empty()) out.push_back(patches.back().end());
  return out;
}

std::vector<BranchEvent> Branch::events(
    const std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)>& g) const {
  std::vector<BranchEvent> found;
  constexpr int kScan = 32;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const Patch& p = patches[i];
    auto f = [&](double a) { return g(p.at(a), p.derivative(a)); };
    double a0 = 0.0, f0 = f(0.0);
    for (int j = 1; j <= kScan; ++j) {
      const double a1 = p.a_max * j / kScan;
      const double f1 = f(a1);
      if ((f0 < 0) != (f1 < 0) && f0 != 0) {
        const double a = bisect(f, a0, a1);
        found.push_back(BranchEvent{static_cast<int>(i), a, starts_[i] + arclength_in_patch(i, a), p.at(a)});
      }
      a0 = a1;
      f0 = f1;
    }
  }
  return found;
}

std::vector<int> Branch::determinant_sign_changes() const {
  std::vector<int> changes;
  for (std::size_t i = 0; i + 1 < patches.size(); ++i) {
    if ((patches[i].determinant < 0) != (patches[i + 1].determinant < 0))
      changes.push_back(static_cast<int>(i));
  }
  return changes;
}

namespace {

double sign_of(double x) { return x < 0 ? -1.0 : 1.0; }

// Whether the whole patch is provably inside the box: each component stays within its reach of the start.
bool provably_inside(const Box& box, const Patch& p) {
  const Eigen::VectorXd r = p.component_reach();
  const auto c = p.coefficients.col(0).array();
  return ((c - r.array()) >= box.lower.array()).all() && ((c + r.array()) <= box.upper.array()).all();
}

// The classical method (Haug et al.): Euler predictor U + h t, Newton corrector on the hyperplane through the
// prediction orthogonal to t, step control by the corrector's effort. The step from U to the corrected point
// is kept as a cubic Hermite piece. Only the end points are on the curve to the tolerance.
Patch first_order_step(const Residual& residual, const Eigen::VectorXd& U, const Eigen::VectorXd& t,
                       const AnmOptions& options, double& step) {
  const double eps = options.tolerance * options.scale;
  const double min_step = 1e-10 * options.scale;
  const Eigen::VectorXd tangent = tangent_at(residual.jacobian(U), t).value_or(t.normalized());
  while (step >= min_step) {
    Eigen::VectorXd Q = U + step * tangent;
    int iterations = 0;
    bool converged = false;
    for (; iterations < 4; ++iterations) {
      const Eigen::VectorXd R = residual(Q);
      if (!R.allFinite()) break;
      if (R.lpNorm<Eigen::Infinity>() <= eps && iterations > 0) {
        converged = true;
        break;
      }
      Eigen::MatrixXd A(U.size(), U.size());
      A.topRows(U.size() - 1) = residual.jacobian(Q);
      A.row(U.size() - 1) = tangent.transpose();
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(U.size());
      rhs.head(U.size() - 1) = -R;
      Q += A.partialPivLu().solve(rhs);
    }
    const std::optional<Eigen::VectorXd> tQ =
        converged ? tangent_at(residual.jacobian(Q), tangent) : std::optional<Eigen::VectorXd>();
    if (!tQ || tQ->dot(tangent) < 0.9) {  // no convergence, or a turn too sharp for one step
      step *= 0.5;
      continue;
    }
    Patch piece = hermite_bridge(residual, U, tangent, Q, *tQ);
    piece.kind = Patch::Kind::kStep;
    Eigen::MatrixXd A(U.size(), U.size());
    A.topRows(U.size() - 1) = residual.jacobian(U);
    A.row(U.size() - 1) = tangent.transpose();
    piece.determinant = A.partialPivLu().determinant();
    if (iterations <= 2) step = std::min(1.5 * step, 10 * options.first_order_step * options.scale);
    return piece;
  }
  throw std::runtime_error("the first-order corrector does not converge even with the smallest step");
}

// Shortens a series patch until the Newton correction of its end, which moves the next patch's start onto
// the curve, moves it by at most `max_gap`. The residual check alone does not bound that distance: near a
// singular point |J| is small (∝ the distance to a simple bifurcation point, to its cube at a point of
// fourth-order contact), a point within ε/|J| of the curve meets the residual tolerance ε, and the branch
// would jump there from one patch to the next, the jump missing from its length (the pitchfork's 8.6e-8 at
// K = 10, in the patches just past the bridge over each node). A patch whose end is a singular point, or
// where Newton fails, is left to the caller.
//
// The last check is the correction that trace_branch applies to the end before the next patch, and its
// first Newton iteration computes J at the end, which the singular-end test needs: both are returned, for
// the range the patch has on return, so that neither is computed twice.
struct CorrectedEnd {
  double a_max = -1.0;  // the range they belong to (-1: none)
  Eigen::VectorXd U;    // the end after the correction
  Eigen::MatrixXd J;    // J at the uncorrected end (empty where R is not finite there)
  bool corrected = false;
};
CorrectedEnd limit_gap(const Residual& residual, Patch& p, double max_gap, double eps) {
  CorrectedEnd out;
  for (int shrink = 0; shrink < 30; ++shrink) {
    const Eigen::VectorXd E = p.end();
    const Eigen::VectorXd tE = p.derivative(p.a_max).normalized();
    Eigen::VectorXd C = E;
    out.a_max = p.a_max;
    out.corrected = correct(residual, C, tE, eps, 12, &out.J);
    if (!out.corrected || (C - E).norm() <= max_gap) {
      out.U = std::move(C);
      return out;
    }
    p.a_max *= 0.7;
  }
  out.a_max = -1.0;  // the range was shortened after the last check
  return out;
}

// A step over a singular point ahead of a series patch p: p is cut at a_cut, and a Hermite bridge joins
// P = p(a_cut) to Q, the point P + 2 d0 t_P corrected onto the curve, when det [J; t^T] changes sign
// between them (a simple bifurcation point between).
struct StepOver {
  double a_cut = 0.0;
  Patch bridge;
  Eigen::VectorXd Q, tQ;
};

std::optional<StepOver> bridge_ahead(const Residual& residual, const Patch& p, double a_cut, double d0,
                                     double eps) {
  const Eigen::VectorXd P = p.at(a_cut);
  const Eigen::VectorXd tP = p.derivative(a_cut).normalized();
  Eigen::VectorXd Q = P + 2 * d0 * tP;
  if (!correct(residual, Q, tP, eps)) return std::nullopt;
  const double det_P = bordered_determinant(residual, P, tP);
  const double det_Q = bordered_determinant(residual, Q, tP);
  if (sign_of(det_P) == sign_of(det_Q)) return std::nullopt;
  std::optional<Eigen::VectorXd> tQ = tangent_at(residual.jacobian(Q), tP);
  if (!tQ) return std::nullopt;
  StepOver out{a_cut, hermite_bridge(residual, P, tP, Q, *tQ), std::move(Q), *std::move(tQ)};
  out.bridge.kind = Patch::Kind::kBridge;
  out.bridge.determinant = det_P;
  return out;
}

// Halvings of the step over a singular point tried until its bridge meets the tolerance: a cubic between
// two points of the curve leaves it by O(d0^4), so each halving gains a factor of 16.
constexpr int kStepOverHalvings = 8;

// The step over a singular point at a = a_point of p (or just past the patch), from d0 before it: the
// step is halved until the bridge's residual, checked along it, meets eps. A shorter step needs p to
// reach nearer the point: where it does not, nothing is returned and the next patch comes nearer. Where
// no step meets eps, the best one is returned (its residual is what the branch then carries, and what
// the graph's residual figure reports).
std::optional<StepOver> step_over_point(const Residual& residual, const Patch& p, double a_point, double d0,
                                        double eps) {
  std::optional<StepOver> best;
  for (int halving = 0; halving <= kStepOverHalvings; ++halving, d0 *= 0.5) {
    if (halving > 0 && a_point - d0 > p.a_max) return std::nullopt;
    std::optional<StepOver> step = bridge_ahead(residual, p, std::clamp(a_point - d0, 0.0, p.a_max), d0, eps);
    if (!step) {
      if (halving == 0) return std::nullopt;
      continue;
    }
    if (step->bridge.residual_max <= eps) return step;
    if (!best || step->bridge.residual_max < best->bridge.residual_max) best = std::move(step);
  }
  return best;
}

// Records a crossing located on `piece` (the last patch of the branch) between a = lo and a = hi.
Crossing crossing_on(const Residual& residual, const Branch& branch, const Patch& piece, double lo, double hi,
                     double eps, const BranchOptions& options) {
  Crossing c;
  std::optional<Eigen::VectorXd> known;
  if (options.known_point) known = options.known_point(piece, lo, hi);
  c.U = known ? *std::move(known)
              : locate_bifurcation(
                    residual, [&](double a) { return piece.at(a); },
                    [&](double a) { return piece.derivative(a); }, lo, hi, eps);
  // The parameter of the closest point of the piece gives the direction and the arclength.
  const double best = piece.closest_parameter(c.U, lo, hi, 64);
  c.tangent = piece.derivative(best).normalized();
  c.s = branch.length() - branch.arclength_in_patch(branch.patches.size() - 1, piece.a_max) +
        branch.arclength_in_patch(branch.patches.size() - 1, best);
  return c;
}

// The second smallest singular value of J(U) (J is (n-1) x n; for n = 2 there is only one, and co-rank 2
// cannot occur), and the largest, through `largest`.
double second_smallest_singular_value(const Residual& residual, const Eigen::VectorXd& U, double* largest) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(residual.jacobian(U));
  const Eigen::VectorXd& sigma = svd.singularValues();  // decreasing
  if (largest) *largest = sigma.size() > 0 ? sigma[0] : 0.0;
  return sigma.size() >= 2 ? sigma[sigma.size() - 2] : std::numeric_limits<double>::infinity();
}

// The co-rank monitor of trace_branch (BranchOptions::detect_corank): samples along the branch in order, a
// local minimum of the test function among them, and its minimisation along the patches.
class CorankMonitor {
 public:
  CorankMonitor(const Residual& residual, const BranchOptions& options)
      : residual_(residual), options_(options) {}

  // Samples the last patch of `branch` (at a quarter, half, three quarters and its end; its start is the
  // previous end). Returns a crossing of co-rank >= 2 when one is found between the last three samples.
  // Four samples, not two: a high-order patch is long, and with only its middle a point between the
  // middle and an end sits between samples that decrease monotonically towards it, which no local minimum
  // reveals (the curved co-rank-2 test at K = 10 and 30).
  std::optional<Crossing> after_append(const Branch& branch) {
    if (!options_.detect_corank || residual_.unknowns() < 3) return std::nullopt;
    const std::size_t i = branch.patches.size() - 1;
    const Patch& p = branch.patches[i];
    if (samples_.empty()) add(branch, i, 0.0);
    std::optional<Crossing> found;
    for (int j = 1; j <= kSamplesPerPatch; ++j) {
      add(branch, i, p.a_max * j / kSamplesPerPatch);
      if (!found) found = check(branch);
    }
    return found;
  }

 private:
  struct Sample {
    std::size_t patch;
    double a, value;  // second smallest singular value (absolute; scaled when compared)
  };

  void add(const Branch& branch, std::size_t patch, double a) {
    double largest = 0.0;
    const double value = second_smallest_singular_value(residual_, branch.patches[patch].at(a), &largest);
    scale_ = std::max(scale_, largest);
    samples_.push_back(Sample{patch, a, value});
  }

  double relative(double value) const { return scale_ > 0 ? value / scale_ : value; }

  // The middle one of the last three samples is a local minimum below the candidate level: minimise the
  // test function between its neighbours, patch by patch (they may lie on two patches), golden section.
  std::optional<Crossing> check(const Branch& branch) {
    const std::size_t n = samples_.size();
    if (n < 3) return std::nullopt;
    const Sample &left = samples_[n - 3], &mid = samples_[n - 2], &right = samples_[n - 1];
    // A candidate: a local minimum below the candidate level, or a sharp dip (where J vanishes to first
    // order the test function is V-shaped, and its samples fall by a factor towards the point whatever
    // the scale; the level alone depends on where the samples happen to fall).
    const bool dip = mid.value <= kDip * std::min(left.value, right.value);
    if (!(mid.value <= left.value && mid.value <= right.value) ||
        (relative(mid.value) > options_.corank_candidate && !dip) || mid.patch == reported_patch_)
      return std::nullopt;
    double best_value = std::numeric_limits<double>::infinity(), best_a = mid.a;
    std::size_t best_patch = mid.patch;
    auto minimise = [&](std::size_t patch, double lo, double hi) {
      const Patch& p = branch.patches[patch];
      if (p.kind == Patch::Kind::kBridge || hi <= lo) return;
      auto f = [&](double a) { return second_smallest_singular_value(residual_, p.at(a), nullptr); };
      numerics::GoldenSection search;
      search.max_iterations = 80;
      const double a = numerics::golden_section_minimum(f, lo, hi, search), value = f(a);
      if (value < best_value) best_value = value, best_a = a, best_patch = patch;
    };
    if (left.patch == mid.patch) {
      minimise(mid.patch, left.a, mid.a);
    } else {
      minimise(left.patch, left.a, branch.patches[left.patch].a_max);
    }
    if (right.patch == mid.patch) {
      minimise(mid.patch, mid.a, right.a);
    } else {
      minimise(right.patch, 0.0, right.a);
    }
    const Patch& p = branch.patches[best_patch];
    Crossing c;
    c.U = p.at(best_a);
    // The minimum along the patch is only as close to the point as the patch is to the curve, which near a
    // point where J vanishes to first order is the square root of the tolerance: Gauss-Newton on the
    // extended system of the co-rank the singular values suggest (those within 10x of the second smallest)
    // brings it to the point itself. A minimum that refines nowhere near it, and is not at zero already,
    // is no singular point.
    const Eigen::JacobiSVD<Eigen::MatrixXd> estimate_svd(residual_.jacobian(c.U));
    int suggested = 0;
    for (Eigen::Index k = 0; k < estimate_svd.singularValues().size(); ++k)
      suggested += estimate_svd.singularValues()[k] <= 10 * best_value;
    std::optional<Eigen::VectorXd> refined;
    for (int corank = std::max(2, suggested); !refined && corank >= 2; --corank)
      refined = refine_singular_point(residual_, c.U, corank, kRefinedResidual * options_.anm.scale);
    if (refined && (*refined - c.U).norm() <= kRefinementReach * options_.anm.scale) {
      c.U = *refined;
    } else if (relative(best_value) > options_.corank_zero) {
      return std::nullopt;
    }
    reported_patch_ = best_patch;
    c.tangent = p.derivative(best_a).normalized();
    double s = 0.0;
    for (std::size_t k = 0; k < best_patch; ++k) s += branch.patch_length(k);
    c.s = s + branch.arclength_in_patch(best_patch, best_a);
    // The co-rank from the singular values at the point: those below the same relative level.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(residual_.jacobian(c.U));
    const Eigen::VectorXd& sigma = svd.singularValues();
    int zero = 0;
    for (Eigen::Index k = 0; k < sigma.size(); ++k) zero += relative(sigma[k]) <= 1e3 * options_.corank_zero;
    c.corank = std::max(2, zero);
    return c;
  }

  // A co-rank point is refined to this residual (times the scale), and accepted only this close to the
  // minimum along the patch that started the refinement: farther, Gauss-Newton went to another point.
  static constexpr double kRefinedResidual = 1e-12;
  static constexpr double kRefinementReach = 1e-2;
  static constexpr int kSamplesPerPatch = 4;
  static constexpr double kDip = 0.75;

  const Residual& residual_;
  const BranchOptions& options_;
  std::vector<Sample> samples_;
  double scale_ = 0.0;
  std::size_t reported_patch_ = static_cast<std::size_t>(-1);
};

// The state of one branch being traced: the branch so far, where its next patch starts, what its closure is
// measured against, and the patch in hand.
struct Tracer {
  Tracer(const Residual& system, const BranchOptions& given, const Eigen::VectorXd& U0,
         const Eigen::VectorXd& tangent)
      : residual(system),
        options(given),
        eps(given.anm.tolerance * given.anm.scale),
        closure(given.closure_distance * given.anm.scale),
        jump(given.jump_radius * given.anm.scale),
        step(given.anm.first_order_step * given.anm.scale),
        U(U0),
        t(tangent.normalized()),
        corank(system, given) {}

  // What limit_gap computed at the end holds while the patch keeps the range it checked.
  bool end_known() const { return end_of_patch.a_max == p.a_max && end_of_patch.J.size() > 0; }

  // The branch ends here, for this reason.
  void end(BranchEnd how, std::string why) {
    branch.end = how;
    branch.message = std::move(why);
  }

  const Residual& residual;
  const BranchOptions& options;
  const double eps, closure, jump;
  double step;  // of the first-order method, which adapts it
  Branch branch;
  Eigen::VectorXd U, t;  // where the next patch starts, and its direction
  // A branch that leaves a node closes when it comes back to the node itself.
  Eigen::VectorXd start_point, start_identity;
  CorankMonitor corank;
  // The patch in hand, its end as limit_gap corrected it, and the branch's first direction.
  Patch p;
  CorrectedEnd end_of_patch;
  Eigen::VectorXd start_tangent;
};

constexpr const char* kAlreadyTraced =
    "reached a bifurcation point from which this direction is already traced";

// The next patch from (U, t), and its end corrected where the gap is limited; false (the branch failed)
// where the series could not be computed.
bool compute_next_patch(Tracer& tr) {
  const BranchOptions& options = tr.options;
  try {
    tr.p = options.anm.order == 1 ? first_order_step(tr.residual, tr.U, tr.t, options.anm, tr.step)
                                  : compute_patch(tr.residual, tr.U, tr.t, options.anm);
  } catch (const std::exception& e) {
    tr.end(BranchEnd::kFailed, e.what());
    return false;
  }
  tr.end_of_patch = CorrectedEnd{};
  if (tr.p.kind == Patch::Kind::kSeries && options.max_gap > 0)
    tr.end_of_patch = limit_gap(tr.residual, tr.p, options.max_gap * options.anm.scale, tr.eps);
  tr.start_tangent = tr.branch.patches.empty() ? tr.p.tangent() : tr.branch.patches.front().tangent();
  return true;
}

// A determinant sign change between two patch starts that no jump explains: the previous patch crossed a
// bifurcation point without seeing it. It is located on that patch (before the box test, which may end the
// branch with this patch). True when the branch ends there.
bool ends_at_unseen_point(Tracer& tr) {
  Branch& branch = tr.branch;
  if (branch.patches.empty()) return false;
  const Patch& last = branch.patches.back();
  if (last.kind == Patch::Kind::kBridge || sign_of(last.determinant) == sign_of(tr.p.determinant))
    return false;
  Crossing c = crossing_on(tr.residual, branch, last, 0.0, last.a_max, tr.eps, tr.options);
  branch.crossings.push_back(c);
  if (tr.options.on_crossing && !tr.options.on_crossing(c)) {
    tr.end(BranchEnd::kReachedTraced, kAlreadyTraced);
    return true;
  }
  return false;
}

// Leaving the box: the patch cut at the crossing, and the branch ends there. Each component of a patch stays
// within its reach of the start: when those intervals are inside the box, so is the patch, and the scan is
// not needed.
bool leaves_box(Tracer& tr) {
  const BranchOptions& options = tr.options;
  Patch& p = tr.p;
  if (!options.box || provably_inside(*options.box, p)) return false;
  constexpr int kScan = 32;
  double inside = 0.0;
  bool left = false;
  for (int j = 1; j <= kScan && !left; ++j) {
    const double a = p.a_max * j / kScan;
    if (!options.box->contains(p.at(a))) {
      p.a_max = bisect([&](double x) { return options.box->contains(p.at(x)) ? -1.0 : 1.0; }, inside, a);
      left = true;
    } else {
      inside = a;
    }
  }
  if (!left) return false;
  Branch& branch = tr.branch;
  // A bifurcation point between the patch start and the box: no next patch will reveal it by its
  // determinant, so compare with the determinant at the exit itself.
  const double det_exit = bordered_determinant(tr.residual, p.end(), p.derivative(p.a_max));
  const bool crossed = p.kind != Patch::Kind::kBridge && sign_of(det_exit) != sign_of(p.determinant);
  branch.append(std::move(p));
  if (crossed) {
    Crossing c = crossing_on(tr.residual, branch, branch.patches.back(), 0.0, branch.patches.back().a_max,
                             tr.eps, options);
    branch.crossings.push_back(c);
    if (options.on_crossing) options.on_crossing(c);
  }
  if (const std::optional<Crossing> c = tr.corank.after_append(branch)) {
    branch.crossings.push_back(*c);
    if (options.on_crossing) options.on_crossing(*c);
  }
  tr.end(BranchEnd::kLeftBox, "left the bounding box");
  return true;
}

enum class Step { kNone, kTaken, kEnded };

// The patch cut where `over` leaves it, and the branch gone on past the bridge over the point; kEnded when
// the branch ends at the crossing located on the bridge.
Step take_step(Tracer& tr, StepOver over) {
  Branch& branch = tr.branch;
  tr.p.a_max = over.a_cut;
  branch.append(std::move(tr.p));
  branch.append(std::move(over.bridge));
  Crossing c = crossing_on(tr.residual, branch, branch.patches.back(), 0.0, branch.patches.back().a_max,
                           tr.eps, tr.options);
  branch.crossings.push_back(c);
  tr.U = std::move(over.Q);
  tr.t = std::move(over.tQ);
  if (tr.options.on_crossing && !tr.options.on_crossing(c)) {
    tr.end(BranchEnd::kReachedTraced, kAlreadyTraced);
    return Step::kEnded;
  }
  return Step::kTaken;
}

// A bifurcation point ahead, seen by the series' geometric ratio: stepped over.
Step step_over_point_ahead(Tracer& tr) {
  const std::optional<double> alpha = geometric_series_ratio(tr.p);
  if (!alpha || !(*alpha > 0) || !(*alpha <= tr.p.a_max + tr.jump)) return Step::kNone;
  std::optional<StepOver> over =
      step_over_point(tr.residual, tr.p, *alpha, std::min(tr.jump, 0.5 * *alpha), tr.eps);
  return over ? take_step(tr, *std::move(over)) : Step::kNone;
}

// Closure: the patch passes back through the start point, in the start direction (not on the first patch,
// which starts at the start point); the patch is cut there and the branch is closed. The start is looked for
// only when it can be within the patch's reach of its first point. With periodic unknowns (a joint that
// turns freely), it is looked for in the period of the patch: U and U + k period are the same point.
bool closes(Tracer& tr, int n) {
  const BranchOptions& options = tr.options;
  Patch& p = tr.p;
  Eigen::VectorXd start = tr.start_point;
  for (Eigen::Index i = 0; i < options.periods.size() && i < start.size(); ++i) {
    const double T = options.periods[i];
    if (T > 0) start[i] += T * std::round((p.start()[i] - start[i]) / T);
  }
  if (n == 0 || !(tr.branch.length() > 10 * tr.closure) ||
      !((p.start() - start).norm() <= p.reach() + std::max(tr.closure, 1e-2 * p.a_max * p.a_max)))
    return false;
  const double best_a = p.closest_parameter(start, 0.0, p.a_max, 64);
  double best_d = (p.at(best_a) - start).norm();
  if (options.identity)
    best_d = std::min(best_d, (options.identity(p.at(best_a)) - tr.start_identity).norm());
  // A first-order step is a cubic between two points of the curve, off it by O(h^4) in between: it passes the
  // start point within that distance, not within the series' tolerance.
  const double reach =
      p.kind == Patch::Kind::kStep ? std::max(tr.closure, 1e-2 * p.a_max * p.a_max) : tr.closure;
  if (!(best_d <= reach && p.derivative(best_a).dot(tr.start_tangent) > 0)) return false;
  p.a_max = best_a;
  tr.branch.append(std::move(p));
  tr.end(BranchEnd::kClosed, "closed on itself");
  return true;
}

// A patch that ends exactly on a singular point (a straight branch: its series is exact, and its range,
// unbounded, is cut at a = 1, which may fall on the point): no patch can start there. The patch is cut short
// of the point and bridged over it like a point seen ahead; where that fails the branch fails there.
Step step_over_end_point(Tracer& tr) {
  Patch& p = tr.p;
  if (p.kind != Patch::Kind::kSeries ||
      tangent_at(tr.end_known() ? tr.end_of_patch.J : tr.residual.jacobian(p.end()), p.derivative(p.a_max)))
    return Step::kNone;
  if (std::optional<StepOver> over =
          step_over_point(tr.residual, p, p.a_max, std::min(tr.jump, 0.5 * p.a_max), tr.eps))
    return take_step(tr, *std::move(over));
  tr.branch.append(std::move(p));
  tr.end(BranchEnd::kFailed, "a patch ends on a singular point that could not be stepped over");
  return Step::kEnded;
}

// The patch joins the branch whole, and the next one starts at its end, corrected onto the curve; false when
// the branch ends (at a point of high co-rank traced already, or an end that could not be corrected).
bool append_whole_patch(Tracer& tr) {
  Branch& branch = tr.branch;
  const bool corrected = tr.end_known();
  tr.U = corrected ? tr.end_of_patch.U : tr.p.end();
  tr.t = tr.p.derivative(tr.p.a_max).normalized();
  const bool on_curve = corrected && tr.end_of_patch.corrected;
  branch.append(std::move(tr.p));
  if (const std::optional<Crossing> c = tr.corank.after_append(branch)) {
    branch.crossings.push_back(*c);
    if (tr.options.on_crossing && !tr.options.on_crossing(*c)) {
      tr.end(BranchEnd::kReachedTraced, "reached a point of co-rank " + std::to_string(c->corank) +
                                            " from which this direction is already traced");
      return false;
    }
  }
  // The next patch starts on the curve to rounding: the error of this one is not carried on (limit_gap has
  // usually made this correction already, from the same point along the same tangent).
  if (!(corrected ? on_curve : correct(tr.residual, tr.U, tr.t, tr.eps))) {
    tr.end(BranchEnd::kFailed, "the end point of a patch could not be corrected onto the curve");
    return false;
  }
  return true;
}

}  // namespace

Branch trace_branch(const Residual& residual, const Eigen::VectorXd& U0, const Eigen::VectorXd& tangent,
                    const BranchOptions& options, const Patch* lead_in) {
  Tracer tr(residual, options, U0, tangent);
  if (lead_in) tr.branch.append(*lead_in);
  if (!correct(residual, tr.U, tr.t, tr.eps)) {
    tr.branch.message = "the start point does not solve the equations (Newton from it did not converge)";
    return std::move(tr.branch);
  }
  tr.start_point = lead_in ? Eigen::VectorXd(lead_in->start()) : tr.U;
  tr.start_identity = options.identity ? options.identity(tr.start_point) : Eigen::VectorXd();
  for (int n = 0;; ++n) {
    if (n == options.max_patches) {
      tr.end(BranchEnd::kPatchLimit, "stopped after " + std::to_string(n) + " patches");
      break;
    }
    if (!compute_next_patch(tr) || ends_at_unseen_point(tr) || leaves_box(tr)) break;
    if (const Step s = step_over_point_ahead(tr); s != Step::kNone) {
      if (s == Step::kEnded) break;
      continue;
    }
    if (closes(tr, n)) break;
    if (const Step s = step_over_end_point(tr); s != Step::kNone) {
      if (s == Step::kEnded) break;
      continue;
    }
    if (!append_whole_patch(tr)) break;
  }
  return std::move(tr.branch);
}

}  // namespace frontier
