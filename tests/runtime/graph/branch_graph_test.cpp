// The complete branch graph on problems whose curves and crossings are known.
#include "frontier/branch_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using frontier::BranchGraph;
using frontier::GraphOptions;
using frontier::Residual;
using frontier::Seed;

constexpr double kTolerance = 1e-10;  // |R|∞ at every sample, the engine's promise
constexpr double kLocation = 1e-10;   // bifurcation points against their exact position
constexpr double kLength = 1e-8;      // total lengths by quadrature of the patches

double worst_residual(const Residual& r, const BranchGraph& g) {
  double worst = 0;
  for (const auto& b : g.branches) {
    for (const Eigen::VectorXd& U : b.samples(0.01)) worst = std::max(worst, r(U).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

double total_length(const BranchGraph& g) {
  double s = 0;
  for (const auto& b : g.branches) s += b.length();
  return s;
}

TEST(BranchGraph, TwoCrossingCirclesFromOneSeed) {
  // Radius √2 around (±1, 0): two points (0, ±1) where four arcs meet.
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
  GraphOptions options;
  const BranchGraph g =
      explore(r, {Seed{Eigen::Vector2d(1 + std::sqrt(2.0), 0), Eigen::Vector2d(0, 1)}}, options);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 2u);
  for (const auto& node : g.nodes) {
    EXPECT_NEAR(node.U[0], 0.0, kLocation);
    EXPECT_NEAR(std::fabs(node.U[1]), 1.0, kLocation);
    EXPECT_EQ(node.tangents.size(), 4u);
    for (bool traced : node.traced) EXPECT_TRUE(traced);
  }
  EXPECT_EQ(g.edges.size(), 4u);  // the four arcs, each once
  EXPECT_NEAR(total_length(g), 2 * 2 * M_PI * std::sqrt(2.0), kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

TEST(BranchGraph, LemniscateHasOneNodeAndTwoLoops) {
  // (x² + y²)² = 2 (x² - y²): one crossing at the origin, two lobes.
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto q = U[0] * U[0] + U[1] * U[1];
    R[0] = q * q - 2.0 * (U[0] * U[0] - U[1] * U[1]);
  });
  GraphOptions options;
  const BranchGraph g =
      explore(r, {Seed{Eigen::Vector2d(std::sqrt(2.0), 0), Eigen::Vector2d(0, 1)}}, options);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_LE(g.nodes[0].U.norm(), kLocation);
  EXPECT_EQ(g.nodes[0].tangents.size(), 4u);
  // Each lobe is one edge from the node back to it, plus the pieces through the seed.
  int lobes = 0;
  for (const auto& e : g.edges) lobes += e.from == 0 && e.to == 0;
  EXPECT_GE(lobes, 1);
  // The lemniscate's length is 2 √2 ϖ-related: 4 K(1/√2) with the complete elliptic integral, 7.4162987...
  EXPECT_NEAR(total_length(g), 7.416298709205487, kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

TEST(BranchGraph, DisconnectedComponentsFromProjectedSeeds) {
  // Two separate unit circles around (±3, 0): a sample near each is projected onto the curve.
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 3.0) * (U[0] - 3.0) + U[1] * U[1] - 1.0;
    const auto b = (U[0] + 3.0) * (U[0] + 3.0) + U[1] * U[1] - 1.0;
    R[0] = a * b;
  });
  std::vector<Seed> seeds;
  for (const Eigen::Vector2d& sample :
       {Eigen::Vector2d(3.5, 0.7), Eigen::Vector2d(-2.2, -0.4), Eigen::Vector2d(2.5, -0.5)}) {
    const auto U = frontier::project(r, sample, 1e-13);
    ASSERT_TRUE(U.has_value());
    seeds.push_back(Seed{*U, Eigen::Vector2d(0, 1)});
  }
  GraphOptions options;
  const BranchGraph g = explore(r, seeds, options);
  EXPECT_EQ(g.branches.size(), 2u);  // the third seed lies on a circle already traced
  EXPECT_TRUE(g.nodes.empty());
  EXPECT_NEAR(total_length(g), 4 * M_PI, kLength);
}

TEST(BranchGraph, ACurveOfSingularPointsIsTracedWithItsStuckCoordinateHeld) {
  // U = (x, y, v), ρ = 1 + sin v in [0, 2]: R = (x² + y² + ρ² - 1, ρ cos v). Its solutions are the unit
  // circle at v = -π/2, where ρ and cos v vanish together: R_2 is flat in v to third order there and J has
  // rank 1 all along the circle (the rim of a slice where a leg is at its limit and orthogonal to its axis
  // at once). Samples land up to (1e-10)^(1/3) off it in v, where J is merely ill conditioned.
  const Residual r = Residual::from(3, [](const auto* U, auto* R) {
    const auto rho = 1.0 + sin(U[2]);
    R[0] = U[0] * U[0] + U[1] * U[1] + rho * rho - 1.0;
    R[1] = rho * cos(U[2]);
  });
  frontier::Box box{Eigen::Vector3d(-1.5, -1.5, -M_PI / 2 - 0.05),
                    Eigen::Vector3d(1.5, 1.5, M_PI / 2 + 0.05)};
  const std::vector<Seed> seeds = frontier::seeds_from_samples(r, box, 40, 7, kTolerance, 0.01);
  ASSERT_FALSE(seeds.empty());
  GraphOptions options;
  options.branch.box = box;
  options.configuration = [](const Eigen::VectorXd& U) { return U; };  // no auxiliary unknowns
  const BranchGraph g = explore(r, seeds, options);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.branches.size(), 1u);  // every other seed lies on it
  EXPECT_EQ(g.branches[0].end, frontier::BranchEnd::kClosed);
  EXPECT_NEAR(total_length(g), 2 * M_PI, kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
  for (const Eigen::VectorXd& U : g.branches[0].samples(0.01)) {
    EXPECT_NEAR(std::hypot(U[0], U[1]), 1.0, kTolerance);
    // Held where the refinement put it, on the singular set: it stops once R_2' = 1.5 s² is below 1e-12.
    EXPECT_NEAR(U[2], -M_PI / 2, 1e-5);
  }
}

TEST(BranchGraph, ASeedIsNotMovedOntoASingularSetOutsideTheBox) {
  // The residual above with the box's lower end in v 1e-4 above the circle of singular points: R has no
  // solution in the box, but points at its lower end solve R to 1e-12 (ρ ≈ 5e-9). Gauss-Newton on the
  // extended system would carry a seed there onto the circle, outside the box, and its branch would run
  // along the circle there before it noticed. Left where it is, it leaves the box at once.
  const Residual r = Residual::from(3, [](const auto* U, auto* R) {
    const auto rho = 1.0 + sin(U[2]);
    R[0] = U[0] * U[0] + U[1] * U[1] + rho * rho - 1.0;
    R[1] = rho * cos(U[2]);
  });
  const double lowest = -M_PI / 2 + 1e-4;
  frontier::Box box{Eigen::Vector3d(-1.5, -1.5, lowest), Eigen::Vector3d(1.5, 1.5, M_PI / 2 + 0.05)};
  std::vector<Seed> seeds;
  for (const double a : {0.3, 2.0, 4.1}) {
    seeds.push_back(
        {Eigen::Vector3d(std::cos(a), std::sin(a), lowest), Eigen::Vector3d(-std::sin(a), std::cos(a), 0)});
  }
  for (const Seed& s : seeds) ASSERT_LE(r(s.U).lpNorm<Eigen::Infinity>(), kTolerance);
  GraphOptions options;
  options.branch.box = box;
  options.configuration = [](const Eigen::VectorXd& U) { return U; };
  const BranchGraph g = explore(r, seeds, options);
  ASSERT_FALSE(g.branches.empty());  // each seed is started, both ways
  for (const frontier::Branch& b : g.branches) {
    EXPECT_EQ(b.end, frontier::BranchEnd::kLeftBox) << b.message;
    // Newton's correction of the start, towards the circle, takes it across the box's end, and the
    // branch ends there, at its first point (a patch along the circle is 1e-2 long).
    EXPECT_LE(b.length(), 1e-4) << "ran along the circle outside the box";
  }
}

}  // namespace

// The failure line of a graph counts the branches that ended early and gives each reason once, with its
// count, in the order first met; closed branches and ends at the box or at traced parts are no failures.
TEST(BranchGraphEarlyEnds, CountsTheBranchesThatEndedEarlyAndGroupsTheirReasons) {
  auto branch = [](frontier::BranchEnd end, const std::string& message) {
    frontier::Branch b;
    b.end = end;
    b.message = message;
    return b;
  };
  BranchGraph graph;
  graph.branches.push_back(branch(frontier::BranchEnd::kClosed, "closed on itself"));
  graph.branches.push_back(branch(frontier::BranchEnd::kLeftBox, "left the bounding box"));
  EXPECT_EQ(frontier::early_ends(graph), "");

  graph.branches.push_back(branch(frontier::BranchEnd::kFailed, "could not be corrected"));
  EXPECT_EQ(frontier::early_ends(graph), "a branch ended early (could not be corrected)");

  graph.branches.push_back(branch(frontier::BranchEnd::kPatchLimit, "stopped after 1000 patches"));
  graph.branches.push_back(branch(frontier::BranchEnd::kReachedTraced, "reached a part already traced"));
  graph.branches.push_back(branch(frontier::BranchEnd::kFailed, "could not be corrected"));
  EXPECT_EQ(frontier::early_ends(graph),
            "3 branches ended early (could not be corrected, 2 times; stopped after 1000 patches)");
}
