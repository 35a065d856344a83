// Singular sets of the boundary system, where its solutions are not regular curves: curves of singular
// points (a coordinate held at a multiple root) and manifolds of solutions on which ξ is free. What finds
// them from a point near them and the pinned systems (Residual::pinned) that trace their curves regularly;
// the graph calls these where a start or a failed end lies on such a set.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <optional>
#include <vector>

#include "frontier/branch_graph.hpp"
#include "frontier/residual.hpp"

namespace frontier::graph {

// How fast the configuration moves along the unit direction t at U: a difference quotient over the first
// step away from a node. Below kStill the direction moves only the auxiliary unknowns.
constexpr double kStill = 1e-3;
// How far above the corrector's tolerance R may be on a branch of a pinned system (sheet_system below).
constexpr double kPinnedSlack = kPinnedResidualSlack;
// A degenerate node is refined to this residual (times the scale), and moved only this far (times the
// scale): farther, Gauss-Newton went to another point.
constexpr double kRefinedResidual = 1e-12;
constexpr double kRefinedDistance = 1e-3;
// A point refined onto a flat stretch of the solution set may lie this far (times the scale) from where it
// began, beyond kRefinedDistance, when R vanishes all the way between them (same_point).
constexpr double kFlatDistance = 1e-2;

// How fast the configuration moves along the unit direction t at U (GraphOptions::configuration).
Eigen::VectorXd configuration_motion(const GraphOptions& options, const Eigen::VectorXd& U,
                                     const Eigen::VectorXd& t, double scale);

// The null space of a Jacobian (n - 1 rows, or more with equations added), as orthonormal columns: singular
// values below 1e-7 of the largest (or of 1) count as zero. The first form takes J's SVD (with the full V).
Eigen::MatrixXd null_space(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd);
Eigen::MatrixXd null_space(const Eigen::MatrixXd& J);

// Where the solutions through U are not a regular curve of R, the system that traces its curve through U
// regularly (R pinned, and derivatives of R added); nullopt where U is no such point. `turn_xi`: on a
// surface of ξ, the circle of ξ at the configuration held rather than the curve of configurations.
// `held_at`: where the pinned coordinates keep their values (U, or the node a branch steps off).
std::optional<Residual> sheet_system(const Residual& residual, const GraphOptions& options,
                                     const Eigen::VectorXd& U, double scale, bool turn_xi,
                                     const Eigen::VectorXd& held_at);

// How many singular values of J are nearly zero (relative to the largest, or to 1).
int nearly_singular(const Eigen::MatrixXd& J);

// Whether the point P that Gauss-Newton reached from U, read there as of co-rank `corank`, is U itself.
bool same_point(const Residual& residual, const Eigen::VectorXd& U, int corank, const Eigen::VectorXd& P,
                double eps, double scale);

// Whether P is inside the graph's box, where there is one.
bool inside_box(const GraphOptions& options, const Eigen::VectorXd& P);

// The points of the singular sets near U that Gauss-Newton on the extended systems reaches, nearest
// configuration first; empty where J is not nearly singular.
std::vector<Eigen::VectorXd> onto_singular_set(const Residual& residual, const Eigen::VectorXd& U,
                                               double scale, const GraphOptions& options);

// A start on a pinned system: the system, the point and its tangent.
struct PinnedStart {
  Residual system;
  Eigen::VectorXd U, t;
};

// The first of `points` where R has a pinned system (ξ held) with a tangent, oriented along `direction`.
std::optional<PinnedStart> pinned_start(const Residual& residual, const GraphOptions& options,
                                        const std::vector<Eigen::VectorXd>& points,
                                        const Eigen::VectorXd& direction, double scale);

}  // namespace frontier::graph
