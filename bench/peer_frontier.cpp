// Frontier's side of bench/run-peers: the complete boundary graph of a mechanism, repeated, as one JSON
// object on stdout (median and least wall and CPU time, branches, distinct points, residuals), so that the
// script can set it beside AUTO-07p's summary. The graph only (seeds included): AUTO-07p computes no
// classification either. With --z, the slice z = LEVEL of a spatial workspace (the Orthoglide rows of
// bench/run-peers); with --tolerance, ε in place of the mechanism's own (the run at AUTO-07p's accuracy).
//
//   peer_frontier NAME ORDER REPEAT [--z LEVEL] [--tolerance EPS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "frontier/workspace_boundary.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const auto usage = [] {
    std::fprintf(stderr, "usage: peer_frontier NAME ORDER REPEAT [--z LEVEL] [--tolerance EPS]\n");
    return 2;
  };
  if (argc < 4 || argc % 2 != 0) return usage();
  const frontier::MechanismModel& m = frontier::find_mechanism(argv[1]);
  frontier::BoundaryRequest request;
  request.order = std::stoi(argv[2]);
  request.classify = false;
  std::vector<frontier::MechanismModel::Slice> slices;
  for (int a = 4; a + 1 < argc; a += 2) {
    const std::string option = argv[a];
    if (option == "--z") {
      request.slice = frontier::z_slice(std::stod(argv[a + 1]));
      slices.push_back(request.slice->equation());
    } else if (option == "--tolerance") {
      request.tolerance = std::stod(argv[a + 1]);
    } else {
      return usage();
    }
  }
  const int repeat = std::max(1, std::stoi(argv[3]));
  std::vector<double> wall, cpu;
  frontier::WorkspaceBoundary b;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    b = frontier::compute_boundary(m, request);
    cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  // The points each method puts on the curve by construction: the patch starts, each corrected by Newton (for
  // order 1, the corrected end of the previous step).
  const frontier::Residual R = m.boundary(b.parameters, slices);
  double at_steps = 0;
  for (const frontier::Branch& branch : b.graph.branches) {
    for (const frontier::Patch& p : branch.patches) {
      at_steps = std::max(at_steps, R(p.start()).lpNorm<Eigen::Infinity>());
    }
  }
  // FRONTIER_PEER_DUMP=FILE writes the graph of the last repetition to full precision (nodes, then the
  // branches' patch counts, lengths and ends), so that two builds of the engine can be compared exactly.
  if (const char* dump = std::getenv("FRONTIER_PEER_DUMP")) {
    if (std::FILE* f = std::fopen(dump, "w")) {
      for (const frontier::GraphNode& n : b.graph.nodes) {
        std::fprintf(f, "node");
        for (Eigen::Index i = 0; i < n.U.size(); ++i) std::fprintf(f, " %.17g", n.U[i]);
        std::fprintf(f, "\n");
      }
      for (const frontier::Branch& branch : b.graph.branches) {
        std::fprintf(f, "branch %zu %.17g %s\n", branch.patches.size(), branch.length(),
                     frontier::to_string(branch.end));
      }
      std::fclose(f);
    }
  }
  int distinct = 0;
  for (const frontier::GraphNode& n : b.graph.nodes) distinct += n.mirror_of < 0 ? 1 : 0;
  std::printf(
      "{\"method\": \"Frontier %s\", \"order\": %d, \"repetitions\": %d, \"wall_s_median\": %.6f, "
      "\"cpu_s_median\": %.6f, \"wall_s_min\": %.6f, \"cpu_s_min\": %.6f, \"branches\": %zu, \"points\": "
      "%zu, \"points_distinct\": %d, \"patches\": %d, "
      "\"max_residual_samples\": %.3e, \"max_residual_steps\": %.3e, \"tolerance\": %.3e, \"bound\": %.3e, "
      "\"z\": %s, "
      "\"complete\": %s}\n",
      request.order == 1 ? "first order (Euler-Newton)" : "ANM", request.order, repeat, median(wall),
      median(cpu), *std::min_element(wall.begin(), wall.end()), *std::min_element(cpu.begin(), cpu.end()),
      b.graph.branches.size(), b.graph.nodes.size(), distinct, b.patches, b.max_residual, at_steps,
      b.anm.tolerance, b.anm.tolerance * b.scale,
      request.slice ? std::to_string(request.slice->level).c_str() : "null",
      b.failure.empty() ? "true" : "false");
  return 0;
}
