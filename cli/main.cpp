// frontier: the command line. `frontier list` shows the mechanisms compiled in; `frontier boundary NAME`
// computes a workspace boundary and writes boundary.json, branches.csv and boundary.svg.
//
// Exit codes: 0 done; 1 computed only in part (the partial result is written, the reason is printed);
// 2 bad command line; 3 a mechanism or parameter problem; 4 the output cannot be written.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "frontier/mechanism_model.hpp"
#include "frontier/workspace_boundary.hpp"
#include "output/atomic_file.hpp"
#include "output/boundary_json.hpp"
#include "output/boundary_svg.hpp"

namespace {

namespace fs = std::filesystem;

enum Exit { kOk = 0, kPartial = 1, kUsage = 2, kMechanism = 3, kOutput = 4 };

// name=value, with a number that must be finite and parse completely.
std::pair<std::string, double> parse_parameter(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw CLI::ValidationError("--param", "'" + text + "' is not of the form name=value");
  }
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty() || !std::isfinite(x)) {
    throw CLI::ValidationError("--param",
                               "the value of '" + name + "' is not a finite number: '" + value + "'");
  }
  return {name, x};
}

int list_mechanisms() {
  const auto& all = frontier::registered_mechanisms();
  std::size_t width = 4;
  for (const auto& m : all) width = std::max(width, m.name().size());
  fmt::print("{:<{}}  {:>7}  {:>6}  {}\n", "name", width, "outputs", "joints", "description");
  for (const auto& m : all) {
    fmt::print("{:<{}}  {:>7}  {:>6}  {}\n", m.name(), width, m.sizes().outputs, m.sizes().inputs,
               m.spec().description);
  }
  return kOk;
}

struct BoundaryArgs {
  std::string name;
  int order = 0;
  double tolerance = 0;
  std::vector<std::string> params;
  std::string out;
  int seeds = 24;
  bool quiet = false;
};

int run_boundary(const BoundaryArgs& args) {
  const frontier::MechanismModel* mechanism = nullptr;
  std::map<std::string, double> overrides;
  try {
    mechanism = &frontier::find_mechanism(args.name);
    for (const std::string& p : args.params) overrides.insert(parse_parameter(p));
    mechanism->parameters(overrides);  // unknown names fail here, before anything runs
  } catch (const frontier::MechanismError& e) {
    fmt::print(stderr, "frontier: error: {}\n", e.what());
    return kMechanism;
  } catch (const CLI::ValidationError& e) {
    fmt::print(stderr, "frontier: error: {}\n", e.what());
    return kUsage;
  }
  const fs::path dir = args.out.empty() ? fs::path("out") / args.name : fs::path(args.out);
  try {
    frontier::output::prepare_output_directory(dir);
  } catch (const frontier::output::OutputError& e) {
    fmt::print(stderr, "frontier: error: {}\n", e.what());
    return kOutput;
  }

  frontier::BoundaryRequest request;
  request.parameters = overrides;
  request.order = args.order;
  request.tolerance = args.tolerance;
  request.sample_seeds = args.seeds;
  if (!args.quiet) request.progress = [](const std::string& line) { fmt::print(stderr, "  {}\n", line); };
  const auto t0 = std::chrono::steady_clock::now();
  frontier::WorkspaceBoundary boundary;
  try {
    if (!args.quiet) fmt::print(stderr, "frontier: boundary of '{}' ({})\n", args.name, mechanism->source());
    boundary = frontier::compute_boundary(*mechanism, request);
  } catch (const frontier::MechanismError& e) {
    fmt::print(stderr, "frontier: error: {}\n", e.what());
    return kMechanism;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  try {
    const nlohmann::json doc = frontier::output::boundary_json(*mechanism, boundary);
    frontier::output::write_file_atomically(dir / "boundary.json", doc.dump(1) + "\n");
    frontier::output::write_file_atomically(dir / "branches.csv",
                                            frontier::output::branches_csv(*mechanism, boundary));
    if (boundary.planar)
      frontier::output::write_file_atomically(dir / "boundary.svg", frontier::output::boundary_svg(doc));
  } catch (const frontier::output::OutputError& e) {
    fmt::print(stderr, "frontier: error: {}\n", e.what());
    return kOutput;
  }

  int distinct = 0;
  for (const auto& n : boundary.graph.nodes) distinct += n.mirror_of < 0 ? 1 : 0;
  fmt::print("{:<22} {}\n", "mechanism", args.name);
  fmt::print("{:<22} {}\n", "branches", boundary.graph.branches.size());
  fmt::print("{:<22} {} ({} distinct up to the sign of xi)\n", "bifurcation points",
             boundary.graph.nodes.size(), distinct);
  fmt::print("{:<22} {}\n", "patches", boundary.patches);
  fmt::print("{:<22} {:.2e} (bound {:.2e})\n", "max residual", boundary.max_residual,
             boundary.anm.tolerance * boundary.scale);
  if (boundary.planar) fmt::print("{:<22} {:.9f}\n", "workspace area", boundary.planar->area);
  fmt::print("{:<22} {:.1f} ms (graph {:.1f} ms, classification {:.1f} ms)\n", "wall time", 1e3 * seconds,
             1e3 * boundary.seconds_graph, 1e3 * boundary.seconds_classification);
  fmt::print("{:<22} {}\n", "written to", dir.string());
  // Notes go to boundary.json in full; a person at the terminal gets the first few.
  constexpr std::size_t kNotesShown = 5;
  for (std::size_t i = 0; i < boundary.notes.size() && i < kNotesShown; ++i) {
    fmt::print(stderr, "  note: {}\n", boundary.notes[i]);
  }
  if (boundary.notes.size() > kNotesShown) {
    fmt::print(stderr, "  ... {} more notes in {}\n", boundary.notes.size() - kNotesShown,
               (dir / "boundary.json").string());
  }
  if (!boundary.failure.empty()) {
    fmt::print(stderr, "frontier: incomplete: {}\n", boundary.failure);
    return kPartial;
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Frontier: workspace boundaries of mechanisms by higher-order continuation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "frontier 0.1.0");

  app.add_subcommand("list", "List the mechanisms compiled into this program");

  BoundaryArgs args;
  CLI::App* boundary = app.add_subcommand("boundary", "Compute the workspace boundary of a mechanism");
  boundary->add_option("name", args.name, "The mechanism (see frontier list)")->required();
  boundary->add_option("--order", args.order, "Taylor order K of the patches (default: the mechanism's)")
      ->check(CLI::Range(1, 60));
  boundary->add_option("--tol", args.tolerance, "|R| bound along every patch, times the workspace scale")
      ->check(CLI::Range(1e-15, 1e-2));
  boundary->add_option("--param", args.params, "Override a parameter: name=value (repeatable)");
  boundary->add_option("--out", args.out, "Output folder (default: out/NAME)");
  boundary
      ->add_option("--seeds", args.seeds, "Joint-space samples projected onto the boundary as extra starts")
      ->check(CLI::Range(0, 10000));
  boundary->add_flag("--quiet,-q", args.quiet, "No progress on stderr");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsage;
  }
  try {
    if (app.got_subcommand("list")) return list_mechanisms();
    return run_boundary(args);
  } catch (const frontier::MechanismError& e) {
    fmt::print(stderr, "frontier: error: {}\n", e.what());
    return kMechanism;
  }
}
