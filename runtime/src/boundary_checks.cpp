// The residual along everything a boundary writes, and the points of its plane it holds.
#include "boundary_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "planar/region_test.hpp"

namespace frontier {

namespace {

// The arclength spacing (times the scale) of the traced curves' polylines that a point is measured against.
constexpr double kSampleSpacing = 0.01;

// Whether p lies within `margin` of a traced curve, seen in the plane.
bool on_a_traced_curve(const WorkspaceBoundary& out, const Eigen::Vector2d& p, double margin) {
  for (const Branch& branch : out.graph.branches) {
    const std::vector<Eigen::VectorXd> samples = branch.samples(kSampleSpacing * out.scale);
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
      const Eigen::Vector2d a = out.plane_point(samples[i]), d = out.plane_point(samples[i + 1]) - a;
      const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      if ((a + t * d - p).norm() <= margin) return true;
    }
  }
  return false;
}

}  // namespace

// |R|∞ over everything the graph holds, as a reader of its patches would evaluate it: every patch at
// kResidualPoints + 1 evenly spaced parameters of [0, a_max] (the written samples and cut points are
// points of the patches), and every node.
constexpr int kResidualPoints = 32;
double largest_residual(const Residual& residual, const BranchGraph& graph) {
  double worst = 0;
  Eigen::VectorXd U(residual.unknowns()), R(residual.equations());
  for (const Branch& b : graph.branches) {
    for (const Patch& p : b.patches) {
      for (int k = 0; k <= kResidualPoints; ++k) {
        p.evaluate(p.a_max * k / kResidualPoints, U.data());
        residual.evaluate(U.data(), R.data());
        worst = std::max(worst, R.lpNorm<Eigen::Infinity>());
      }
    }
  }
  for (const GraphNode& n : graph.nodes) worst = std::max(worst, residual(n.U).lpNorm<Eigen::Infinity>());
  return worst;
}

// The residual along the graph against the engine's bound: noted a little above it (between the points
// where each patch is checked), a failure far above it.
void check_residual(WorkspaceBoundary& out) {
  // The engine promises |R| <= bound along every patch; points between its checks may exceed it a little,
  // and the first-order method only puts the ends of its steps on the curve.
  out.residual_bound = out.anm.tolerance * out.scale;
  if (out.graph.pinned_branches > 0) {
    out.residual_bound *= kPinnedResidualSlack;
    out.notes.push_back(fmt::format(
        "{} branches lie on surfaces of solutions or curves of singular points, traced on pinned systems "
        "that hold R to {:g} times the tolerance: the residual bound is {:.2e}",
        out.graph.pinned_branches, kPinnedResidualSlack, out.residual_bound));
  }
  const double bound = out.residual_bound;
  if (!(out.max_residual > bound)) return;
  char what_text[160];
  std::snprintf(what_text, sizeof what_text,
                "the largest residual at samples of the branches is %.2e, above the bound %.2e",
                out.max_residual, bound);
  const std::string what = what_text;
  if (out.max_residual > 100 * bound) {
    out.failure += (out.failure.empty() ? "" : "\n") + what +
                   (out.anm.order == 1
                        ? ": with order 1 only the ends of the steps are on the curve; use order 2 or more"
                        : ": try a smaller tolerance or a lower order");
  } else {
    out.notes.push_back(what + " (between the points where each patch is checked)");
  }
}

bool holds(const WorkspaceBoundary& boundary, const Eigen::Vector2d& p, double margin) {
  return (boundary.planar && planar::in_region(*boundary.planar, p, margin)) ||
         on_a_traced_curve(boundary, p, margin);
}

}  // namespace frontier
