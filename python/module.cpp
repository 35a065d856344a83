// _frontier: the C++ side of the Python module. Each function runs the job of one command of `frontier`
// (cli/jobs, cli/design) with the Python interpreter's lock released, and returns the same documents the
// command writes (boundary.json, branches.csv, surface.json, sweep.csv, optimize.json) as text, and a
// surface's meshes as numpy arrays. The package around it (frontier/__init__.py) turns them into objects.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "design/design_optimizer.hpp"
#include "design/design_sweep.hpp"
#include "frontier/mechanism_model.hpp"
#include "frontier/parallel_for.hpp"
#include "frontier/surface_mesh.hpp"
#include "jobs/jobs.hpp"
#include "output/boundary_json.hpp"
#include "version.hpp"

namespace py = pybind11;

namespace frontier::python {

namespace {

// A boundary's two documents: boundary.json (as `frontier boundary` writes it) and branches.csv.
using Documents = std::pair<std::string, std::string>;

// The mechanism, with the parameter overrides checked (an unknown name throws MechanismError).
const MechanismModel& mechanism_with(const std::string& name, const std::map<std::string, double>& params) {
  const MechanismModel& m = find_mechanism(name);
  m.parameters(params);
  return m;
}

Documents documents_of(const MechanismModel& m, const WorkspaceBoundary& b) {
  return {output::boundary_json(m, b).dump(1) + "\n", output::branches_csv(m, b)};
}

std::vector<std::string> mechanism_names() {
  std::vector<std::string> names;
  for (const MechanismModel& m : registered_mechanisms()) names.push_back(m.name());
  return names;
}

py::dict describe(const std::string& name) {
  const MechanismModel& m = find_mechanism(name);
  const MechanismSpec& spec = m.spec();
  py::list joints;
  for (const Joint& j : spec.joints) {
    py::dict d;
    d["name"] = j.name;
    d["limited"] = j.limited;
    d["lower"] = j.lower;
    d["upper"] = j.upper;
    d["unit"] = j.unit;
    joints.append(d);
  }
  py::dict parameters, parameter_descriptions;
  for (const Parameter& p : spec.parameters) {
    parameters[py::str(p.name)] = p.value;
    parameter_descriptions[py::str(p.name)] = p.description;
  }
  py::dict d;
  d["name"] = m.name();
  d["description"] = spec.description;
  d["source"] = m.source();
  d["outputs"] = spec.outputs;
  d["output_unit"] = spec.output_unit;
  d["joints"] = joints;
  d["parameters"] = parameters;
  d["parameter_descriptions"] = parameter_descriptions;
  d["unknowns"] = m.unknown_names();
  return d;
}

Documents boundary(const std::string& name, const jobs::Options& options) {
  const MechanismModel& m = mechanism_with(name, options.parameters);
  py::gil_scoped_release unlocked;
  return documents_of(m, jobs::boundary(m, options));
}

std::vector<Documents> slices(const std::string& name, const jobs::Options& options,
                              const std::vector<double>& z, const std::vector<double>& phi_degrees,
                              int count) {
  const MechanismModel& m = mechanism_with(name, options.parameters);
  jobs::require_spatial(m, "slices cut a workspace with three outputs");
  py::gil_scoped_release unlocked;
  const std::vector<SlicePlane> planes = jobs::slice_planes(m, options, z, phi_degrees, count, true);
  const std::vector<jobs::Slice> computed =
      jobs::slices(m, options, Singularity::kSerial, {planes.begin(), planes.end()});
  std::vector<Documents> out;
  for (const jobs::Slice& s : computed) out.push_back(documents_of(m, s.boundary));
  return out;
}

py::array_t<double> vertex_array(const SurfaceMesh& mesh) {
  py::array_t<double> a({static_cast<py::ssize_t>(mesh.vertices.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = mesh.vertices[i][k];
  return a;
}

py::array_t<std::int64_t> triangle_array(const SurfaceMesh& mesh) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(mesh.triangles.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = mesh.triangles[i][k];
  return a;
}

// surface.json as text, and the outer and interior meshes (vertices, triangles) as arrays.
py::tuple surface(const std::string& name, const jobs::Options& options, int levels, const std::string& kind,
                  double mesh_tolerance) {
  if (kind != "serial" && kind != "parallel")
    throw py::value_error("kind must be 'serial' or 'parallel', not '" + kind + "'");
  const MechanismModel& m = mechanism_with(name, options.parameters);
  std::optional<jobs::Surface> s;
  std::string doc;
  {
    py::gil_scoped_release unlocked;
    jobs::SurfaceArgs args;
    args.levels = levels;
    args.parallel = kind == "parallel";
    args.mesh_tolerance = mesh_tolerance;
    s = jobs::surface(m, options, args);
    doc = jobs::surface_json(m, *s).dump(1) + "\n";
  }
  return py::make_tuple(doc, vertex_array(s->surface.outer), triangle_array(s->surface.outer),
                        vertex_array(s->surface.interior), triangle_array(s->surface.interior));
}

// sweep.csv of the grid `axes` (name, values): the `index`-th (0-based) of `count` shards.
std::string sweep(const std::string& name,
                  const std::vector<std::pair<std::string, std::vector<double>>>& axes, int levels,
                  int jobs_count, int shard_index, int shard_count) {
  const MechanismModel& m = find_mechanism(name);
  std::vector<design::Axis> grid;
  std::map<std::string, double> check;
  for (const auto& [axis, values] : axes) {
    if (values.empty()) throw py::value_error("parameter '" + axis + "' has no values");
    grid.push_back({axis, values});
    check[axis] = values.front();
  }
  m.parameters(check);
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw py::value_error("a shard is (I, K) with 1 <= I <= K");
  jobs::require_design(m);
  const design::Measure measure = design::measure_of(m);
  py::gil_scoped_release unlocked;
  const int threads = jobs_count > 0 ? jobs_count : available_cores();
  const std::vector<design::Design> designs =
      design::run_sweep(m, grid, {shard_index, shard_count}, threads, measure, {levels});
  return design::sweep_csv(m, grid, designs, measure, true);
}

// optimize.json of the best design within the bounds `vary` (name, lower, upper) and the budget `sum`
// ("P1+P2+...=S", or empty).
std::string optimize(const std::string& name,
                     const std::vector<std::tuple<std::string, double, double>>& vary,
                     const std::string& maximize, const std::string& sum, int levels) {
  const MechanismModel& m = find_mechanism(name);
  std::vector<design::Variable> variables;
  std::map<std::string, double> check;
  for (const auto& [variable, lower, upper] : vary) {
    if (!(lower < upper))
      throw py::value_error("the bounds of '" + variable + "' must be LO < HI, with finite numbers");
    variables.push_back({variable, lower, upper});
    check[variable] = lower;
  }
  if (variables.empty()) throw py::value_error("vary names no parameter");
  std::optional<design::Budget> budget;
  if (!sum.empty()) {
    budget = design::parse_budget(sum);
    for (const std::string& n : budget->names) check.emplace(n, 0.0);
  }
  m.parameters(check);
  jobs::require_design(m);
  const design::Measure measure = design::measure_of(m);
  if (!maximize.empty() && maximize != design::to_string(measure)) {
    throw jobs::UsageError(
        "'" + name + "' has " + std::to_string(m.sizes().outputs) + " outputs: its workspace has " +
        (measure == design::Measure::kArea ? "an area" : "a volume") + ", not " + maximize);
  }
  py::gil_scoped_release unlocked;
  const design::Optimum best = design::maximise(m, measure, variables, budget, {levels});
  return design::optimize_json(m, measure, variables, best, sum).dump(1) + "\n";
}

}  // namespace

}  // namespace frontier::python

PYBIND11_MODULE(_frontier, module) {
  namespace fp = frontier::python;
  module.doc() = "Frontier's engine: the jobs of the frontier command line, returning its documents";
  module.attr("__version__") = frontier::cli::kVersion;
  // Errors carry the command line's messages: a mechanism or parameter problem, and arguments that do not
  // apply to the mechanism (the command line's exit codes 3 and 2).
  py::register_exception<frontier::MechanismError>(module, "MechanismError", PyExc_RuntimeError);
  py::register_exception<frontier::jobs::UsageError>(module, "UsageError", PyExc_ValueError);

  // The options every computing job shares (cli/jobs): zero means the mechanism's own value.
  using Options = frontier::jobs::Options;
  py::class_<Options>(module, "Options")
      .def(py::init<>())
      .def_readwrite("parameters", &Options::parameters)
      .def_readwrite("order", &Options::order)
      .def_readwrite("tolerance", &Options::tolerance)
      .def_readwrite("seeds", &Options::seeds)
      .def_readwrite("jobs", &Options::jobs)
      .def_readwrite("sensitivities", &Options::sensitivities);

  module.def("mechanisms", &fp::mechanism_names, "The names of the mechanisms compiled in");
  module.def("describe", &fp::describe, py::arg("name"));
  module.def("boundary", &fp::boundary, py::arg("name"), py::arg("args"));
  module.def("slices", &fp::slices, py::arg("name"), py::arg("args"), py::arg("z"), py::arg("phi"),
             py::arg("count"));
  module.def("surface", &fp::surface, py::arg("name"), py::arg("args"), py::arg("levels"), py::arg("kind"),
             py::arg("mesh_tolerance"));
  module.def("sweep", &fp::sweep, py::arg("name"), py::arg("axes"), py::arg("levels"), py::arg("jobs"),
             py::arg("shard_index"), py::arg("shard_count"));
  module.def("optimize", &fp::optimize, py::arg("name"), py::arg("vary"), py::arg("maximize"), py::arg("sum"),
             py::arg("levels"));
}
