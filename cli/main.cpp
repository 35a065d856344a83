// frontier: the command line. A run computes one thing and writes its files into the --out folder
// (default out/NAME), each file completely or not at all; the folder is created only once there is
// something to write in it.
//
// clang-format off
//   frontier list                    the mechanisms compiled in (on stdout; writes no file)
//   frontier boundary NAME           the workspace boundary of a planar mechanism:
//                                      boundary.json, branches.csv, boundary.svg
//   frontier slices NAME             slices of a spatial workspace (--z, --phi, --count; default 6 z levels):
//                                      slices.json, slices.csv, slices.svg (z), slices_phi.svg (phi)
//   frontier surface NAME            the boundary surface of a spatial workspace, from --levels z slices:
//                                      surface.json, surface.ply, surface.obj, surface.svg,
//                                      interior.ply, interior.obj; with --kind parallel its parallel
//                                      singularities as open sheets: surface.json, parallel.ply,
//                                      parallel.obj, surface.svg
//   frontier singularities NAME      serial and parallel singularities (--kind; surfaces in slices):
//                                      singularities.json, singularities.csv, singularities.svg (curves only)
//
// Exit codes (each error is a line 'frontier: error: ...' that says what to do):
//   0  done
//   1  computed only in part: the partial result is written, each reason on a 'frontier: incomplete:' line
//   2  a bad command line, or arguments that do not apply to the mechanism
//   3  a mechanism or parameter problem (or an unexpected failure inside the engine)
//   4  the output cannot be written
// clang-format on
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "design/design_optimizer.hpp"
#include "design/design_sweep.hpp"
#include "frontier/mechanism_model.hpp"
#include "frontier/parallel_for.hpp"
#include "frontier/seconds_since.hpp"
#include "frontier/surface_mesh.hpp"
#include "frontier/volume_sensitivity.hpp"
#include "frontier/workspace_boundary.hpp"
#include "frontier/workspace_surface.hpp"
#include "jobs/jobs.hpp"
#include "number_text.hpp"
#include "output/atomic_file.hpp"
#include "output/boundary_json.hpp"
#include "output/boundary_svg.hpp"
#include "output/mesh_files.hpp"
#include "version.hpp"

namespace {

using frontier::seconds_since;

namespace fs = std::filesystem;

enum Exit { kOk = 0, kPartial = 1, kUsage = 2, kMechanism = 3, kOutput = 4 };

// A message on stderr behind `lead`; its further lines, if any, are indented under the text of the first.
void print_message(std::string_view lead, std::string_view message) {
  while (!message.empty() && message.back() == '\n') message.remove_suffix(1);
  const std::string indent(lead.size(), ' ');
  std::size_t begin = 0;
  for (bool first = true;; first = false) {
    const std::size_t end = message.find('\n', begin);
    fmt::print(stderr, "{}{}\n", first ? lead : std::string_view(indent), message.substr(begin, end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
}

void print_error(std::string_view message) { print_message("frontier: error: ", message); }

// name=value, with a number that must be finite and parse completely.
std::pair<std::string, double> parse_parameter(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw CLI::ValidationError("--param", "'" + text + "' is not of the form name=value");
  }
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  double x = 0;
  try {
    x = frontier::cli::parse_finite(value, "the value of '" + name + "'");
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--param", e.what());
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

struct CommonArgs {
  std::string name;
  int order = 0;
  double tolerance = 0;
  std::vector<std::string> params;
  std::string out;
  int seeds = 24;
  bool quiet = false;
  int jobs = 0;  // slices computed at once; 0: every core
  // boundary and slices: d area / d p of every parameter; surface: d volume / d p
  bool sensitivities = false;
};

// The mechanism and the parameter overrides, checked before anything runs, and the output folder, checked
// but not created: it is made only when there is something to write (write_all).
struct Prepared {
  const frontier::MechanismModel* mechanism = nullptr;
  std::map<std::string, double> overrides;
  fs::path dir;
};

std::optional<Prepared> prepare(const CommonArgs& args, int& exit_code) {
  Prepared p;
  try {
    p.mechanism = &frontier::find_mechanism(args.name);
    for (const std::string& text : args.params) p.overrides.insert(parse_parameter(text));
    p.mechanism->parameters(p.overrides);  // unknown names fail here, before anything runs
  } catch (const frontier::MechanismError& e) {
    print_error(e.what());
    exit_code = kMechanism;
    return std::nullopt;
  } catch (const CLI::ValidationError& e) {
    print_error(e.what());
    exit_code = kUsage;
    return std::nullopt;
  }
  p.dir = args.out.empty() ? fs::path("out") / args.name : fs::path(args.out);
  try {
    frontier::output::check_output_directory(p.dir);
  } catch (const frontier::output::OutputError& e) {
    print_error(e.what());
    exit_code = kOutput;
    return std::nullopt;
  }
  return p;
}

frontier::jobs::Options options_for(const CommonArgs& args, const Prepared& p) {
  frontier::jobs::Options options;
  options.parameters = p.overrides;
  options.order = args.order;
  options.tolerance = args.tolerance;
  options.seeds = args.seeds;
  options.jobs = args.jobs;
  options.sensitivities = args.sensitivities;
  if (!args.quiet) options.progress = [](const std::string& line) { print_message("  ", line); };
  return options;
}

// When main() began: the summaries' wall time is the whole job, reading the command line and writing the
// files included.
std::chrono::steady_clock::time_point job_start;

// Notes go to the JSON file in full; a person at the terminal gets the first few.
void print_notes(const std::vector<std::string>& notes, const fs::path& file) {
  constexpr std::size_t kNotesShown = 5;
  for (std::size_t i = 0; i < notes.size() && i < kNotesShown; ++i) print_message("  note: ", notes[i]);
  if (notes.size() > kNotesShown)
    fmt::print(stderr, "  ... {} more notes in {}\n", notes.size() - kNotesShown, file.string());
}

// Creates the folder `dir`, then writes every file in it, or reports the first that cannot be written.
bool write_all(const fs::path& dir, const std::vector<std::pair<fs::path, std::string>>& files) {
  try {
    frontier::output::prepare_output_directory(dir);
    for (const auto& [path, text] : files) frontier::output::write_file_atomically(path, text);
  } catch (const frontier::output::OutputError& e) {
    print_error(e.what());
    return false;
  }
  return true;
}

int distinct_points(const frontier::WorkspaceBoundary& b) {
  int distinct = 0;
  for (const auto& n : b.graph.nodes) distinct += n.mirror_of < 0 ? 1 : 0;
  return distinct;
}

int run_boundary(const CommonArgs& args) {
  int code = kOk;
  const std::optional<Prepared> p = prepare(args, code);
  if (!p) return code;
  const frontier::MechanismModel& mechanism = *p->mechanism;
  frontier::jobs::require_planar(mechanism);
  if (!args.quiet) fmt::print(stderr, "frontier: boundary of '{}' ({})\n", args.name, mechanism.source());
  const frontier::WorkspaceBoundary boundary = frontier::jobs::boundary(mechanism, options_for(args, *p));
  const auto t_output = std::chrono::steady_clock::now();
  const nlohmann::json doc = frontier::output::boundary_json(mechanism, boundary);
  std::vector<std::pair<fs::path, std::string>> files = {
      {p->dir / "boundary.json", doc.dump(1) + "\n"},
      {p->dir / "branches.csv", frontier::output::branches_csv(mechanism, boundary)}};
  if (boundary.planar) files.emplace_back(p->dir / "boundary.svg", frontier::output::boundary_svg(doc));
  if (!write_all(p->dir, files)) return kOutput;
  const double output_seconds = seconds_since(t_output);

  fmt::print("{:<22} {}\n", "mechanism", args.name);
  fmt::print("{:<22} {}\n", "branches", boundary.graph.branches.size());
  fmt::print("{:<22} {} ({} distinct up to the sign of xi)\n", "bifurcation points",
             boundary.graph.nodes.size(), distinct_points(boundary));
  fmt::print("{:<22} {}\n", "patches", boundary.patches);
  fmt::print("{:<22} {:.2e} (bound {:.2e})\n", "max residual", boundary.max_residual,
             boundary.residual_bound);
  if (boundary.planar) fmt::print("{:<22} {:.9f}\n", "workspace area", boundary.planar->area);
  for (std::size_t k = 0; k < boundary.sensitivities.size(); ++k) {
    fmt::print("{:<22} {:.9g}\n", "d area / d " + mechanism.spec().parameters[k].name,
               boundary.sensitivities[k]);
  }
  const std::string sensitivities_part =
      boundary.sensitivities.empty()
          ? ""
          : fmt::format(", sensitivities {:.1f} ms", 1e3 * boundary.seconds_sensitivities);
  fmt::print("{:<22} {:.1f} ms (graph {:.1f} ms, classification {:.1f} ms{}, files {:.1f} ms)\n", "wall time",
             1e3 * seconds_since(job_start), 1e3 * boundary.seconds_graph,
             1e3 * boundary.seconds_classification, sensitivities_part, 1e3 * output_seconds);
  fmt::print("{:<22} {}\n", "written to", p->dir.string());
  print_notes(boundary.notes, p->dir / "boundary.json");
  if (!boundary.failure.empty()) {
    print_message("frontier: incomplete: ", boundary.failure);
    return kPartial;
  }
  return kOk;
}

// One traced system per slice (or a single one without slices), as documents, with the CSV rows of all.
struct Traced {
  std::vector<nlohmann::json> docs;
  std::string csv;
  std::vector<std::string> notes, failures;
};

// Traces `kind` on every slice of `slices` (none: the system itself), printing one line a slice, in order.
Traced trace(const CommonArgs& args, const Prepared& p, frontier::Singularity kind,
             const std::vector<frontier::SlicePlane>& slices) {
  std::vector<std::optional<frontier::SlicePlane>> planes(slices.begin(), slices.end());
  if (planes.empty()) planes.emplace_back();
  const std::vector<frontier::jobs::Slice> computed =
      frontier::jobs::slices(*p.mechanism, options_for(args, p), kind, planes);
  Traced out;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const std::optional<frontier::SlicePlane>& plane = planes[i];
    const frontier::WorkspaceBoundary& b = computed[i].boundary;
    const std::string label = plane ? plane->label() : std::string(frontier::to_string(kind));
    if (!args.quiet) {
      fmt::print(stderr, "  {:<16} {:>3} branches {:>3} points {:>5} patches  max |R| {:.1e}{}  {:.1f} ms\n",
                 label, b.graph.branches.size(), distinct_points(b), b.patches, b.max_residual,
                 b.planar ? fmt::format("  area {:.6f}", b.planar->area) : "", 1e3 * computed[i].seconds);
    }
    out.docs.push_back(frontier::output::boundary_json(*p.mechanism, b));
    const std::string rows = frontier::output::branches_csv(*p.mechanism, b);
    const std::size_t header_end = rows.find('\n') + 1;
    if (out.csv.empty()) out.csv = "system,slice,level," + rows.substr(0, header_end);
    const std::string prefix = fmt::format("{},{},{:.17g},", frontier::to_string(kind),
                                           plane ? plane->family : "none", plane ? plane->level : 0.0);
    for (std::size_t r = header_end; r < rows.size();) {
      const std::size_t next = rows.find('\n', r) + 1;
      out.csv += prefix + rows.substr(r, next - r);
      r = next;
    }
    for (const std::string& n : b.notes) out.notes.push_back(label + ": " + n);
    if (!b.failure.empty()) out.failures.push_back(label + ": " + b.failure);
  }
  return out;
}

struct SliceArgs {
  std::vector<double> z, phi_degrees;
  int count = 0;
};

std::vector<frontier::SlicePlane> slice_planes(const CommonArgs& args, const SliceArgs& s, const Prepared& p,
                                               bool default_z) {
  return frontier::jobs::slice_planes(*p.mechanism, options_for(args, p), s.z, s.phi_degrees, s.count,
                                      default_z);
}

// The notes, then every failure (a failure of several lines stays one message), and the exit code.
int finish(const std::vector<std::string>& notes, const std::vector<std::string>& failures,
           const fs::path& json_file) {
  print_notes(notes, json_file);
  for (const std::string& f : failures) print_message("frontier: incomplete: ", f);
  return failures.empty() ? kOk : kPartial;
}

int run_slices(const CommonArgs& args, const SliceArgs& slice_args) {
  int code = kOk;
  const std::optional<Prepared> p = prepare(args, code);
  if (!p) return code;
  const frontier::MechanismModel& mechanism = *p->mechanism;
  frontier::jobs::require_spatial(mechanism, "slices cut a workspace with three outputs");
  const std::vector<frontier::SlicePlane> planes = slice_planes(args, slice_args, *p, true);
  if (!args.quiet)
    fmt::print(stderr, "frontier: {} slices of '{}' ({})\n", planes.size(), args.name, mechanism.source());
  const auto t0 = std::chrono::steady_clock::now();
  const Traced t = trace(args, *p, frontier::Singularity::kSerial, planes);
  const nlohmann::json doc = frontier::jobs::slices_json(t.docs);
  std::vector<nlohmann::json> z_docs, phi_docs;
  for (const nlohmann::json& d : t.docs) (d["slice"]["family"] == "phi" ? phi_docs : z_docs).push_back(d);
  std::vector<std::pair<fs::path, std::string>> files = {{p->dir / "slices.json", doc.dump(1) + "\n"},
                                                         {p->dir / "slices.csv", t.csv}};
  if (!z_docs.empty()) files.emplace_back(p->dir / "slices.svg", frontier::output::slices_svg(z_docs));
  if (!phi_docs.empty())
    files.emplace_back(p->dir / "slices_phi.svg", frontier::output::slices_svg(phi_docs));
  if (!write_all(p->dir, files)) return kOutput;
  fmt::print("{:<22} {}\n", "mechanism", args.name);
  fmt::print("{:<22} {}\n", "slices", planes.size());
  fmt::print("{:<22} {:.1f} ms\n", "wall time", 1e3 * seconds_since(t0));
  fmt::print("{:<22} {}\n", "written to", p->dir.string());
  return finish(t.notes, t.failures, p->dir / "slices.json");
}

// Why the `kind` singularities of `mechanism` cannot be traced as asked (printed), or kOk.
int singularity_problem(const frontier::MechanismModel& mechanism, frontier::Singularity kind, bool sliced) {
  try {
    frontier::jobs::require_traceable(mechanism, kind, sliced);
  } catch (const frontier::jobs::UsageError& e) {
    print_error(e.what());
    return kUsage;
  } catch (const frontier::MechanismError& e) {
    print_error(e.what());
    return kMechanism;
  }
  return kOk;
}

int run_singularities(const CommonArgs& args, const SliceArgs& slice_args, const std::string& kind) {
  int code = kOk;
  const std::optional<Prepared> p = prepare(args, code);
  if (!p) return code;
  const frontier::MechanismModel& mechanism = *p->mechanism;
  std::vector<frontier::Singularity> kinds;
  if (kind != "parallel") kinds.push_back(frontier::Singularity::kSerial);
  if (kind != "serial") kinds.push_back(frontier::Singularity::kParallel);
  const std::vector<frontier::SlicePlane> planes = slice_planes(args, slice_args, *p, false);
  // Every system is checked before any is traced, and every problem is reported; the first sets the code.
  for (frontier::Singularity k : kinds) {
    const int problem = singularity_problem(mechanism, k, !planes.empty());
    if (code == kOk) code = problem;
  }
  if (code != kOk) return code;
  Traced all;
  nlohmann::json doc = {{"frontier", frontier::cli::kVersion}};
  std::vector<nlohmann::json> firsts(2);
  const auto t0 = std::chrono::steady_clock::now();
  for (frontier::Singularity k : kinds) {
    const bool surfaces = mechanism.dimension(k) == 2;
    if (!args.quiet)
      fmt::print(stderr, "frontier: {} singularities of '{}'\n", frontier::to_string(k), args.name);
    const Traced t = trace(args, *p, k, surfaces ? planes : std::vector<frontier::SlicePlane>{});
    doc[frontier::to_string(k)] = t.docs;
    firsts[k == frontier::Singularity::kSerial ? 0 : 1] = t.docs.front();
    all.csv += all.csv.empty() ? t.csv : t.csv.substr(t.csv.find('\n') + 1);
    all.notes.insert(all.notes.end(), t.notes.begin(), t.notes.end());
    all.failures.insert(all.failures.end(), t.failures.begin(), t.failures.end());
  }
  std::vector<std::pair<fs::path, std::string>> files = {{p->dir / "singularities.json", doc.dump(1) + "\n"},
                                                         {p->dir / "singularities.csv", all.csv}};
  if (planes.empty())
    files.emplace_back(p->dir / "singularities.svg",
                       frontier::output::singularities_svg(firsts[0], firsts[1]));
  if (!write_all(p->dir, files)) return kOutput;
  fmt::print("{:<22} {}\n", "mechanism", args.name);
  fmt::print("{:<22} {:.1f} ms\n", "wall time", 1e3 * seconds_since(t0));
  fmt::print("{:<22} {}\n", "written to", p->dir.string());
  return finish(all.notes, all.failures, p->dir / "singularities.json");
}

// The files of a surface: surface.json, the meshes, and the shaded view. A singularity surface is open sheets
// only: they are its mesh files, parallel.ply and parallel.obj.
std::vector<std::pair<fs::path, std::string>> surface_files(const fs::path& dir,
                                                            const frontier::MechanismModel& mechanism,
                                                            const frontier::WorkspaceSurface& surface,
                                                            bool parallel, const nlohmann::json& doc) {
  const frontier::SurfaceMesh &outer = surface.outer, &interior = surface.interior;
  const std::string comment = "frontier surface " + mechanism.name();
  std::vector<std::pair<fs::path, std::string>> files = {{dir / "surface.json", doc.dump(1) + "\n"}};
  if (parallel) {
    files.emplace_back(dir / "parallel.ply",
                       frontier::output::to_ply(interior, comment + ": parallel singularities"));
    files.emplace_back(dir / "parallel.obj",
                       frontier::output::to_obj(interior, comment + ": parallel singularities"));
  } else {
    files.emplace_back(dir / "surface.ply", frontier::output::to_ply(outer, comment + ": outer boundary"));
    files.emplace_back(dir / "surface.obj", frontier::output::to_obj(outer, comment + ": outer boundary"));
    files.emplace_back(dir / "interior.ply",
                       frontier::output::to_ply(interior, comment + ": interior sheets"));
    files.emplace_back(dir / "interior.obj",
                       frontier::output::to_obj(interior, comment + ": interior sheets"));
  }
  frontier::output::SvgView view;
  view.title =
      (parallel ? "Parallel singularity surface: " : "Workspace boundary surface: ") + mechanism.name();
  files.emplace_back(dir / "surface.svg", frontier::output::surface_svg(outer, interior, view));
  return files;
}

// The summary table of a surface on stdout.
void print_surface(const CommonArgs& args, const frontier::MechanismModel& mechanism,
                   const frontier::WorkspaceSurface& surface, bool parallel,
                   const frontier::VolumeSensitivities& d_volume) {
  const frontier::LevelPlacement& placement = surface.placement;
  const frontier::MeshCheck& check = surface.check;
  fmt::print("{:<22} {}\n", "mechanism", args.name);
  fmt::print("{:<22} {} in z [{:.6f}, {:.6f}]\n", "levels", placement.levels.size(), placement.lo,
             placement.hi);
  if (parallel) {
    fmt::print("{:<22} {} vertices, {} triangles\n", "singularity sheets", check.vertices, check.triangles);
  } else {
    fmt::print("{:<22} {} vertices, {} triangles, {}\n", "outer surface", check.vertices, check.triangles,
               check.closed_manifold() ? "closed manifold" : "NOT a closed manifold");
    fmt::print("{:<22} {} triangles\n", "interior sheets", surface.interior.triangles.size());
    fmt::print("{:<22} {:.9f} +- {:.1e} (slice areas over z, {} breakpoints, {} slices more, {:.1f} s)\n",
               "volume", surface.volume, surface.volume_error, surface.breakpoints.size(),
               surface.volume_slices, surface.seconds_volume);
    fmt::print("{:<22} {:.6f} (the mesh is within {:.2e} of the traced loops, asked {:.2e})\n", "mesh volume",
               surface.mesh_volume, surface.mesh_error, surface.mesh_tolerance);
    for (std::size_t k = 0; k < d_volume.d_volume.size(); ++k) {
      fmt::print("{:<22} {:.9g} +- {:.1e}\n", "d volume / d " + mechanism.spec().parameters[k].name,
                 d_volume.d_volume[k], d_volume.error[k]);
    }
  }
  fmt::print("{:<22} {:.1f} ms\n", "wall time", 1e3 * surface.seconds);
}

// frontier surface: the slices at placed levels lofted into a mesh, the volume, and their files.
int run_surface(const CommonArgs& args, const frontier::jobs::SurfaceArgs& surface_args) {
  const bool parallel = surface_args.parallel;
  int code = kOk;
  const std::optional<Prepared> p = prepare(args, code);
  if (!p) return code;
  const frontier::MechanismModel& mechanism = *p->mechanism;
  frontier::jobs::require_spatial(mechanism, "a boundary surface needs three outputs");
  if (parallel) {
    if (const int problem = singularity_problem(mechanism, frontier::Singularity::kParallel, true))
      return problem;
  }
  if (!args.quiet)
    fmt::print(stderr, "frontier: {} of '{}' from {} z levels\n",
               parallel ? "parallel-singularity surface" : "surface", args.name, surface_args.levels);
  auto progress = [&](const frontier::WorkspaceBoundary& b, const frontier::SliceSummary& summary) {
    if (args.quiet) return;
    const char* state = summary.too_small    ? "  (below the surface's resolution: taken as beyond its ends)"
                        : !b.failure.empty() ? "  (incomplete)"
                                             : "";
    if (parallel) {
      fmt::print(stderr, "  {:<12} {} curves{}\n", b.slice->label(), b.graph.branches.size(), state);
    } else {
      fmt::print(stderr, "  {:<12} {} loops  area {:.6f}{}\n", b.slice->label(),
                 b.planar ? b.planar->loops.size() : 0, b.planar ? b.planar->area : 0.0, state);
    }
  };
  const frontier::jobs::Surface s =
      frontier::jobs::surface(mechanism, options_for(args, *p), surface_args, progress);
  const nlohmann::json doc = frontier::jobs::surface_json(mechanism, s);
  if (!write_all(p->dir, surface_files(p->dir, mechanism, s.surface, parallel, doc))) return kOutput;
  print_surface(args, mechanism, s.surface, parallel, s.d_volume);
  fmt::print("{:<22} {}\n", "written to", p->dir.string());
  return finish(s.notes, s.surface.failures, p->dir / "surface.json");
}

void add_common_options(CLI::App* command, CommonArgs& args) {
  command->add_option("name", args.name, "The mechanism (see frontier list)")->required();
  command->add_option("--order", args.order, "Taylor order K of the patches (default: the mechanism's)")
      ->check(CLI::Range(1, 60));
  command->add_option("--tol", args.tolerance, "|R| bound along every patch, times the workspace scale")
      ->check(CLI::Range(1e-15, 1e-2));
  command->add_option("--param", args.params, "Override a parameter: name=value (repeatable)");
  command->add_option("--out", args.out, "Output folder (default: out/NAME)");
  command->add_option("--seeds", args.seeds, "Joint-space samples projected onto the system as extra starts")
      ->check(CLI::Range(0, 10000));
  command->add_flag("--quiet,-q", args.quiet, "No progress on stderr");
}

struct SweepArgs {
  std::string name;
  std::vector<std::string> params;
  int levels = 12;  // spatial mechanisms: the surface's z levels for each volume
  int jobs = 0;     // 0: every core
  std::string shard = "1/1";
  std::string out;
  bool quiet = false;
};

// frontier sweep: the grid of designs, every design's area (planar) or volume (spatial) and its gradient.
int run_sweep(const SweepArgs& args) {
  const frontier::MechanismModel* mechanism = nullptr;
  std::vector<frontier::design::Axis> axes;
  frontier::design::Shard shard;
  try {
    mechanism = &frontier::find_mechanism(args.name);
    std::map<std::string, double> check;
    for (const std::string& text : args.params) {
      axes.push_back(frontier::design::parse_axis(text));
      check[axes.back().name] = axes.back().values.front();
    }
    mechanism->parameters(check);  // unknown names fail here
    shard = frontier::design::parse_shard(args.shard);
  } catch (const frontier::MechanismError& e) {
    print_error(e.what());
    return kMechanism;
  } catch (const std::invalid_argument& e) {
    print_error(std::string(e.what()) + "; run 'frontier sweep --help' for the usage");
    return kUsage;
  }
  frontier::jobs::require_design(*mechanism);
  const frontier::design::Measure measure = frontier::design::measure_of(*mechanism);
  const fs::path dir = args.out.empty() ? fs::path("out") / (args.name + "-sweep") : fs::path(args.out);
  try {
    frontier::output::check_output_directory(dir);
  } catch (const frontier::output::OutputError& e) {
    print_error(e.what());
    return kOutput;
  }
  const int jobs = args.jobs > 0 ? args.jobs : frontier::available_cores();
  const std::vector<frontier::design::Design> designs =
      frontier::design::run_sweep(*mechanism, axes, shard, jobs, measure, {args.levels});
  std::vector<std::pair<fs::path, std::string>> files = {
      {dir / "sweep.csv", frontier::design::sweep_csv(*mechanism, axes, designs, measure, shard.index == 0)}};
  const std::string svg = frontier::design::sweep_svg(args.name, axes, designs, measure);
  if (!svg.empty()) files.emplace_back(dir / "sweep.svg", svg);
  if (!write_all(dir, files)) return kOutput;
  int ok = 0;
  for (const auto& d : designs) ok += d.status == "ok" ? 1 : 0;
  fmt::print("{:<22} {}\n", "mechanism", args.name);
  fmt::print("{:<22} {} (shard {}), {} complete\n", "designs", designs.size(), args.shard, ok);
  fmt::print("{:<22} {}\n", "jobs", jobs);
  fmt::print("{:<22} {:.1f} ms\n", "wall time", 1e3 * seconds_since(job_start));
  fmt::print("{:<22} {}\n", "written to", dir.string());
  for (const auto& d : designs) {
    if (d.status != "ok" && !args.quiet)
      print_message("  not complete: ", fmt::format("design {}: {} ({})", d.id, d.status, d.message));
  }
  return ok == static_cast<int>(designs.size()) ? kOk : kPartial;
}

struct OptimizeArgs {
  std::string name;
  std::string maximize;  // area or volume; empty: the mechanism's
  int levels = 12;       // spatial mechanisms: the surface's z levels for each volume
  std::vector<std::string> vary;
  std::string sum;
  std::string out;
};

// frontier optimize: the design of largest area or volume within bounds and a budget, into optimize.json.
int run_optimize(const OptimizeArgs& args) {
  const frontier::MechanismModel* mechanism = nullptr;
  std::vector<frontier::design::Variable> variables;
  std::optional<frontier::design::Budget> budget;
  try {
    mechanism = &frontier::find_mechanism(args.name);
    std::map<std::string, double> check;
    for (const std::string& text : args.vary) {
      variables.push_back(frontier::design::parse_variable(text));
      check[variables.back().name] = variables.back().lower;
    }
    if (!args.sum.empty()) {
      budget = frontier::design::parse_budget(args.sum);
      for (const std::string& n : budget->names) check.emplace(n, 0.0);
    }
    mechanism->parameters(check);  // unknown names fail here
  } catch (const frontier::MechanismError& e) {
    print_error(e.what());
    return kMechanism;
  } catch (const std::invalid_argument& e) {
    print_error(std::string(e.what()) + "; run 'frontier optimize --help' for the usage");
    return kUsage;
  }
  frontier::jobs::require_design(*mechanism);
  const frontier::design::Measure measure = frontier::design::measure_of(*mechanism);
  if (!args.maximize.empty() && args.maximize != frontier::design::to_string(measure)) {
    print_error(fmt::format(
        "'{}' has {} outputs: its workspace has {}, not {}", args.name, mechanism->sizes().outputs,
        measure == frontier::design::Measure::kArea ? "an area" : "a volume", args.maximize));
    return kUsage;
  }
  const fs::path dir = args.out.empty() ? fs::path("out") / (args.name + "-optimize") : fs::path(args.out);
  try {
    frontier::output::check_output_directory(dir);
  } catch (const frontier::output::OutputError& e) {
    print_error(e.what());
    return kOutput;
  }
  const frontier::design::Optimum best =
      frontier::design::maximise(*mechanism, measure, variables, budget, {args.levels});
  const std::string what = frontier::design::to_string(measure);
  const nlohmann::json doc = frontier::design::optimize_json(*mechanism, measure, variables, best, args.sum);
  if (!write_all(dir, {{dir / "optimize.json", doc.dump(1) + "\n"}})) return kOutput;
  fmt::print("{:<22} {}\n", "mechanism", args.name);
  for (std::size_t k = 0; k < best.values.size(); ++k)
    fmt::print("{:<22} {:.9g}\n", variables[k].name, best.values[k]);
  fmt::print("{:<22} {:.9f}\n", "workspace " + what, best.value);
  fmt::print("{:<22} {} ({})\n", "iterations", best.iterations, best.status);
  fmt::print("{:<22} {:.1f} ms\n", "wall time", 1e3 * seconds_since(job_start));
  fmt::print("{:<22} {}\n", "written to", dir.string());
  if (!best.complete) {
    print_message("frontier: incomplete: ", best.status);
    return kPartial;
  }
  return kOk;
}

void add_optimize_options(CLI::App* command, OptimizeArgs& args) {
  command->add_option("name", args.name, "The mechanism (see frontier list)")->required();
  command->add_option("--maximize", args.maximize, "What to maximise: area (planar) or volume (spatial)")
      ->check(CLI::IsMember({"area", "volume"}));
  command->add_option("--levels", args.levels, "Spatial mechanisms: z levels of each design's surface")
      ->check(CLI::Range(3, 2000));
  command->add_option("--vary", args.vary, "A parameter and its bounds: P=LO:HI (repeatable)")->required();
  command->add_option("--sum", args.sum, "A budget on a sum of parameters: P1+P2+...=S");
  command->add_option("--out", args.out, "Output folder (default: out/NAME-optimize)");
}

void add_sweep_options(CLI::App* command, SweepArgs& args) {
  command->add_option("name", args.name, "The mechanism (see frontier list)")->required();
  command->add_option("--param", args.params, "P=LO:HI:N (N values, both ends included) or P=V (repeatable)")
      ->required();
  command->add_option("--levels", args.levels, "Spatial mechanisms: z levels of each design's surface")
      ->check(CLI::Range(3, 2000));
  command->add_option("--jobs", args.jobs, "Designs computed at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  command->add_option("--shard", args.shard, "Compute the I-th of K interleaved parts of the grid: I/K");
  command->add_option("--out", args.out, "Output folder (default: out/NAME-sweep)");
  command->add_flag("--quiet,-q", args.quiet, "No list of incomplete designs on stderr");
}

void add_slice_options(CLI::App* command, SliceArgs& s) {
  command->add_option("--z", s.z, "Slice levels z = c, comma separated")->delimiter(',');
  command
      ->add_option("--phi", s.phi_degrees, "Slices through the z axis at these angles [deg], comma separated")
      ->delimiter(',');
  command->add_option("--count", s.count, "Evenly spaced z levels over the sampled extent")
      ->check(CLI::Range(1, 1000));
}

}  // namespace

int main(int argc, char** argv) {
  job_start = std::chrono::steady_clock::now();
  CLI::App app{"Frontier: workspace boundaries of mechanisms by higher-order continuation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("frontier ") + frontier::cli::kVersion);

  app.add_subcommand("list", "List the mechanisms compiled into this program");

  CommonArgs args;
  SliceArgs slice_args;
  std::string kind = "both";
  CLI::App* boundary = app.add_subcommand("boundary", "Compute the workspace boundary of a planar mechanism");
  add_common_options(boundary, args);
  const char* kSensitivitiesHelp =
      "Also d area / d p of every parameter, from the boundary's normal velocity";
  boundary->add_flag("--sensitivities", args.sensitivities, kSensitivitiesHelp);
  CLI::App* slices = app.add_subcommand("slices", "Slices of a spatial workspace (default: 6 z levels)");
  add_common_options(slices, args);
  slices->add_flag("--sensitivities", args.sensitivities, kSensitivitiesHelp);
  add_slice_options(slices, slice_args);
  slices->add_option("--jobs", args.jobs, "Slices computed at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  CLI::App* singularities =
      app.add_subcommand("singularities", "Serial and parallel singularities (R_v or R_u singular)");
  add_common_options(singularities, args);
  add_slice_options(singularities, slice_args);
  singularities->add_option("--jobs", args.jobs, "Slices computed at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  singularities->add_option("--kind", kind, "serial, parallel or both")
      ->check(CLI::IsMember({"serial", "parallel", "both"}));

  frontier::jobs::SurfaceArgs surface_args;
  std::string surface_kind = "serial";
  SweepArgs sweep_args;
  add_sweep_options(
      app.add_subcommand("sweep", "Areas or volumes and their sensitivities over a grid of designs"),
      sweep_args);
  OptimizeArgs optimize_args;
  add_optimize_options(
      app.add_subcommand("optimize", "The design of largest area or volume within bounds and a budget"),
      optimize_args);
  CLI::App* surface = app.add_subcommand(
      "surface",
      "The boundary surface of a spatial workspace (or its parallel singularities), from z slices");
  add_common_options(surface, args);
  surface->add_option("--jobs", args.jobs, "The volume's slices computed at once (default: every core)")
      ->check(CLI::Range(1, 1024));
  surface->add_flag("--sensitivities", args.sensitivities,
                    "Also d volume / d p of every parameter, from the slices' d area / d p");
  surface
      ->add_option("--levels", surface_args.levels, "Number of z slices, placed where the surface needs them")
      ->check(CLI::Range(3, 2000));
  surface
      ->add_option("--kind", surface_kind, "serial (the workspace boundary) or parallel (its singularities)")
      ->check(CLI::IsMember({"serial", "parallel"}));
  surface
      ->add_option("--mesh-tolerance", surface_args.mesh_tolerance,
                   "Largest distance from the traced loops to the outer mesh; its rings' points are placed "
                   "by curvature to meet it (default: 1e-3 x the largest slice's size)")
      ->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end the parse successfully: CLI11 prints them. Anything else is a usage error.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    const std::vector<CLI::App*> chosen = app.get_subcommands();
    if (chosen.empty() && (argc < 2 || argv[1][0] != '-')) {
      std::vector<std::string> names;
      for (const CLI::App* c : std::as_const(app).get_subcommands([](const CLI::App*) { return true; }))
        names.push_back(c->get_name());
      const std::string what = argc < 2 ? "no command given" : fmt::format("'{}' is not a command", argv[1]);
      print_error(fmt::format("{}; the commands are {}; run 'frontier --help' for the usage", what,
                              fmt::join(names, ", ")));
      return kUsage;
    }
    const std::string command = chosen.empty() ? "frontier" : "frontier " + chosen.front()->get_name();
    print_error(fmt::format("{}; run '{} --help' for the usage", e.what(), command));
    return kUsage;
  }
  try {
    if (app.got_subcommand("list")) return list_mechanisms();
    if (app.got_subcommand("sweep")) return run_sweep(sweep_args);
    if (app.got_subcommand("optimize")) return run_optimize(optimize_args);
    if (app.got_subcommand("slices")) return run_slices(args, slice_args);
    if (app.got_subcommand("singularities")) return run_singularities(args, slice_args, kind);
    if (app.got_subcommand("surface")) {
      surface_args.parallel = surface_kind == "parallel";
      return run_surface(args, surface_args);
    }
    return run_boundary(args);
  } catch (const frontier::jobs::UsageError& e) {
    print_error(e.what());
    return kUsage;
  } catch (const frontier::MechanismError& e) {
    print_error(e.what());
    return kMechanism;
  } catch (const std::exception& e) {
    print_error(fmt::format("unexpected failure: {}; please report it with the command line that caused it",
                            e.what()));
    return kMechanism;
  }
}
