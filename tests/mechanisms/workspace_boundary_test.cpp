// Workspace boundaries end to end, checked against what does not depend on the continuation: a dense
// sampling of the joint space, rasterised, and closed-form areas.
#include "frontier/workspace_boundary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "area_oracles.hpp"
#include "frontier/inverse_kinematics.hpp"
#include "output/boundary_json.hpp"
#include "output/boundary_svg.hpp"

namespace {

using frontier::WorkspaceBoundary;

const WorkspaceBoundary& rrr() {
  static const WorkspaceBoundary b = frontier::compute_boundary(frontier::find_mechanism("rrr"), {});
  return b;
}

TEST(WorkspaceBoundary, RrrEverySampleSatisfiesTheBoundarySystem) {
  const WorkspaceBoundary& b = rrr();
  const auto& m = frontier::find_mechanism("rrr");
  const frontier::Residual R = m.boundary(b.parameters);
  const double bound = b.anm.tolerance * b.scale;
  double worst = 0;
  for (const auto& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(0.01 * b.scale)) {
      worst = std::max(worst, R(U).lpNorm<Eigen::Infinity>());
    }
  }
  EXPECT_LE(worst, bound);
  EXPECT_LE(worst, b.max_residual);  // the summary figure covers the patches more densely
  EXPECT_TRUE(b.failure.empty()) << b.failure;
}

// With every joint at a limit (v_i = ±π/2, where dθ_i/dv_i = 0) R_v vanishes, and every unit ξ solves the
// boundary system at that configuration: a circle of ξ, met by the branches that reach the configuration.
// Each such circle is a curve of the graph, traced whole (up to the sign of ξ) through its nodes, as
// AUTO-07p traces it (bench/peers): every point of it lies within the sample spacing of a branch.
TEST(WorkspaceBoundary, RrrCirclesOfXiAtTheJointLimitsAreTracedWhole) {
  const WorkspaceBoundary& b = rrr();
  const double spacing = 0.005 * b.scale;
  std::vector<Eigen::VectorXd> samples;
  for (const auto& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(spacing)) samples.push_back(U);
  }
  const double l[3] = {4.0, 2.0, 1.0};
  for (int signs = 0; signs < 8; ++signs) {
    Eigen::VectorXd U(7);
    double theta = 0.0;
    U[0] = U[1] = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double v = (signs >> i & 1) ? M_PI / 2 : -M_PI / 2;
      U[2 + i] = v;
      theta += M_PI / 3 * std::sin(v);
      U[0] += l[i] * std::cos(theta);
      U[1] += l[i] * std::sin(theta);
    }
    double worst = 0.0;
    for (int k = 0; k < 64; ++k) {
      const double phi = M_PI * k / 64;  // half the circle: ξ and -ξ are the same point
      U[5] = std::cos(phi);
      U[6] = std::sin(phi);
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigen::VectorXd& S : samples) {
        nearest = std::min(nearest, (S - U).norm());
        Eigen::VectorXd mirrored = S;
        mirrored.tail(2) *= -1.0;
        nearest = std::min(nearest, (mirrored - U).norm());
      }
      worst = std::max(worst, nearest);
    }
    EXPECT_LE(worst, spacing) << "joints at v = " << U.segment(2, 3).transpose();
  }
}

// Every configuration of the joint space, sampled on a grid and rasterised: the pixels on the edge of the
// reachable set are where the boundary is. Each must lie within two pixels of a traced curve: no part of the
// boundary is missing, elbow up or elbow down, without any hand-given seed.
TEST(WorkspaceBoundary, RrrGraphCoversTheEdgeOfTheSampledJointSpace) {
  const WorkspaceBoundary& b = rrr();
  constexpr int kGrid = 160, kPixels = 220;
  const double lo = -8, hi = 8, px = (hi - lo) / kPixels;
  std::vector<char> hit(kPixels * kPixels, 0);
  const double a = M_PI / 3;
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      for (int k = 0; k <= kGrid; ++k) {
        const double t1 = -a + 2 * a * i / kGrid, t2 = t1 - a + 2 * a * j / kGrid,
                     t3 = t2 - a + 2 * a * k / kGrid;
        const double x = 4 * std::cos(t1) + 2 * std::cos(t2) + std::cos(t3);
        const double y = 4 * std::sin(t1) + 2 * std::sin(t2) + std::sin(t3);
        hit[static_cast<std::size_t>(static_cast<int>((y - lo) / px) * kPixels +
                                     static_cast<int>((x - lo) / px))] = 1;
      }
    }
  }
  std::vector<Eigen::Vector2d> traced;
  for (const auto& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(0.2 * px)) traced.emplace_back(U[0], U[1]);
  }
  // The edge: reached pixels with an unreached neighbour.
  std::vector<Eigen::Vector2d> edge_centres;
  for (int r = 1; r + 1 < kPixels; ++r) {
    for (int c = 1; c + 1 < kPixels; ++c) {
      if (!hit[static_cast<std::size_t>(r * kPixels + c)]) continue;
      bool on_edge = false;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc)
          on_edge = on_edge || !hit[static_cast<std::size_t>((r + dr) * kPixels + c + dc)];
      }
      if (on_edge) edge_centres.emplace_back(lo + (c + 0.5) * px, lo + (r + 0.5) * px);
    }
  }
  int missed = 0;
  for (const Eigen::Vector2d& centre : edge_centres) {
    double best = 1e9;
    for (const Eigen::Vector2d& q : traced) best = std::min(best, (q - centre).norm());
    if (best > 2 * px) ++missed;
  }
  EXPECT_GT(edge_centres.size(), 200u);
  EXPECT_EQ(missed, 0) << "of " << edge_centres.size() << " edge pixels";

  // Conversely, every sample of the outer boundary lies on the sampled edge, within two pixels of an edge
  // pixel: nothing inside the sampled region, or outside it, is called the outer boundary.
  ASSERT_TRUE(b.planar.has_value());
  int outer_samples = 0, off_edge = 0;
  for (const frontier::PlanarPiece& piece : b.planar->pieces) {
    if (piece.kind != frontier::PieceKind::kOuter || piece.duplicate_of >= 0) continue;
    const int id = b.planar_curves[static_cast<std::size_t>(piece.curve)];
    const frontier::PlanarCurve curve =
        frontier::planar_curve(b.graph.branches[static_cast<std::size_t>(id)], id).curve;
    // s_end < s_begin: the piece runs through the start of a closed curve.
    const double span = piece.s_end >= piece.s_begin ? piece.s_end - piece.s_begin
                                                     : piece.s_end + curve.length - piece.s_begin;
    for (int k = 0; k <= 20; ++k) {
      double t = piece.s_begin + span * k / 20;
      if (t > curve.length) t -= curve.length;
      const Eigen::Vector2d q = curve.point(t);
      double best = 1e9;
      for (const Eigen::Vector2d& e : edge_centres) best = std::min(best, (e - q).norm());
      ++outer_samples;
      if (best > 2 * px) ++off_edge;
    }
  }
  EXPECT_GT(outer_samples, 100);
  EXPECT_EQ(off_edge, 0) << "of " << outer_samples << " outer-boundary samples";
}

// The area against a Monte-Carlo estimate that uses only inverse kinematics: uniform points in a box around
// the workspace, each reachable or not; the estimate's standard error is A sqrt(p (1 - p) / N).
TEST(WorkspaceBoundary, RrrAreaAgreesWithMonteCarlo) {
  const WorkspaceBoundary& b = rrr();
  ASSERT_TRUE(b.planar.has_value());
  const auto& m = frontier::find_mechanism("rrr");
  const frontier::InverseKinematics ik(m.loop(b.parameters), 2, 3, 2);
  constexpr int kPoints = 1500;
  constexpr double kHalf = 7.5;  // the arm reaches 7 at most
  std::uint64_t state = 12345;
  auto uniform = [&state] {  // splitmix64: the same points everywhere
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  int inside = 0;
  for (int i = 0; i < kPoints; ++i) {
    const Eigen::Vector2d u(kHalf * (2 * uniform() - 1), kHalf * (2 * uniform() - 1));
    inside += ik.reachable(Eigen::VectorXd(u)) ? 1 : 0;
  }
  const double box = 4 * kHalf * kHalf, p = static_cast<double>(inside) / kPoints;
  const double estimate = box * p, error = box * std::sqrt(p * (1 - p) / kPoints);
  EXPECT_NEAR(b.planar->area, estimate, 3 * error) << "Monte-Carlo " << estimate << " ± " << error;
}

// The 2R arm with both joints limited: an annular sector with two more arcs, whose area is known in closed
// form, (b1 - a1) l1 l2 (cos a2 - cos b2) = π · 0.6 · √3; the area is integrated on the patches themselves.
TEST(WorkspaceBoundary, RrAreaIsTheClosedForm) {
  const WorkspaceBoundary b = frontier::compute_boundary(frontier::find_mechanism("rr"), {});
  ASSERT_TRUE(b.planar.has_value());
  EXPECT_NEAR(b.planar->area, M_PI * 0.6 * std::sqrt(3.0), 1e-6);
  // Every piece of the outer boundary lies on one of the analytic curves: a circle about the origin
  // (q2 at a limit, |u| = |l1 + l2 e^{i q2}|) or about the elbow at a q1 limit (radius l2).
  for (const frontier::PlanarPiece& piece : b.planar->pieces) {
    if (piece.kind != frontier::PieceKind::kOuter || piece.duplicate_of >= 0) continue;
    const int id = b.planar_curves[static_cast<std::size_t>(piece.curve)];
    const frontier::Branch& branch = b.graph.branches[static_cast<std::size_t>(id)];
    const Eigen::Vector2d u =
        frontier::planar_curve(branch, id).curve.point(0.5 * (piece.s_begin + piece.s_end));
    const double r = u.norm();
    const double inner = std::sqrt(1 + 0.36 + 2 * 0.6 * std::cos(5 * M_PI / 6));
    const double outer = std::sqrt(1 + 0.36 + 2 * 0.6 * std::cos(M_PI / 6));
    const double to_elbow = std::min((u - Eigen::Vector2d(0, 1)).norm(), (u - Eigen::Vector2d(0, -1)).norm());
    const double off = std::min({std::fabs(r - inner), std::fabs(r - outer), std::fabs(to_elbow - 0.6)});
    EXPECT_LE(off, 1e-9) << "piece of branch " << id << " at (" << u.x() << ", " << u.y() << ")";
  }
}

TEST(WorkspaceBoundary, JsonDocumentHoldsPointsBranchesAndPieces) {
  const WorkspaceBoundary& b = rrr();
  const auto& m = frontier::find_mechanism("rrr");
  const nlohmann::json doc = frontier::output::boundary_json(m, b);
  EXPECT_EQ(doc["mechanism"]["name"], "rrr");
  EXPECT_EQ(doc["parameters"]["l1"], 4.0);
  EXPECT_EQ(doc["branches"].size(), b.graph.branches.size());
  EXPECT_GE(doc["points"].size(), b.graph.nodes.size());
  for (const auto& branch : doc["branches"]) {
    ASSERT_FALSE(branch["pieces"].empty());
    for (const auto& piece : branch["pieces"]) {
      const auto& samples = piece["samples"];
      for (std::size_t i = 1; i < samples.size(); ++i) {
        Eigen::VectorXd p(7), q(7);
        for (int k = 0; k < 7; ++k)
          p[k] = samples[i - 1][static_cast<std::size_t>(k)], q[k] = samples[i][static_cast<std::size_t>(k)];
        // Chords are no longer than arcs: the spacing promise in arclength bounds them.
        EXPECT_LE((p - q).norm(), 0.01 * b.scale * (1 + 1e-9));
      }
    }
  }
  const std::string svg = frontier::output::boundary_svg(doc);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

// A reader rebuilds every patch from the document alone: the Taylor polynomial Σ a^k U_k of a series
// patch, and U_0 + N(a) / Q(a) of a Padé patch (a branch of one is added to the RRR graph here; the
// polynomial of such a patch leaves the tolerance inside its range).
TEST(WorkspaceBoundary, JsonPatchesRebuildTheCurvesTheyDescribe) {
  WorkspaceBoundary b = rrr();
  const auto& m = frontier::find_mechanism("rrr");
  const frontier::Residual R = m.boundary(b.parameters);
  frontier::AnmOptions pade = b.anm;
  pade.pade = true;
  const frontier::Patch& first = b.graph.branches.front().patches.front();
  const frontier::Patch rational = frontier::compute_patch(R, first.start(), first.tangent(), pade);
  ASSERT_TRUE(rational.rational()) << "the Padé form should extend this patch";
  frontier::Branch added;
  added.append(rational);
  added.end = frontier::BranchEnd::kPatchLimit;
  b.graph.branches.push_back(added);
  const nlohmann::json doc = frontier::output::boundary_json(m, b);
  ASSERT_EQ(doc["branches"].size(), b.graph.branches.size());
  auto column = [](const nlohmann::json& c) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
    for (std::size_t i = 0; i < c.size(); ++i) v[static_cast<Eigen::Index>(i)] = c[i].get<double>();
    return v;
  };
  int rebuilt_pade = 0;
  for (std::size_t i = 0; i < b.graph.branches.size(); ++i) {
    const auto& patches = doc["branches"][i]["patches"];
    ASSERT_EQ(patches.size(), b.graph.branches[i].patches.size());
    for (std::size_t j = 0; j < patches.size(); ++j) {
      const frontier::Patch& p = b.graph.branches[i].patches[j];
      const double a = 0.75 * patches[j]["a_max"].get<double>();
      auto polynomial = [&](const nlohmann::json& columns) {
        Eigen::VectorXd sum = Eigen::VectorXd::Zero(column(columns[0]).size());
        for (std::size_t k = columns.size(); k-- > 0;) sum = sum * a + column(columns[k]);
        return sum;
      };
      Eigen::VectorXd U;
      if (patches[j].contains("pade")) {
        const Eigen::VectorXd q = column(patches[j]["pade"]["denominator"]);
        double Q = 0;
        for (Eigen::Index k = q.size(); k-- > 0;) Q = Q * a + q[k];
        U = column(patches[j]["coefficients"][0]) + polynomial(patches[j]["pade"]["numerator"]) / Q;
        ++rebuilt_pade;
      } else {
        U = polynomial(patches[j]["coefficients"]);
      }
      EXPECT_LE((U - p.at(a)).norm(), 1e-12 * (1 + p.at(a).norm())) << "branch " << i << " patch " << j;
    }
  }
  EXPECT_EQ(rebuilt_pade, 1);
}

// What a reader of boundary.json finds at the worst point of everything written: every patch rebuilt from
// its coefficients (or its Padé form) at dense parameters of [0, a_max], every sample of every piece and
// every point, each put into the boundary system. It must never exceed the document's own residual_bound.
struct WrittenResidual {
  double worst = 0;
  std::string where;
};

Eigen::VectorXd json_vector(const nlohmann::json& c) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
  for (std::size_t i = 0; i < c.size(); ++i) v[static_cast<Eigen::Index>(i)] = c[i].get<double>();
  return v;
}

Eigen::VectorXd rebuilt_patch_point(const nlohmann::json& patch, double a) {
  auto polynomial = [a](const nlohmann::json& columns) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(json_vector(columns[0]).size());
    for (std::size_t k = columns.size(); k-- > 0;) sum = sum * a + json_vector(columns[k]);
    return sum;
  };
  if (!patch.contains("pade")) return polynomial(patch["coefficients"]);
  const Eigen::VectorXd q = json_vector(patch["pade"]["denominator"]);
  double Q = 0;
  for (Eigen::Index k = q.size(); k-- > 0;) Q = Q * a + q[k];
  return json_vector(patch["coefficients"][0]) + polynomial(patch["pade"]["numerator"]) / Q;
}

WrittenResidual written_residual(const nlohmann::json& doc, const frontier::Residual& R) {
  WrittenResidual out;
  auto check = [&](const Eigen::VectorXd& U, const std::string& where) {
    const double r = R(U).lpNorm<Eigen::Infinity>();
    if (r > out.worst) out.worst = r, out.where = where;
  };
  constexpr int kDense = 96;
  for (const auto& branch : doc["branches"]) {
    const std::string id = "branch " + std::to_string(branch["id"].get<int>());
    for (std::size_t j = 0; j < branch["patches"].size(); ++j) {
      const auto& patch = branch["patches"][j];
      for (int k = 0; k <= kDense; ++k) {
        check(rebuilt_patch_point(patch, patch["a_max"].get<double>() * k / kDense),
              id + " patch " + std::to_string(j) + " (" + patch["kind"].get<std::string>() + ")");
      }
    }
    for (const auto& piece : branch["pieces"]) {
      for (const auto& sample : piece["samples"]) check(json_vector(sample), id + " piece sample");
    }
  }
  for (const auto& point : doc["points"]) {
    check(json_vector(point["U"]), "point " + std::to_string(point["id"].get<int>()));
  }
  return out;
}

void expect_written_within_bound(const frontier::MechanismModel& m, const WorkspaceBoundary& b) {
  std::vector<frontier::MechanismModel::Slice> slices;
  if (b.slice) slices.push_back(b.slice->equation());
  const frontier::Residual R = m.boundary(b.parameters, slices, b.kind);
  const nlohmann::json doc = frontier::output::boundary_json(m, b);
  const double bound = doc["settings"]["residual_bound"].get<double>();
  const WrittenResidual written = written_residual(doc, R);
  EXPECT_LE(written.worst, bound) << m.name() << ": worst at " << written.where;
  // The summary's figure is the same evaluation over the same points, up to the density of the patches.
  EXPECT_GE(doc["stats"]["max_residual"].get<double>(), 0.5 * written.worst) << m.name();
  EXPECT_LE(doc["stats"]["max_residual"].get<double>(), bound) << m.name();
}

TEST(WorkspaceBoundary, EverythingWrittenSatisfiesTheBoundarySystemWithinItsBound) {
  expect_written_within_bound(frontier::find_mechanism("rrr"), rrr());
  for (const char* name : {"rr", "fivebar"}) {
    const auto& m = frontier::find_mechanism(name);
    expect_written_within_bound(m, frontier::compute_boundary(m, {}));
  }
}

TEST(WorkspaceBoundary, EverythingWrittenOfASliceSatisfiesItsSystemWithinItsBound) {
  const auto& m = frontier::find_mechanism("orthoglide");
  for (double z : {0.4, 0.8}) {
    frontier::BoundaryRequest request;
    request.slice = frontier::z_slice(z);
    expect_written_within_bound(m, frontier::compute_boundary(m, request));
  }
  frontier::BoundaryRequest request;
  request.slice = frontier::phi_slice(M_PI / 6);
  expect_written_within_bound(m, frontier::compute_boundary(m, request));
}

// Other link lengths through the parameters, where the declared start (7, 0, ...) solves nothing: starts
// are found as if none were declared (and a note says so), and the area is that of an exact polar
// integral of the reachable set (area_oracles.hpp), to the accuracy of the area quadrature on the patches.
// Every face of the arrangement is classified as a whole: no face has sides that disagree (at l = (4, 2.5,
// 1) the cuts next to a bifurcation point, a few join tolerances apart, once let the outside leak into the
// workspace, and every side on it was searched by inverse kinematics).
TEST(WorkspaceBoundary, RrrAtOtherLinkLengthsHasTheAreaOfItsExactIntegral) {
  const auto& m = frontier::find_mechanism("rrr");
  const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-M_PI / 3), upper = -lower;
  for (const Eigen::Vector3d& l :
       {Eigen::Vector3d(3, 2, 1), Eigen::Vector3d(5, 2.5, 1.5), Eigen::Vector3d(4.5, 2.2, 1.2),
        Eigen::Vector3d(5, 2, 1), Eigen::Vector3d(4, 2.5, 1)}) {
    SCOPED_TRACE(::testing::Message() << "l = " << l.transpose());
    frontier::BoundaryRequest request;
    request.parameters = {{"l1", l[0]}, {"l2", l[1]}, {"l3", l[2]}};
    const WorkspaceBoundary b = frontier::compute_boundary(m, request);
    EXPECT_TRUE(b.failure.empty()) << b.failure;
    ASSERT_TRUE(b.planar.has_value());
    const double exact = frontier::testing::rrr_workspace_area(l, lower, upper);
    EXPECT_NEAR(b.planar->area, exact, 1e-9 * exact);
    EXPECT_LE(b.max_residual, b.residual_bound);
    bool noted = false;
    for (const std::string& n : b.notes) {
      noted = noted || n.rfind("the declared start point does not solve", 0) == 0;
      EXPECT_EQ(n.find("disagree on reachability"), std::string::npos) << n;
    }
    EXPECT_EQ(noted, l != Eigen::Vector3d(4, 2, 1));
  }
}

// A platform with more legs than outputs (three loop equations, two outputs) and no declared start: the
// starts come from the loop equations in (u, v) together, and the workspace, the intersection of the
// legs' annuli about A_i - b_i, has the area of the annuli's exact boundary integral.
TEST(WorkspaceBoundary, ThreeRprWithoutAStartHasTheAreaOfItsAnnuli) {
  const auto& m = frontier::find_mechanism("rpr3");
  ASSERT_TRUE(m.spec().start.empty());
  const WorkspaceBoundary b = frontier::compute_boundary(m, {});
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  ASSERT_TRUE(b.planar.has_value());
  using frontier::testing::Annulus;
  const std::vector<Annulus> legs = {Annulus{{0.5, 0.3}, 1.0, 4.0}, Annulus{{3.5, 0.3}, 1.2, 4.2},
                                     Annulus{{1.5, 2.9}, 0.8, 3.8}};
  const double exact = frontier::testing::annuli_intersection_area(legs);
  // The curves are off the circles by at most the residual bound over |grad RW_i| = 2 rho_i >= 1.6, and
  // the area by that much times the perimeter.
  const double perimeter = frontier::testing::annuli_intersection_perimeter(legs);
  EXPECT_NEAR(b.planar->area, exact, b.residual_bound / 1.6 * perimeter);
  EXPECT_NEAR(b.planar->area, exact, 1e-9 * exact);
  expect_written_within_bound(m, b);
}

// The Gough-Stewart platform of mechanisms/stewart.cpp at height z: leg i closes in the annulus about
// A_i - b_i between sqrt(ρmin² - z²) and sqrt(ρmax² - z²), from the geometry written out again here.
std::vector<frontier::testing::Annulus> stewart_legs_at(double z) {
  const double base[6] = {-12, 12, 108, 132, 228, 252}, platform[6] = {-48, 48, 72, 168, 192, 288};
  std::vector<frontier::testing::Annulus> legs;
  for (int i = 0; i < 6; ++i) {
    const double a = base[i] * M_PI / 180, b = platform[i] * M_PI / 180;
    const Eigen::Vector2d centre(2 * std::cos(a) - std::cos(b), 2 * std::sin(a) - std::sin(b));
    legs.push_back({centre, std::sqrt(std::max(0.0, 4 - z * z)), std::sqrt(9 - z * z)});
  }
  return legs;
}

// The smallest radius of a circle bounding the annuli (a disc's inner radius 0 bounds nothing).
double smallest_circle(const std::vector<frontier::testing::Annulus>& annuli) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& a : annuli) r = std::min({r, a.outer, a.inner > 0 ? a.inner : r});
  return r;
}

// Six loop equations for three outputs and no declared start: the samples of the joint space are projected
// onto the loop equations in (u, v), from outputs at the platform's plane of symmetry z = 0 first. Each
// slice has the area of its six annuli, thin ones near the bottom of the workspace included (areas 0.003 to
// 0.04, curved hexagons 0.1 across whose corners are points where two legs are at a limit), and the other
// half of the workspace below the base (z < 0); a slice between the halves is empty. The curves are off
// the circles by at most the residual bound over |grad RW_i| = 2 r_i, and the area by that times the
// perimeter.
TEST(WorkspaceBoundary, GoughStewartSlicesHaveTheAreaOfTheirSixAnnuli) {
  const auto& m = frontier::find_mechanism("stewart");
  ASSERT_TRUE(m.spec().start.empty());
  // -1.52: every seed projected from the joint samples has a leg pushed periods past its limit (outside the
  // joints' box); the witnesses sampled on the slice give the rays a centre. 1.54: a seed's reverse branch
  // reaches a corner (two legs at a limit) from a point within the identity distance of it, then retraces
  // kept branches; its stretch up to the corner is kept, or the loop would not close. 1.76349378: a seed
  // 8.8e-4 short of a corner, where a kept branch ends too; the stretch between them is kept because no
  // kept branch covers it, though one meets the corner.
  for (double z : {-2.3, -1.52, 1.54, 1.56, 1.58, 1.76349378, 1.8, 2.0, 2.5}) {
    SCOPED_TRACE(::testing::Message() << "z = " << z);
    frontier::BoundaryRequest request;
    request.slice = frontier::z_slice(z);
    const WorkspaceBoundary b = frontier::compute_boundary(m, request);
    EXPECT_TRUE(b.failure.empty()) << b.failure;
    ASSERT_TRUE(b.planar.has_value());
    const std::vector<frontier::testing::Annulus> legs = stewart_legs_at(z);
    const double exact = frontier::testing::annuli_intersection_area(legs);
    ASSERT_GT(exact, 0.003);
    const double perimeter = frontier::testing::annuli_intersection_perimeter(legs);
    EXPECT_NEAR(b.planar->area, exact, b.residual_bound / (2 * smallest_circle(legs)) * perimeter);
    EXPECT_LE(b.max_residual, b.residual_bound);
  }
  frontier::BoundaryRequest between;
  between.slice = frontier::z_slice(0.5);
  ASSERT_EQ(frontier::testing::annuli_intersection_area(stewart_legs_at(0.5)), 0.0);
  const WorkspaceBoundary empty = frontier::compute_boundary(m, between);
  EXPECT_TRUE(empty.failure.empty()) << empty.failure;
  EXPECT_TRUE(empty.graph.branches.empty());
}

// Whether the Delta robot of mechanisms/delta.cpp reaches P = (x, y, z), from its geometry written out again
// (base radius 1, platform radius 0.3, arms 1 and 2, arm angles in [-π/6, π/2]). Arm i closes when its
// elbow (1 + cos θ) e_i - sin θ ẑ is 2 from P + 0.3 e_i: with ρ and τ that point's coordinates along and
// across e_i, -2 (ρ - 1) cos θ + 2 z sin θ = 4 - 1 - (ρ - 1)² - τ² - z², a sinusoid in θ whose roots are
// tested against the limits.
bool delta_reaches(double x, double y, double z) {
  const double lo = -M_PI / 6, hi = M_PI / 2;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    const double rho = x * std::cos(a) + y * std::sin(a) + 0.3, tau = -x * std::sin(a) + y * std::cos(a);
    const double A = -2 * (rho - 1), B = 2 * z, C = 3 - (rho - 1) * (rho - 1) - tau * tau - z * z;
    const double M = std::hypot(A, B);
    if (!(M > 0) || std::fabs(C) > M) return false;
    bool within = false;
    for (const double sign : {-1.0, 1.0}) {
      const double theta = std::atan2(B, A) + sign * std::acos(C / M);
      const double t = lo + std::fmod(std::fmod(theta - lo, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
      within = within || t <= hi;
    }
    if (!within) return false;
  }
  return true;
}

// The winding number of a region's loops around p (outer loops counter-clockwise, holes clockwise).
int loops_winding(const frontier::PlanarWorkspace& region, const Eigen::Vector2d& p) {
  int winding = 0;
  for (const frontier::RegionLoop& loop : region.loops) {
    const auto& q = loop.outline;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Eigen::Vector2d& a = q[i];
      const Eigen::Vector2d& b = q[(i + 1) % q.size()];
      const double side = (b - a).x() * (p - a).y() - (p - a).x() * (b - a).y();
      if (a.y() <= p.y() && b.y() > p.y() && side > 0) ++winding;
      if (a.y() > p.y() && b.y() <= p.y() && side < 0) --winding;
    }
  }
  return winding;
}

// A Delta robot's slice z = -0.9 is a region of area 0.111 around the axis and three lobes of 0.0015 each
// near the arms' base joints, apart from it. Joint-space samples and rays from inside the middle region
// find only that one; the configurations sampled on the slice reach the lobes, and rays from them seed
// their curves. Every point of a grid that the closed-form test reaches, but for those within two grid
// steps of an unreachable one (where the traced curves and the grid may disagree), lies in the region.
TEST(WorkspaceBoundary, ADeltaSliceHoldsEveryReachablePointOfAGridItsSmallLobesIncluded) {
  const auto& m = frontier::find_mechanism("delta");
  ASSERT_TRUE(m.spec().start.empty());
  frontier::BoundaryRequest request;
  request.slice = frontier::z_slice(-0.9);
  const WorkspaceBoundary b = frontier::compute_boundary(m, request);
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  ASSERT_TRUE(b.planar.has_value());
  EXPECT_EQ(b.planar->loops.size(), 4u);
  EXPECT_EQ(b.witnesses_outside, 0);
  // The grid covers the slice (|x|, |y| < 1.3) at a step of 0.002; the lobes are 0.066 by 0.047.
  constexpr int kGrid = 1300;
  constexpr double kHalf = 1.3;
  const double h = 2 * kHalf / kGrid;
  std::vector<char> reach((kGrid + 1) * (kGrid + 1));
  auto at = [&](int i, int j) -> char& { return reach[static_cast<std::size_t>(i * (kGrid + 1) + j)]; };
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) at(i, j) = delta_reaches(-kHalf + i * h, -kHalf + j * h, -0.9);
  int tested = 0, lobes = 0, outside = 0;
  Eigen::Vector2d example = Eigen::Vector2d::Zero();
  for (int i = 2; i <= kGrid - 2; ++i) {
    for (int j = 2; j <= kGrid - 2; ++j) {
      bool deep = true;
      for (int di = -2; di <= 2; ++di)
        for (int dj = -2; dj <= 2; ++dj) deep = deep && at(i + di, j + dj);
      if (!deep) continue;
      const Eigen::Vector2d p(-kHalf + i * h, -kHalf + j * h);
      ++tested;
      lobes += p.norm() > 1.0 ? 1 : 0;
      if (loops_winding(*b.planar, p) == 0) example = p, ++outside;
    }
  }
  EXPECT_EQ(outside, 0) << "e.g. (" << example.transpose() << ") is reachable and outside the region";
  EXPECT_GT(lobes, 500);  // the lobes hold grid points of their own
  EXPECT_GT(tested, 20000);
}

// The outputs' range, from which the CLI and the surface place their levels, is sampled from the same
// projections: it covers both halves of the platform's workspace.
TEST(WorkspaceBoundary, TheSampledRangeOfAGoughStewartPlatformCoversBothHalvesOfItsWorkspace) {
  const auto& m = frontier::find_mechanism("stewart");
  const frontier::OutputRange range = frontier::sampled_output_range(m, m.parameters({}));
  ASSERT_TRUE(range.lower.allFinite() && range.upper.allFinite());
  EXPECT_LT(range.lower[2], -2.0);
  EXPECT_GT(range.upper[2], 2.0);
  // Reachable heights are below ρmax = 3.
  EXPECT_GT(range.lower[2], -3.0);
  EXPECT_LT(range.upper[2], 3.0);
}

// A slice without a start is never guessed empty: where sampled configurations lie on both sides of its
// plane the plane cuts the workspace, and the slice is reported incomplete (here no seeds were asked for);
// where all lie on one side it is taken as empty, and the note says how far they stayed.
TEST(WorkspaceBoundary, ASliceWithoutAStartIsIncompleteWhereSamplesLieOnBothSidesOfIt) {
  const auto& m = frontier::find_mechanism("orthoglide");
  frontier::BoundaryRequest request;
  request.slice = frontier::z_slice(0.4);
  request.sample_seeds = 0;
  request.ray_seeds = 0;
  const WorkspaceBoundary cut = frontier::compute_boundary(m, request);
  EXPECT_TRUE(cut.graph.branches.empty());
  EXPECT_NE(cut.failure.find("the plane cuts the workspace"), std::string::npos) << cut.failure;

  request = {};
  request.slice = frontier::z_slice(5.0);
  const WorkspaceBoundary beyond = frontier::compute_boundary(m, request);
  EXPECT_TRUE(beyond.failure.empty()) << beyond.failure;
  EXPECT_TRUE(beyond.graph.branches.empty());
  ASSERT_FALSE(beyond.notes.empty());
  EXPECT_NE(beyond.notes.back().find("lie on one side of its plane"), std::string::npos)
      << beyond.notes.back();
}

}  // namespace
