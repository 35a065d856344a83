// The RRR boundary system (generated/rrr.hpp, the paper's arm with l = (4, 2, 1)) explored from its one start
// point at K = 10, 20 and 30: the regression test of two problems seen on it.
//  * At K = 10 the graph once had 0 nodes and 2 branches. Not reproduced on the committed engine (59 nodes,
//    39 branches from this seed) nor now: this test holds it.
//  * K = 30 gives another graph than K = 20 (59 against 60 nodes, other branch counts). The physical graph
//    is the same: the nodes' configurations (u, v) agree at every order. What differs is ξ at the nodes where
//    joints sit at their limits (v_i = ±π/2, where dθ_i/dv_i = 0: the rows of R_v vanish and ξ is free on a
//    circle): a branch crosses that set at a ξ of its own, so which ξ become nodes depends on which of two
//    duplicate branches (v beyond ±π/2 retraces its mirror) is kept, i.e. on the order of exploration, which
//    moves with K (patch ends decide which crossing is met first).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../../generated/rrr.hpp"
#include "frontier/branch_graph.hpp"

namespace {

using frontier::BranchGraph;
using frontier::Residual;

namespace gen = frontier::mechanisms::rrr;

// U = (u, v, ξ): 7 unknowns; R = (RW, R_v^T ξ, |ξ|² - 1): 6 equations.
template <class Scalar>
void boundary_residual(const Scalar* U, Scalar* R) {
  const Scalar vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const Scalar l[3] = {4.0, 2.0, 1.0};
  Scalar rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
  gen::ResidualW_d(U, U + 2, vd, U + 5, rw, rwd, rwtxi, rwtxid, nxi, l, 3);
  R[0] = rw[0], R[1] = rw[1], R[2] = rwtxid[0], R[3] = rwtxid[1], R[4] = rwtxid[2], R[5] = nxi;
}

BranchGraph rrr_graph(int order) {
  const Residual r = Residual::from(7, [](const auto* U, auto* R) { boundary_residual(U, R); });
  frontier::GraphOptions o;
  o.branch.anm.order = order;
  const double v_max = M_PI / 2 + 0.05;  // v beyond ±π/2 only retraces (sin v repeats)
  Eigen::VectorXd lower(7);
  lower << -10, -10, -v_max, -v_max, -v_max, -10, -10;
  o.branch.box = frontier::Box{lower, -lower};
  // Joint angles through sin v, and ξ up to its sign.
  o.identity = [](const Eigen::VectorXd& U) {
    Eigen::VectorXd id(7);
    id << U[0], U[1], std::sin(U[2]), std::sin(U[3]), std::sin(U[4]), U[5] * U[5], U[5] * U[6];
    return id;
  };
  Eigen::VectorXd U0(7);
  U0 << 7, 0, 0, 0, 0, 1, 0;  // the arm stretched along x
  const std::optional<Eigen::VectorXd> t0 = frontier::tangent_at(r.jacobian(U0), Eigen::VectorXd());
  if (!t0) ADD_FAILURE() << "the start point is singular";
  return explore(r, {frontier::Seed{U0, t0.value_or(Eigen::VectorXd::Unit(7, 1))}}, o);
}

// The configurations (u, v) of the nodes, each once (within 1e-8).
std::vector<Eigen::VectorXd> configurations(const BranchGraph& g) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& node : g.nodes) {
    const Eigen::VectorXd uv = node.U.head(5);
    bool known = false;
    for (const Eigen::VectorXd& c : out) known = known || (c - uv).lpNorm<Eigen::Infinity>() <= 1e-8;
    if (!known) out.push_back(uv);
  }
  return out;
}

TEST(RrrGraph, SameConfigurationsAtEveryOrder) {
  const Residual r = Residual::from(7, [](const auto* U, auto* R) { boundary_residual(U, R); });
  std::vector<std::vector<Eigen::VectorXd>> found;
  for (int order : {10, 20, 30}) {
    const BranchGraph g = rrr_graph(order);
    EXPECT_GE(g.nodes.size(), 59u) << "K = " << order;
    EXPECT_GE(g.branches.size(), 39u) << "K = " << order;
    for (const auto& node : g.nodes) EXPECT_LE(r(node.U).lpNorm<Eigen::Infinity>(), 1e-10);
    found.push_back(configurations(g));
    EXPECT_EQ(found.back().size(), 22u) << "K = " << order;
  }
  for (std::size_t k = 1; k < found.size(); ++k) {
    for (const Eigen::VectorXd& c : found[k]) {
      bool matched = false;
      for (const Eigen::VectorXd& d : found[0])
        matched = matched || (c - d).lpNorm<Eigen::Infinity>() <= 1e-8;
      EXPECT_TRUE(matched) << "a node configuration at one order only: " << c.transpose();
    }
  }
}

}  // namespace
