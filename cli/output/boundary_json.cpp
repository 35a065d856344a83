// The JSON document and the CSV table of a workspace boundary.
#include "output/boundary_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <utility>

#include "version.hpp"

namespace frontier::output {

namespace {

using nlohmann::json;

// The numbers are most of the document: each array is built at its size, not grown number by number.
json vector_json(const Eigen::VectorXd& x) {
  json::array_t a;
  a.reserve(static_cast<std::size_t>(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) a.emplace_back(x[i]);
  return json(std::move(a));
}

// Samples of a branch between two arclengths, at most `spacing` apart, both ends included; a range with
// s_end < s_begin wraps through the start of a closed branch.
std::vector<std::pair<double, Eigen::VectorXd>> samples_between(const Branch& b, double s_begin, double s_end,
                                                                double spacing) {
  std::vector<std::pair<double, Eigen::VectorXd>> out;
  if (b.patches.empty()) return out;  // a start that went nowhere
  auto run = [&](double lo, double hi) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && hi >= lo)) return;
    lo = std::clamp(lo, 0.0, b.length());
    hi = std::clamp(hi, lo, b.length());
    const int n = static_cast<int>(std::clamp(std::ceil((hi - lo) / spacing), 1.0, 1e6));
    std::vector<double> s(n + 1);
    for (int i = 0; i <= n; ++i) s[i] = lo + (hi - lo) * i / n;
    std::vector<Eigen::VectorXd> U = b.at_each(s);
    for (int i = 0; i <= n; ++i) out.emplace_back(s[i], std::move(U[i]));
  };
  // On a closed branch a piece from a point back to itself (a curve cut at one point only) is all of it.
  if (s_end > s_begin || (s_end == s_begin && b.end != BranchEnd::kClosed)) {
    run(s_begin, s_end);
  } else {
    run(s_begin, b.length());
    run(0.0, s_end);
  }
  return out;
}

const char* patch_kind(Patch::Kind kind) {
  switch (kind) {
    case Patch::Kind::kSeries:
      return "series";
    case Patch::Kind::kStep:
      return "step";
    case Patch::Kind::kBridge:
      return "bridge";
  }
  return "?";
}

// The mechanism as the document describes it: its joints, unknowns and equations.
json mechanism_json(const MechanismModel& mechanism, const WorkspaceBoundary& boundary) {
  const MechanismSpec& spec = mechanism.spec();
  json joints = json::array();
  for (const Joint& j : spec.joints) {
    joints.push_back(
        {{"name", j.name}, {"limited", j.limited}, {"lower", j.lower}, {"upper", j.upper}, {"unit", j.unit}});
  }
  return {{"name", mechanism.name()},
          {"description", spec.description},
          {"source", mechanism.source()},
          {"outputs", spec.outputs},
          {"output_unit", spec.output_unit},
          {"joints", joints},
          {"unknowns", mechanism.unknown_names()},
          {"equations", mechanism.equation_names(boundary.kind)}};
}

json slice_json(const SlicePlane& p) {
  return {{"family", p.family},
          {"level", p.level},
          {"label", p.label()},
          {"origin", vector_json(p.origin)},
          {"e1", vector_json(p.e1)},
          {"e2", vector_json(p.e2)},
          {"axes", {p.axes[0], p.axes[1]}}};
}

// Points: the graph's nodes, then one end point per branch end that is no node; and for each branch the ids
// of the points on it.
json points_json(const BranchGraph& graph, std::vector<std::vector<int>>& branch_points) {
  json points = json::array();
  for (std::size_t k = 0; k < graph.nodes.size(); ++k) {
    const GraphNode& n = graph.nodes[k];
    json p = {{"id", k},
              {"type", to_string(n.type)},
              {"corank", n.corank},
              {"U", vector_json(n.U)},
              {"branches_through", n.tangents.size() / 2}};
    if (n.mirror_of >= 0) p["mirror_of"] = n.mirror_of;
    if (n.perturbation_used) p["perturbation_used"] = true;
    points.push_back(p);
  }
  branch_points.assign(graph.branches.size(), {});
  for (const GraphEdge& e : graph.edges) {
    auto& list = branch_points[static_cast<std::size_t>(e.branch)];
    for (int id : {e.from, e.to}) {
      if (id >= 0 && std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
    }
  }
  for (std::size_t i = 0; i < graph.branches.size(); ++i) {
    const Branch& b = graph.branches[i];
    if (b.end == BranchEnd::kClosed || b.patches.empty()) continue;
    const int id = static_cast<int>(points.size());
    points.push_back({{"id", id},
                      {"type", "end"},
                      {"reason", to_string(b.end)},
                      {"U", vector_json(b.patches.back().end())}});
    branch_points[i].push_back(id);
  }
  return points;
}

json patch_json(const Patch& p) {
  json::array_t columns;
  columns.reserve(static_cast<std::size_t>(p.coefficients.cols()));
  for (Eigen::Index k = 0; k < p.coefficients.cols(); ++k)
    columns.push_back(vector_json(p.coefficients.col(k)));
  // (An initializer list copies what it holds: the big arrays are moved in after it.)
  json patch = {{"kind", patch_kind(p.kind)}, {"a_max", p.a_max}};
  patch["coefficients"] = json(std::move(columns));
  // A Padé patch is the rational function, not its Taylor polynomial, on [0, a_max]: both parts are written,
  // or a reader would rebuild a curve that leaves the tolerance inside the range.
  if (p.rational()) {
    json numerator = json::array();
    for (Eigen::Index k = 0; k < p.numerator.cols(); ++k)
      numerator.push_back(vector_json(p.numerator.col(k)));
    patch["pade"] = {{"numerator", numerator}, {"denominator", vector_json(p.denominator)}};
  }
  return patch;
}

// One piece of a branch between two arclengths: its kind and samples (and their plane coordinates).
json piece_json(const WorkspaceBoundary& boundary, const Branch& b, const char* kind, double s0, double s1) {
  json samples = json::array(), plane = json::array();
  for (const auto& [s, U] : samples_between(b, s0, s1, kSampleSpacing * boundary.scale)) {
    samples.push_back(vector_json(U));
    if (boundary.slice) plane.push_back(vector_json(boundary.plane_point(U)));
  }
  json piece = {{"kind", kind}, {"s_begin", s0}, {"s_end", s1}};
  piece["samples"] = std::move(samples);
  if (boundary.slice) piece["plane"] = std::move(plane);
  return piece;
}

// The pieces of branch i as the planar analysis classified them, or one piece of unknown kind: for a branch
// with no plane image (only ξ moves), or an unclassified one.
json pieces_json(const WorkspaceBoundary& boundary, std::size_t i) {
  const Branch& b = boundary.graph.branches[i];
  json pieces = json::array();
  // A branch that went nowhere (no patches) has no curve in the analysis (compute_boundary skips it).
  if (boundary.planar && !b.patches.empty() && b.length() > 0) {
    const std::function<double(double)> arclength = planar_curve(b, static_cast<int>(i)).arclength;
    for (const PlanarPiece& piece : boundary.planar->pieces) {
      if (boundary.planar_curves[static_cast<std::size_t>(piece.curve)] != static_cast<int>(i) ||
          piece.duplicate_of >= 0) {
        continue;
      }
      pieces.push_back(
          piece_json(boundary, b, to_string(piece.kind), arclength(piece.s_begin), arclength(piece.s_end)));
    }
  }
  if (pieces.empty()) {
    const char* kind = boundary.planar                           ? "point"
                       : boundary.kind == Singularity::kParallel ? "parallel"
                                                                 : "unclassified";
    pieces.push_back(piece_json(boundary, b, kind, 0.0, b.length()));
  }
  return pieces;
}

json branch_json(const WorkspaceBoundary& boundary, std::size_t i, const std::vector<int>& points) {
  const Branch& b = boundary.graph.branches[i];
  json::array_t patches;
  patches.reserve(b.patches.size());
  for (const Patch& p : b.patches) patches.push_back(patch_json(p));
  json branch = {{"id", i},
                 {"end", to_string(b.end)},
                 {"message", b.message},
                 {"points", points},
                 {"length", b.length()}};
  branch["patches"] = json(std::move(patches));
  branch["pieces"] = pieces_json(boundary, i);
  return branch;
}

// The region: its loops and area, and the area's sensitivities where they were asked for.
json workspace_json(const MechanismSpec& spec, const WorkspaceBoundary& boundary) {
  json loops = json::array();
  for (const RegionLoop& loop : boundary.planar->loops) {
    json outline = json::array();
    for (const Eigen::Vector2d& q : loop.outline) outline.push_back({q.x(), q.y()});
    loops.push_back({{"signed_area", loop.signed_area},
                     {"kind", loop.signed_area > 0 ? "outer" : "hole"},
                     {"outline", outline}});
  }
  json workspace = {{"area", boundary.planar->area}, {"loops", loops}};
  if (!boundary.sensitivities.empty()) {
    json d = json::object();
    for (std::size_t k = 0; k < boundary.sensitivities.size() && k < spec.parameters.size(); ++k)
      d[spec.parameters[k].name] = boundary.sensitivities[k];
    workspace["sensitivities"] = d;
  }
  return workspace;
}

json stats_json(const WorkspaceBoundary& boundary) {
  const BranchGraph& graph = boundary.graph;
  int distinct = 0;
  for (const GraphNode& n : graph.nodes) distinct += n.mirror_of < 0 ? 1 : 0;
  json stats = {{"branches", graph.branches.size()},
                {"points", graph.nodes.size()},
                {"distinct_points", distinct},
                {"patches", boundary.patches},
                {"max_residual", boundary.max_residual},
                {"duplicates_dropped", graph.duplicates_dropped},
                {"witnesses", boundary.witnesses},
                {"witnesses_outside", boundary.witnesses_outside},
                {"seconds_graph", boundary.seconds_graph},
                {"seconds_classification", boundary.seconds_classification}};
  if (!boundary.sensitivities.empty()) stats["seconds_sensitivities"] = boundary.seconds_sensitivities;
  return stats;
}

}  // namespace

json boundary_json(const MechanismModel& mechanism, const WorkspaceBoundary& boundary) {
  const MechanismSpec& spec = mechanism.spec();
  json doc;
  doc["frontier"] = cli::kVersion;
  doc["mechanism"] = mechanism_json(mechanism, boundary);
  doc["system"] = to_string(boundary.kind);
  if (boundary.slice) doc["slice"] = slice_json(*boundary.slice);
  json parameters = json::object();
  for (std::size_t i = 0; i < spec.parameters.size(); ++i)
    parameters[spec.parameters[i].name] = boundary.parameters[i];
  doc["parameters"] = parameters;
  doc["settings"] = {{"order", boundary.anm.order},
                     {"tolerance", boundary.anm.tolerance},
                     {"scale", boundary.scale},
                     {"residual_bound", boundary.residual_bound},
                     {"sample_spacing", kSampleSpacing * boundary.scale}};
  std::vector<std::vector<int>> branch_points;
  doc["points"] = points_json(boundary.graph, branch_points);
  json branches = json::array();
  for (std::size_t i = 0; i < boundary.graph.branches.size(); ++i)
    branches.push_back(branch_json(boundary, i, branch_points[i]));
  doc["branches"] = std::move(branches);
  if (boundary.planar) doc["workspace"] = workspace_json(spec, boundary);
  doc["stats"] = stats_json(boundary);
  doc["notes"] = boundary.notes;
  if (!boundary.failure.empty()) doc["failure"] = boundary.failure;
  return doc;
}

std::string branches_csv(const MechanismModel& mechanism, const WorkspaceBoundary& boundary) {
  std::string out = "branch,s";
  for (const std::string& name : mechanism.unknown_names()) out += "," + name;
  out += "\n";
  for (std::size_t i = 0; i < boundary.graph.branches.size(); ++i) {
    const Branch& b = boundary.graph.branches[i];
    for (const auto& [s, U] : samples_between(b, 0.0, b.length(), kSampleSpacing * boundary.scale)) {
      fmt::format_to(std::back_inserter(out), "{},{:.17g}", i, s);
      for (Eigen::Index k = 0; k < U.size(); ++k) fmt::format_to(std::back_inserter(out), ",{:.17g}", U[k]);
      out += "\n";
    }
  }
  return out;
}

}  // namespace frontier::output
