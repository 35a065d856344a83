// Branches: patch sequences with arclength, closure, bounding box and events.
#include "frontier/branch.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "frontier/bifurcation.hpp"

namespace frontier {

namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                   -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                   0.7966664774136267,  0.9602898564975363};
constexpr double kGaussWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                     0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                     0.2223810344533745, 0.1012285362903763};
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

double Branch::arclength_in_patch(std::size_t i, double a) const {
  const Patch& p = patches[i];
  double s = 0.0;
  const double h = a / kQuadraturePieces;
  for (int piece = 0; piece < kQuadraturePieces; ++piece) {
    const double mid = h * (piece + 0.5);
    for (int g = 0; g < 8; ++g)
      s += kGaussWeights[g] * 0.5 * h * p.derivative(mid + 0.5 * h * kGaussNodes[g]).norm();
  }
  return s;
}

void Branch::append(Patch p) {
  starts_.push_back(patches.empty() ? 0.0 : starts_.back() + lengths_.back());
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

Patch hermite_bridge(const Residual& residual, const Eigen::VectorXd& P, const Eigen::VectorXd& tP,
                     const Eigen::VectorXd& Q, const Eigen::VectorXd& tQ) {
  const double h = (Q - P).norm();
  Patch bridge;
  bridge.coefficients.resize(P.size(), 4);
  bridge.coefficients.col(0) = P;
  bridge.coefficients.col(1) = tP;
  bridge.coefficients.col(2) = (3 * (Q - P) / h - 2 * tP - tQ) / h;
  bridge.coefficients.col(3) = (tP + tQ - 2 * (Q - P) / h) / (h * h);
  bridge.a_max = h;
  for (int i = 0; i <= 8; ++i) {
    bridge.residual_max =
        std::max(bridge.residual_max, residual(bridge.at(h * i / 8)).lpNorm<Eigen::Infinity>());
  }
  return bridge;
}

namespace {

double sign_of(double x) { return x < 0 ? -1.0 : 1.0; }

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

// Records a crossing located on `piece` (the last patch of the branch) between a = lo and a = hi.
Crossing crossing_on(const Residual& residual, const Branch& branch, const Patch& piece, double lo, double hi,
                     double eps) {
  Crossing c;
  c.U = locate_bifurcation(
      residual, [&](double a) { return piece.at(a); }, [&](double a) { return piece.derivative(a); }, lo, hi,
      eps);
  // The parameter of the closest point of the piece gives the direction and the arclength.
  const double best = piece.closest_parameter(c.U, lo, hi, 200);
  c.tangent = piece.derivative(best).normalized();
  c.s = branch.length() - branch.arclength_in_patch(branch.patches.size() - 1, piece.a_max) +
        branch.arclength_in_patch(branch.patches.size() - 1, best);
  return c;
}

}  // namespace

Branch trace_branch(const Residual& residual, const Eigen::VectorXd& U0, const Eigen::VectorXd& tangent,
                    const BranchOptions& options, const Patch* lead_in) {
  Branch branch;
  if (lead_in) branch.append(*lead_in);
  const double eps = options.anm.tolerance * options.anm.scale;
  Eigen::VectorXd U = U0;
  Eigen::VectorXd t = tangent.normalized();
  if (!correct(residual, U, t, eps)) {
    branch.message = "the start point does not solve the equations (Newton from it did not converge)";
    return branch;
  }
  // A branch that leaves a node closes when it comes back to the node itself.
  const Eigen::VectorXd start = lead_in ? Eigen::VectorXd(lead_in->start()) : U;
  const double closure = options.closure_distance * options.anm.scale;
  double step = options.anm.first_order_step * options.anm.scale;  // first-order method only
  for (int n = 0;; ++n) {
    if (n == options.max_patches) {
      branch.end = BranchEnd::kPatchLimit;
      branch.message = "stopped after " + std::to_string(n) + " patches";
      return branch;
    }
    Patch p;
    try {
      p = options.anm.order == 1 ? first_order_step(residual, U, t, options.anm, step)
                                 : compute_patch(residual, U, t, options.anm);
    } catch (const std::exception& e) {
      branch.end = BranchEnd::kFailed;
      branch.message = e.what();
      return branch;
    }
    Eigen::VectorXd start_tangent = branch.patches.empty() ? p.tangent() : branch.patches.front().tangent();

    // Leaving the box: cut at the crossing.
    if (options.box) {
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
      if (left) {
        // A bifurcation point between the patch start and the box: no next patch will reveal it by its
        // determinant, so compare with the determinant at the exit itself.
        const double det_exit = bordered_determinant(residual, p.end(), p.derivative(p.a_max));
        const bool crossed = p.kind != Patch::Kind::kBridge && sign_of(det_exit) != sign_of(p.determinant);
        branch.append(std::move(p));
        if (crossed) {
          Crossing c = crossing_on(residual, branch, branch.patches.back(), 0.0, branch.patches.back().a_max, eps);
          branch.crossings.push_back(c);
          if (options.on_crossing) options.on_crossing(c);
        }
        branch.end = BranchEnd::kLeftBox;
        branch.message = "left the bounding box";
        return branch;
      }
    }

    // A determinant sign change between two patch starts that no jump explains: the previous patch crossed
    // a bifurcation point without seeing it. Locate it on that patch.
    const double jump = options.jump_radius * options.anm.scale;
    if (!branch.patches.empty()) {
      const Patch& last = branch.patches.back();
      if (last.kind != Patch::Kind::kBridge && sign_of(last.determinant) != sign_of(p.determinant)) {
        Crossing c = crossing_on(residual, branch, last, 0.0, last.a_max, eps);
        branch.crossings.push_back(c);
        if (options.on_crossing && !options.on_crossing(c)) {
          branch.end = BranchEnd::kReachedTraced;
          branch.message = "reached a bifurcation point from which this direction is already traced";
          return branch;
        }
      }
    }

    // A bifurcation point ahead: step over it.
    if (const std::optional<double> alpha = geometric_series_ratio(p);
        alpha && *alpha > 0 && *alpha <= p.a_max + jump) {
      const double d0 = std::min(jump, 0.5 * *alpha);
      const double a_cut = std::min(p.a_max, std::max(0.0, *alpha - d0));
      const Eigen::VectorXd P = p.at(a_cut);
      const Eigen::VectorXd tP = p.derivative(a_cut).normalized();
      Eigen::VectorXd Q = P + 2 * d0 * tP;
      if (correct(residual, Q, tP, eps)) {
        const double det_P = bordered_determinant(residual, P, tP);
        const double det_Q = bordered_determinant(residual, Q, tP);
        if (sign_of(det_P) != sign_of(det_Q)) {
          const std::optional<Eigen::VectorXd> tQ = tangent_at(residual.jacobian(Q), tP);
          if (tQ) {
            p.a_max = a_cut;
            branch.append(std::move(p));
            Patch bridge = hermite_bridge(residual, P, tP, Q, *tQ);
            bridge.kind = Patch::Kind::kBridge;
            bridge.determinant = det_P;
            branch.append(bridge);
            Crossing c = crossing_on(residual, branch, branch.patches.back(), 0.0, bridge.a_max, eps);
            branch.crossings.push_back(c);
            if (options.on_crossing && !options.on_crossing(c)) {
              branch.end = BranchEnd::kReachedTraced;
              branch.message = "reached a bifurcation point from which this direction is already traced";
              return branch;
            }
            U = Q;
            t = *tQ;
            continue;
          }
        }
      }
    }

    // Closure: the patch passes back through the start point, in the start direction.
    // (Not on the first patch, which starts at the start point.)
    if (n > 0 && branch.length() > 10 * closure) {
      const double best_a = p.closest_parameter(start, 0.0, p.a_max, 64);
      const double best_d = (p.at(best_a) - start).norm();
      // A first-order step is a cubic between two points of the curve, off it by O(h^4) in between: it
      // passes the start point within that distance, not within the series' tolerance.
      const double reach = p.kind == Patch::Kind::kStep ? std::max(closure, 1e-2 * p.a_max * p.a_max) : closure;
      if (best_d <= reach && p.derivative(best_a).dot(start_tangent) > 0) {
        p.a_max = best_a;
        branch.append(std::move(p));
        branch.end = BranchEnd::kClosed;
        branch.message = "closed on itself";
        return branch;
      }
    }

    U = p.end();
    t = p.derivative(p.a_max).normalized();
    branch.append(std::move(p));
    // The next patch starts on the curve to rounding: the error of this one is not carried on.
    if (!correct(residual, U, t, eps)) {
      branch.end = BranchEnd::kFailed;
      branch.message = "the end point of a patch could not be corrected onto the curve";
      return branch;
    }
  }
}

}  // namespace frontier
