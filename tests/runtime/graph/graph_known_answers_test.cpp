// The branch graph on problems whose every curve, crossing and count is known in closed form: the unit
// circle, two crossing circles, a lemniscate, a pitchfork, a co-rank-2 point, the step-over bridge,
// deduplication by identity, seeding from samples; each for the orders K = 10, 20, 30 and with Padé
// approximants off and on, which must all give the same graph (the same counts, nodes within kLocation of the
// analytic points, and the same residual bound at dense samples).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "frontier/bifurcation.hpp"
#include "frontier/branch_graph.hpp"

namespace {

using frontier::BranchGraph;
using frontier::GraphOptions;
using frontier::NodeType;
using frontier::Residual;
using frontier::Seed;

constexpr double kTolerance = 1e-10;  // |R|∞ at every dense sample: the engine's promise
constexpr double kLocation = 1e-10;   // nodes against their analytic position
constexpr double kLength = 1e-8;      // lengths by quadrature of the patches
constexpr double kSampleSpacing = 0.005;

double worst_residual(const Residual& r, const BranchGraph& g) {
  double worst = 0;
  for (const auto& b : g.branches) {
    for (const Eigen::VectorXd& U : b.samples(kSampleSpacing)) {
      worst = std::max(worst, r(U).lpNorm<Eigen::Infinity>());
    }
  }
  return worst;
}

// The length of the graph: its edges, each an arclength range of a branch (a branch may run on past its
// last node before it stops; that part is no edge).
double total_length(const BranchGraph& g) {
  double s = 0;
  for (const auto& e : g.edges) {
    const double length = g.branches[static_cast<std::size_t>(e.branch)].length();
    s += e.s_begin <= e.s_end ? e.s_end - e.s_begin : length - e.s_begin + e.s_end;
  }
  return s;
}

frontier::Box square(int n, double half) {
  return frontier::Box{Eigen::VectorXd::Constant(n, -half), Eigen::VectorXd::Constant(n, half)};
}

// The order K and Padé off or on: every test below runs for each.
class KnownGraph : public ::testing::TestWithParam<std::tuple<int, bool>> {
 protected:
  static int order() { return std::get<0>(GetParam()); }
  GraphOptions options() const {
    GraphOptions o;
    o.branch.anm.order = order();
    o.branch.anm.pade = std::get<1>(GetParam());
    return o;
  }
};

std::string name_of(const ::testing::TestParamInfo<std::tuple<int, bool>>& info) {
  return "K" + std::to_string(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Pade" : "Series");
}

// x² + y² = 1: one closed branch of length 2π, no node.
TEST_P(KnownGraph, UnitCircleIsOneClosedBranch) {
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; });
  const BranchGraph g = explore(r, {Seed{Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)}}, options());
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.branches.size(), 1u);
  EXPECT_TRUE(g.nodes.empty());
  EXPECT_EQ(g.branches[0].end, frontier::BranchEnd::kClosed);
  EXPECT_NEAR(total_length(g), 2 * M_PI, kLength);
  int rational = 0;
  for (const auto& p : g.branches[0].patches) rational += p.rational();
  if (std::get<1>(GetParam())) {
    EXPECT_GE(rational, 1) << "Padé on: no patch took the rational form";
  } else {
    EXPECT_EQ(rational, 0);
  }
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// Radius √2 around (±1, 0): two points (0, ±1) where four arcs meet, each arc found once.
TEST_P(KnownGraph, TwoCrossingCircles) {
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
  const BranchGraph g =
      explore(r, {Seed{Eigen::Vector2d(1 + std::sqrt(2.0), 0), Eigen::Vector2d(0, 1)}}, options());
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 2u);
  for (const auto& node : g.nodes) {
    EXPECT_EQ(node.type, NodeType::kBifurcation);
    EXPECT_NEAR(node.U[0], 0.0, kLocation);
    EXPECT_NEAR(std::fabs(node.U[1]), 1.0, kLocation);
    EXPECT_EQ(node.tangents.size(), 4u);
    for (bool traced : node.traced) EXPECT_TRUE(traced);
  }
  EXPECT_EQ(g.edges.size(), 4u);
  EXPECT_NEAR(total_length(g), 2 * 2 * M_PI * std::sqrt(2.0), kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// (x² + y²)² = 2 (x² - y²): one crossing at the origin with four tangents, two lobes of total length
// 4 K(1/√2) √2 = 7.416298709205487 (K the complete elliptic integral of the first kind).
TEST_P(KnownGraph, LemniscateHasOneNodeAndTwoLobes) {
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto q = U[0] * U[0] + U[1] * U[1];
    R[0] = q * q - 2.0 * (U[0] * U[0] - U[1] * U[1]);
  });
  const BranchGraph g =
      explore(r, {Seed{Eigen::Vector2d(std::sqrt(2.0), 0), Eigen::Vector2d(0, 1)}}, options());
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_LE(g.nodes[0].U.norm(), kLocation);
  EXPECT_EQ(g.nodes[0].tangents.size(), 4u);
  for (bool traced : g.nodes[0].traced) EXPECT_TRUE(traced);
  EXPECT_NEAR(total_length(g), 7.416298709205487, kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// y (x² + y² - 1) = 0 in [-2, 2]²: the x axis, invariant under y -> -y, and the unit circle, whose two halves
// are exchanged by it, meet at (±1, 0) — a pitchfork at each. Three pieces of the axis and two half circles.
TEST_P(KnownGraph, PitchforkOfAxisAndCircle) {
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[1] * (U[0] * U[0] + U[1] * U[1] - 1.0); });
  GraphOptions o = options();
  o.branch.box = square(2, 2.0);
  const BranchGraph g = explore(r, {Seed{Eigen::Vector2d(0.3, 0), Eigen::Vector2d(1, 0)}}, o);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 2u);
  for (const auto& node : g.nodes) {
    EXPECT_EQ(node.type, NodeType::kBifurcation);
    EXPECT_NEAR(std::fabs(node.U[0]), 1.0, kLocation);
    EXPECT_NEAR(node.U[1], 0.0, kLocation);
    EXPECT_EQ(node.tangents.size(), 4u);
    for (bool traced : node.traced) EXPECT_TRUE(traced);
  }
  EXPECT_NE(g.nodes[0].U[0], g.nodes[1].U[0]);
  // (-2,-1), (-1,1), (1,2) on the axis, the middle one cut in two by the seed; the two half circles.
  EXPECT_EQ(g.edges.size(), 6u);
  // At K = 10 the edges used to miss 8.6e-8 of the length: near each node |J| is small, so the patches just
  // past the bridge met the residual tolerance up to 8e-7 off the circle, and the correction of each patch
  // end onto the curve left a gap that no patch length counts. BranchOptions::max_gap now shortens such
  // patches; every order is held to the quadrature's kLength.
  EXPECT_NEAR(total_length(g), 4.0 + 2 * M_PI, kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// Why the pitchfork's length at K = 10 needs BranchOptions::max_gap: without it the patches next to the nodes
// end up to 8e-7 off the circle within the residual tolerance (|J| ∝ the distance to the node), and the
// corrections to the next starts leave gaps that the edges' lengths miss (8.6e-8 in all, measured).
TEST(PitchforkGaps, LengthIsExactOnlyWithTheGapCheck) {
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[1] * (U[0] * U[0] + U[1] * U[1] - 1.0); });
  GraphOptions o;
  o.branch.anm.order = 10;
  o.branch.box = square(2, 2.0);
  const std::vector<Seed> seeds = {Seed{Eigen::Vector2d(0.3, 0), Eigen::Vector2d(1, 0)}};
  const double with_check = total_length(explore(r, seeds, o)) - (4.0 + 2 * M_PI);
  o.branch.max_gap = 0;
  const double without = total_length(explore(r, seeds, o)) - (4.0 + 2 * M_PI);
  EXPECT_LE(std::fabs(with_check), kLength);
  EXPECT_GT(std::fabs(without), kLength);
}

// Two circles crossing at right angles at (0, ±1): the crossings are stepped over by Hermite bridges (the
// geometric series of the last coefficients sees them coming), and the bridge itself stays on the curve.
// At K = 10 the last three coefficients are too few to show the geometric series reliably: the bridge is
// a feature of the higher orders.
class HighOrder : public KnownGraph {};

TEST_P(HighOrder, SteppedOverCrossingsAreBridgedOnTheCurve) {
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
  frontier::BranchOptions o = options().branch;
  // Started at 1/100 of a turn before the crossing at (0, 1): the first patch sees it ahead.
  const double angle = 0.74 * M_PI;
  const Eigen::Vector2d start(1 + std::sqrt(2.0) * std::cos(angle), std::sqrt(2.0) * std::sin(angle));
  const frontier::Branch b = trace_branch(r, start, Eigen::Vector2d(-std::sin(angle), std::cos(angle)), o);
  ASSERT_EQ(b.end, frontier::BranchEnd::kClosed) << b.message;
  int bridges = 0;
  for (const auto& p : b.patches) {
    if (p.kind != frontier::Patch::Kind::kBridge) continue;
    ++bridges;
    // The step over is twice the jump radius along the tangent, then corrected onto the curve.
    EXPECT_LE(p.a_max, 2.01 * o.jump_radius * o.anm.scale);
    for (int j = 0; j <= 200; ++j) {
      EXPECT_LE(r(p.at(p.a_max * j / 200)).lpNorm<Eigen::Infinity>(), kTolerance);
    }
  }
  EXPECT_GE(b.crossings.size(), 2u);
  for (const auto& c : b.crossings) {
    EXPECT_NEAR(c.U[0], 0.0, kLocation);
    EXPECT_NEAR(std::fabs(c.U[1]), 1.0, kLocation);
  }
  EXPECT_GE(bridges, 1) << "no crossing was stepped over: the bridge is not exercised";
}

// x² = y², y² = z² in [-1, 1]³: four lines through the origin, where J = 0 (co-rank 2). Along each line
// det [J; t^T] touches zero without changing sign, so only the co-rank monitor can see the point; from it
// the bifurcation equations give all eight directions, and the graph is eight half lines.
TEST_P(KnownGraph, CorankTwoPointFoundAlongABranch) {
  const Residual r = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] - U[1] * U[1];
    R[1] = U[1] * U[1] - U[2] * U[2];
  });
  GraphOptions o = options();
  o.branch.box = square(3, 1.0);
  o.branch.detect_corank = true;
  const BranchGraph g = explore(r, {Seed{Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1, 1, 1)}}, o);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_EQ(g.nodes[0].type, NodeType::kDegenerate);
  EXPECT_EQ(g.nodes[0].corank, 2);
  EXPECT_LE(g.nodes[0].U.norm(), kLocation);
  EXPECT_EQ(g.nodes[0].tangents.size(), 8u);
  for (bool traced : g.nodes[0].traced) EXPECT_TRUE(traced);
  // Each half line from the origin to a corner of the cube; the seed cuts its own in two.
  EXPECT_EQ(g.edges.size(), 9u);
  int from_node = 0;
  for (const auto& e : g.edges) from_node += (e.from == 0) + (e.to == 0);
  EXPECT_EQ(from_node, 8);
  EXPECT_NEAR(total_length(g), 8 * std::sqrt(3.0), kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// The curved version: x² - y² + z³/2 = 0, y² - z² + x³/2 = 0 in [-0.5, 0.5]³. Four curved branches through
// the origin, where J = 0. The monitor's minimum along a patch is only near the point; Gauss-Newton on the
// co-rank-2 extended system puts the node on it, and all eight directions are followed.
TEST_P(KnownGraph, CurvedCorankTwoPointIsRefinedOntoThePoint) {
  const Residual r = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] - U[1] * U[1] + 0.5 * U[2] * U[2] * U[2];
    R[1] = U[1] * U[1] - U[2] * U[2] + 0.5 * U[0] * U[0] * U[0];
  });
  GraphOptions o = options();
  o.branch.box = square(3, 0.5);
  o.branch.detect_corank = true;
  const std::optional<Eigen::VectorXd> seed = frontier::project(r, Eigen::Vector3d(0.2, 0.2, 0.2), 1e-14);
  ASSERT_TRUE(seed.has_value());
  const BranchGraph g = explore(r, {Seed{*seed, Eigen::Vector3d(1, 1, 1)}}, o);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_EQ(g.nodes[0].type, NodeType::kDegenerate);
  EXPECT_EQ(g.nodes[0].corank, 2);
  EXPECT_LE(g.nodes[0].U.norm(), kLocation);
  EXPECT_LE(r(g.nodes[0].U).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(g.nodes[0].tangents.size(), 8u);
  for (bool traced : g.nodes[0].traced) EXPECT_TRUE(traced);
  EXPECT_EQ(g.edges.size(), 9u);
  int from_node = 0;
  for (const auto& e : g.edges) from_node += (e.from == 0) + (e.to == 0);
  EXPECT_EQ(from_node, 8);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// Notes that a node's tangents came from the perturbation fallback are expected; any other note fails.
int perturbation_notes(const BranchGraph& g) {
  int count = 0;
  for (const std::string& n : g.notes) {
    if (n.find("random-perturbation fallback") != std::string::npos) {
      ++count;
    } else {
      ADD_FAILURE() << n;
    }
  }
  return count;
}

// Two crossing circles with the bifurcation equation's tangents set aside (GraphOptions::force_perturbation):
// the random-perturbation fallback alone must give both nodes their four tangents, to the accuracy that the
// bridges off the nodes need (their residual is checked at dense samples like every other piece), and the
// same graph as the bifurcation equation gives.
TEST_P(KnownGraph, PerturbationFallbackFindsEveryBranchOfTwoCircles) {
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
  GraphOptions o = options();
  o.force_perturbation = true;
  const BranchGraph g = explore(r, {Seed{Eigen::Vector2d(1 + std::sqrt(2.0), 0), Eigen::Vector2d(0, 1)}}, o);
  EXPECT_EQ(perturbation_notes(g), 2);
  ASSERT_EQ(g.nodes.size(), 2u);
  for (const auto& node : g.nodes) {
    EXPECT_TRUE(node.perturbation_used);
    EXPECT_NEAR(node.U[0], 0.0, kLocation);
    EXPECT_NEAR(std::fabs(node.U[1]), 1.0, kLocation);
    ASSERT_EQ(node.tangents.size(), 4u);
    // The circles cross at right angles along the diagonals: every tangent is (±1, ±1)/√2, to the
    // O(r²) of the Richardson extrapolation at r = 1e-2 / 4^7 (and the Newton solves at those radii).
    for (const Eigen::VectorXd& t : node.tangents) {
      EXPECT_NEAR(std::fabs(t[0]), M_SQRT1_2, 1e-8);
      EXPECT_NEAR(std::fabs(t[1]), M_SQRT1_2, 1e-8);
    }
    for (bool traced : node.traced) EXPECT_TRUE(traced);
  }
  EXPECT_EQ(g.edges.size(), 4u);
  EXPECT_NEAR(total_length(g), 2 * 2 * M_PI * std::sqrt(2.0), kLength);
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// x y (x² - y²) = 0 in [-1, 1]²: four lines through the origin, where R vanishes to fourth order, so that the
// bifurcation equation's quadratic form is identically zero and gives no tangent. det [J; t^T] ∝ s³ along
// each line changes sign there, so the node is found; its eight directions come from the fallback.
TEST_P(KnownGraph, PerturbationFallbackAtAPointOfFourthOrderContact) {
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[1] * (U[0] * U[0] - U[1] * U[1]); });
  GraphOptions o = options();
  o.branch.box = square(2, 1.0);
  const BranchGraph g = explore(r, {Seed{Eigen::Vector2d(0.5, 0), Eigen::Vector2d(1, 0)}}, o);
  EXPECT_EQ(perturbation_notes(g), 1);
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_TRUE(g.nodes[0].perturbation_used);
  EXPECT_LE(g.nodes[0].U.norm(), kLocation);
  ASSERT_EQ(g.nodes[0].tangents.size(), 8u);
  std::vector<int> directions(8, 0);  // of the eight rays at multiples of 45°
  for (const Eigen::VectorXd& t : g.nodes[0].tangents) {
    const double angle = std::atan2(t[1], t[0]) / (M_PI / 4);
    const long k = std::lround(angle);
    EXPECT_NEAR(angle, static_cast<double>(k), 1e-9);
    ++directions[static_cast<std::size_t>((k + 8) % 8)];
  }
  for (int d : directions) EXPECT_EQ(d, 1);
  for (bool traced : g.nodes[0].traced) EXPECT_TRUE(traced);
  EXPECT_EQ(g.edges.size(), 9u);  // eight rays, the seed cutting its own in two
  // Every ray ends where the line leaves the box, at (±1, 0), (0, ±1) or (±1, ±1), and the rays' lengths
  // add up to 4 + 4√2. The length is the sharper test here: |J| ~ r³ near the node, so points up to ε/|J|
  // off the line (1e-5 at r = 3e-3) meet the residual tolerance ε, and without BranchOptions::max_gap the
  // first patches off the node ended that far from where the next one started, 2e-6 to 5e-5 of length lost.
  EXPECT_NEAR(total_length(g), 4 + 4 * std::sqrt(2.0), kLength);
  for (const auto& b : g.branches) {
    ASSERT_EQ(b.end, frontier::BranchEnd::kLeftBox) << b.message;
    const Eigen::VectorXd end = b.patches.back().end();
    EXPECT_NEAR(end.lpNorm<Eigen::Infinity>(), 1.0, kLocation);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(std::fabs(end[i]) * (1 - std::fabs(end[i])), 0.0, kLocation) << end.transpose();
    }
  }
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// The pitchfork graph twice, at z = 1 and z = -1 (R_2 = z² - 1): with the identity (x, y, z²) the copy at
// z = -1 is the same physical graph. Its branch from the second seed is dropped, the nodes it meets are
// mirrors of the first copy's nodes, and no branch leaves a mirror.
TEST_P(KnownGraph, SymmetricCopyIsKeptOnce) {
  const Residual r = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[1] * (U[0] * U[0] + U[1] * U[1] - 1.0);
    R[1] = U[2] * U[2] - 1.0;
  });
  GraphOptions o = options();
  o.branch.box = square(3, 2.0);
  o.identity = [](const Eigen::VectorXd& U) {
    return Eigen::VectorXd(Eigen::Vector3d(U[0], U[1], U[2] * U[2]));
  };
  const BranchGraph g = explore(r,
                                {Seed{Eigen::Vector3d(0.3, 0, 1), Eigen::Vector3d(1, 0, 0)},
                                 Seed{Eigen::Vector3d(0.3, 0, -1), Eigen::Vector3d(1, 0, 0)}},
                                o);
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  EXPECT_EQ(g.edges.size(), 6u);
  EXPECT_NEAR(total_length(g), 4.0 + 2 * M_PI, kLength);
  EXPECT_GE(g.duplicates_dropped, 1);
  int originals = 0;
  for (std::size_t k = 0; k < g.nodes.size(); ++k) {
    const auto& node = g.nodes[k];
    if (node.mirror_of < 0) {
      ++originals;
      EXPECT_NEAR(node.U[2], 1.0, kLocation);
      continue;
    }
    // A mirror: the same (x, y) and z of the other sign; none of the kept edges starts or ends at it.
    const auto& original = g.nodes[static_cast<std::size_t>(node.mirror_of)];
    EXPECT_LE((node.U.head(2) - original.U.head(2)).norm(), kLocation);
    EXPECT_NEAR(node.U[2], -original.U[2], kLocation);
    for (const auto& e : g.edges) EXPECT_TRUE(e.from != static_cast<int>(k) && e.to != static_cast<int>(k));
  }
  EXPECT_EQ(originals, 2);
  for (const auto& b : g.branches) {
    for (const Eigen::VectorXd& U : b.samples(0.05)) EXPECT_NEAR(U[2], 1.0, kTolerance);
  }
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

// Two unit circles around (±3, 0): one start on the right one, and samples of the box projected onto the
// curves by Gauss-Newton, which find the left one too. Each circle is one closed branch, found once.
TEST_P(KnownGraph, DisconnectedComponentFromOneStartAndSamples) {
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 3.0) * (U[0] - 3.0) + U[1] * U[1] - 1.0;
    const auto b = (U[0] + 3.0) * (U[0] + 3.0) + U[1] * U[1] - 1.0;
    R[0] = a * b;
  });
  const frontier::Box box{Eigen::Vector2d(-5, -2), Eigen::Vector2d(5, 2)};
  std::vector<Seed> seeds = {Seed{Eigen::Vector2d(4, 0), Eigen::Vector2d(0, 1)}};
  const std::vector<Seed> sampled = frontier::seeds_from_samples(r, box, 16, 7);
  EXPECT_GE(sampled.size(), 2u);
  seeds.insert(seeds.end(), sampled.begin(), sampled.end());
  const BranchGraph g = explore(r, seeds, options());
  for (const std::string& n : g.notes) ADD_FAILURE() << n;
  ASSERT_EQ(g.branches.size(), 2u);
  EXPECT_TRUE(g.nodes.empty());
  for (const auto& b : g.branches) {
    EXPECT_EQ(b.end, frontier::BranchEnd::kClosed) << b.message;
    EXPECT_NEAR(b.length(), 2 * M_PI, kLength);
  }
  EXPECT_LT(g.branches[0].at(0)[0] * g.branches[1].at(0)[0], 0);  // one on each side
  EXPECT_LE(worst_residual(r, g), kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Orders, HighOrder, ::testing::Combine(::testing::Values(20, 30), ::testing::Bool()),
                         name_of);
INSTANTIATE_TEST_SUITE_P(Orders, KnownGraph,
                         ::testing::Combine(::testing::Values(10, 20, 30), ::testing::Bool()), name_of);

}  // namespace
