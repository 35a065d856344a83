// Planar workspaces: the pipeline of the analysis (its stages live in planar/, one file per step of
// planar_workspace.hpp), and the adapter from a traced branch to a continuous curve.
#include "frontier/planar_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "planar/analysis.hpp"

namespace frontier {

const char* to_string(PieceKind kind) {
  switch (kind) {
    case PieceKind::kOuter:
      return "outer";
    case PieceKind::kInterior:
      return "interior";
  }
  return "?";
}

namespace {

// The options' tolerances and counts as the stages need them: anything else is the caller's error.
void check_options(const PlanarWorkspaceOptions& options) {
  const std::string where = "analyse_planar_workspace: ";
  auto positive = [](double x) { return x > 0 && std::isfinite(x); };
  if (!positive(options.side_offset) || !positive(options.flatness) ||
      !positive(options.crossing_tolerance) || !positive(options.join_tolerance) ||
      !positive(options.overlap_tolerance) || !positive(options.degenerate_extent) ||
      !positive(options.fold_speed) || !positive(options.quadrature_tolerance)) {
    throw std::invalid_argument(where + "every tolerance in the options must be positive and finite");
  }
  if (options.classification_points < 1 || options.samples_per_curve < 2 || options.max_refinement < 0) {
    throw std::invalid_argument(where + "expected at least 1 classification point and 2 samples per curve");
  }
}

// A patch's image under the linear map `plane`: its coefficients, and a Padé form's numerator, mapped.
Patch projected_patch(const Patch& patch, const Eigen::MatrixXd& plane) {
  Patch out;
  out.kind = patch.kind;
  out.a_max = patch.a_max;
  out.coefficients = plane * patch.coefficients;
  if (patch.rational()) {
    out.numerator = plane * patch.numerator;
    out.denominator = patch.denominator;
    out.denominator_floor = patch.denominator_floor;
  }
  return out;
}

}  // namespace

BranchPlanarCurve planar_curve(const Branch& branch, int id, int first_output, int first_input, int inputs) {
  if (branch.patches.empty()) throw std::invalid_argument("planar_curve: the branch has no patches");
  const int n = static_cast<int>(branch.patches.front().coefficients.rows());
  if (first_output < 0 || first_output + 2 > n) {
    throw std::invalid_argument("planar_curve: expected outputs inside the " + std::to_string(n) +
                                " unknowns of the branch");
  }
  Eigen::MatrixXd plane = Eigen::MatrixXd::Zero(2, n);
  plane(0, first_output) = plane(1, first_output + 1) = 1;
  return planar_curve(branch, id, plane, Eigen::Vector2d::Zero(), first_input, inputs);
}

BranchPlanarCurve planar_curve(const Branch& branch, int id, const Eigen::MatrixXd& plane,
                               const Eigen::Vector2d& offset, int first_input, int inputs) {
  if (branch.patches.empty()) throw std::invalid_argument("planar_curve: the branch has no patches");
  const int n = static_cast<int>(branch.patches.front().coefficients.rows());
  if (plane.rows() != 2 || plane.cols() != n || inputs < 0 ||
      (inputs > 0 && (first_input < 0 || first_input + inputs > n))) {
    throw std::invalid_argument("planar_curve: expected a 2 x " + std::to_string(n) +
                                " projection and inputs inside the unknowns of the branch");
  }
  // Where each patch starts, in t and in arclength.
  auto starts = std::make_shared<std::vector<double>>();
  auto lengths = std::make_shared<std::vector<double>>();
  double t = 0, s = 0;
  for (std::size_t i = 0; i < branch.patches.size(); ++i) {
    starts->push_back(t);
    lengths->push_back(s);
    t += branch.patches[i].a_max;
    s += branch.patch_length(i);  // computed once, when the patch was appended
  }
  const Branch* b = &branch;
  // The patch holding t and the parameter inside it.
  auto locate = [b, starts](double x) {
    const auto it = std::upper_bound(starts->begin(), starts->end(), x);
    const std::size_t i = it == starts->begin() ? 0 : static_cast<std::size_t>(it - starts->begin()) - 1;
    return std::make_pair(i, std::clamp(x - (*starts)[i], 0.0, b->patches[i].a_max));
  };
  // The patches projected onto the plane once (the projection is linear, so it commutes with the series and
  // with a Padé form's numerator): the analysis evaluates the curve some 10^5 times, in two coordinates.
  auto projected = std::make_shared<std::vector<Patch>>();
  for (const Patch& patch : branch.patches) projected->push_back(projected_patch(patch, plane));
  BranchPlanarCurve out;
  out.curve.id = id;
  out.curve.length = t;
  out.curve.closed = branch.end == BranchEnd::kClosed;
  out.curve.point = [projected, locate, offset](double x) -> Eigen::Vector2d {
    const auto [i, a] = locate(x);
    Eigen::Vector2d p;
    (*projected)[i].evaluate(a, p.data());
    return p + offset;
  };
  out.curve.derivative = [projected, locate](double x) -> Eigen::Vector2d {
    const auto [i, a] = locate(x);
    Eigen::Vector2d p, d;
    (*projected)[i].evaluate(a, p.data(), d.data());
    return d;
  };
  if (inputs > 0) {
    out.curve.inputs = [b, locate, first_input, inputs](double x) -> Eigen::VectorXd {
      const auto [i, a] = locate(x);
      return b->patches[i].at(a).segment(first_input, inputs);
    };
  }
  for (std::size_t i = 1; i < starts->size(); ++i) out.curve.breaks.push_back((*starts)[i]);
  out.arclength = [b, locate, lengths](double x) {
    const auto [i, a] = locate(x);
    return (*lengths)[i] + b->arclength_in_patch(i, a);
  };
  return out;
}

PlanarWorkspace analyse_planar_workspace(const std::vector<PlanarCurve>& curves,
                                         const std::function<bool(const Eigen::Vector2d&)>& reachable,
                                         const PlanarWorkspaceOptions& options) {
  if (!reachable) throw std::invalid_argument("analyse_planar_workspace: the reachability test is empty");
  return analyse_planar_workspace(
      curves,
      [&reachable](const Eigen::Vector2d& point, const Eigen::VectorXd*, ReachSearch) {
        return reachable(point);
      },
      options);
}

PlanarWorkspace analyse_planar_workspace(const std::vector<PlanarCurve>& curves,
                                         const PlanarReachability& reachable,
                                         const PlanarWorkspaceOptions& options) {
  if (curves.empty()) throw std::invalid_argument("analyse_planar_workspace: no curves");
  if (!reachable) throw std::invalid_argument("analyse_planar_workspace: the reachability test is empty");
  check_options(options);
  planar::PlanarAnalysis state(options, reachable);
  if (!planar::sample_curves(state, curves)) return std::move(state.out);
  planar::refine_curves(state);
  planar::find_crossings(state);
  planar::cut_at_ends_and_vertices(state);
  planar::cut_into_pieces(state);
  planar::recognise_duplicates(state);
  planar::classify_pieces(state);
  planar::chain_loops(state);
  return std::move(state.out);
}

}  // namespace frontier
