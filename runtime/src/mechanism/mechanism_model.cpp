// MechanismModel: the checks of a mechanism's declarations, its boundary system and its identity map.
#include "frontier/mechanism_model.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

namespace frontier {

namespace {

std::string count(int n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); }

}  // namespace

const char* to_string(Singularity kind) { return kind == Singularity::kSerial ? "serial" : "parallel"; }

MechanismModel::MechanismModel(std::string name, std::string source, MechanismSpec spec, Sizes sizes,
                               System serial, System parallel, Loop loop, LoopJacobian loop_jacobian)
    : name_(std::move(name)),
      source_(std::move(source)),
      spec_(std::move(spec)),
      sizes_(sizes),
      serial_(std::move(serial)),
      parallel_(std::move(parallel)),
      loop_(std::move(loop)),
      loop_jacobian_(std::move(loop_jacobian)) {
  const std::string where = source_ + ": mechanism '" + name_ + "': ";
  std::vector<std::string> problems;
  if (!serial_ && !parallel_) problems.push_back("neither a serial nor a parallel system was generated");
  if (!spec_.start.empty() && !serial_) {
    problems.push_back(
        "a start point is declared, but the serial (WRT v) system it belongs to is not generated");
  }
  if (static_cast<int>(spec_.outputs.size()) != sizes_.outputs) {
    problems.push_back("describe() names " + count(static_cast<int>(spec_.outputs.size()), "output") +
                       " but ResidualW's u has " + std::to_string(sizes_.outputs));
  }
  if (static_cast<int>(spec_.joints.size()) != sizes_.inputs) {
    problems.push_back("describe() declares " + count(static_cast<int>(spec_.joints.size()), "joint") +
                       " but ResidualW's v has " + std::to_string(sizes_.inputs));
  }
  if (static_cast<int>(spec_.parameters.size()) != sizes_.parameters) {
    problems.push_back("describe() declares " +
                       count(static_cast<int>(spec_.parameters.size()), "parameter") +
                       " but ResidualW takes " + std::to_string(sizes_.parameters));
  }
  for (const Joint& j : spec_.joints) {
    if (j.limited && !(std::isfinite(j.lower) && std::isfinite(j.upper) && j.lower < j.upper)) {
      problems.push_back("joint '" + j.name + "' has the range [" + std::to_string(j.lower) + ", " +
                         std::to_string(j.upper) + "]; a limited joint needs finite lower < upper");
    }
  }
  for (std::size_t i = 0; i < spec_.parameters.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (spec_.parameters[i].name == spec_.parameters[k].name) {
        problems.push_back("parameter '" + spec_.parameters[i].name + "' is declared twice");
      }
    }
    if (!std::isfinite(spec_.parameters[i].value)) {
      problems.push_back("parameter '" + spec_.parameters[i].name + "' has a default that is not finite");
    }
  }
  if (!spec_.start.empty() && static_cast<int>(spec_.start.size()) != unknowns()) {
    problems.push_back("the start point has " + std::to_string(spec_.start.size()) +
                       " values but U = (u, v, xi) has " + std::to_string(unknowns()));
  }
  if (spec_.order < 1 || spec_.order > 60) {
    problems.push_back("order " + std::to_string(spec_.order) + " is outside 1..60");
  }
  if (!(spec_.tolerance > 0 && spec_.tolerance < 1)) problems.push_back("the tolerance must be in (0, 1)");
  if (!problems.empty()) {
    std::string message = where + "inconsistent declarations:";
    for (const std::string& p : problems) message += "\n  - " + p;
    throw MechanismError(message);
  }
}

std::vector<double> MechanismModel::parameters(const std::map<std::string, double>& overrides) const {
  std::vector<double> values;
  for (const Parameter& p : spec_.parameters) values.push_back(p.value);
  for (const auto& [key, value] : overrides) {
    std::size_t i = 0;
    while (i < spec_.parameters.size() && spec_.parameters[i].name != key) ++i;
    if (i == spec_.parameters.size()) {
      std::string known;
      for (const Parameter& p : spec_.parameters) known += (known.empty() ? "" : ", ") + p.name;
      throw MechanismError("mechanism '" + name_ + "' has no parameter '" + key + "'" +
                           (known.empty() ? std::string(" (it has none)") : "; its parameters are " + known));
    }
    if (!std::isfinite(value)) {
      throw MechanismError("parameter '" + key + "' must be a finite number");
    }
    values[i] = value;
  }
  return values;
}

bool MechanismModel::has(Singularity kind) const {
  const bool degenerate = kind == Singularity::kParallel && sizes_.equations > sizes_.outputs;
  return static_cast<bool>(system(kind)) && !degenerate;
}

void MechanismModel::require(Singularity kind) const {
  if (!system(kind)) {
    throw MechanismError("'" + name_ + "' has no " + to_string(kind) + "-singularity system: add it with " +
                         "add_workspace_mechanism(... WRT " + (kind == Singularity::kSerial ? "v" : "u") +
                         ")");
  }
  if (!has(kind)) {
    throw MechanismError("'" + name_ + "' has more loop equations (" + std::to_string(sizes_.equations) +
                         ") than outputs (" + std::to_string(sizes_.outputs) +
                         "): R_u^T xi = 0 holds at every configuration, so its parallel singularities are "
                         "not the solutions of that system");
  }
}

int MechanismModel::dimension(Singularity kind) const {
  return (kind == Singularity::kSerial ? sizes_.outputs : sizes_.inputs) - 1;
}

const MechanismModel::System& MechanismModel::checked_system(const std::vector<double>& parameters,
                                                             const std::vector<Slice>& slices,
                                                             Singularity kind) const {
  require(kind);
  const System& system = this->system(kind);
  if (dimension(kind) != 1 + static_cast<int>(slices.size())) {
    throw MechanismError(
        "the " + std::string(to_string(kind)) + "-singularity system of '" + name_ +
        "' has solutions of dimension " + std::to_string(dimension(kind)) + "; " +
        std::to_string(slices.size()) + " slice equation(s) do not cut it into curves" +
        (dimension(kind) == 2 ? " (its solutions are surfaces: use slices or a surface)" : ""));
  }
  if (static_cast<int>(parameters.size()) != sizes_.parameters) {
    throw MechanismError("'" + name_ + "' takes " + count(sizes_.parameters, "parameter") + ", got " +
                         std::to_string(parameters.size()));
  }
  for (const Slice& s : slices) {
    if (s.a.size() != sizes_.outputs)
      throw MechanismError("a slice equation must have one coefficient per output");
  }
  return system;
}

Residual MechanismModel::boundary(const std::vector<double>& parameters, const std::vector<Slice>& slices,
                                  Singularity kind) const {
  const System& system = checked_system(parameters, slices, kind);
  const int directions = kind == Singularity::kParallel ? sizes_.outputs : sizes_.inputs;
  const int base = sizes_.equations + directions + 1;
  const int n = unknowns();
  const int nu = sizes_.outputs;
  // The slice equations a·u - c, appended after the boundary system, on either scalar type.
  auto append_slices = [slices, base, nu](const auto* U, auto* R) {
    for (std::size_t k = 0; k < slices.size(); ++k) {
      std::decay_t<decltype(U[0])> r = -slices[k].c;
      for (int i = 0; i < nu; ++i) r += slices[k].a[i] * U[i];
      R[base + static_cast<int>(k)] = r;
    }
  };
  auto value = [f = system.value, parameters, append_slices](const double* U, double* R) {
    f(U, parameters.data(), R);
    append_slices(U, R);
  };
  auto series = [f = system.series, parameters, append_slices](const Taylor* U, Taylor* R) {
    f(U, parameters.data(), R);
    append_slices(U, R);
  };
  Residual::JacobianFn jacobian;
  if (system.jacobian) {
    const int m = n - 1;
    jacobian = [f = system.jacobian, parameters, slices, base, nu, n, m](const double* U, double* R,
                                                                         double* J) {
      f(U, parameters.data(), R, J, m);
      for (std::size_t k = 0; k < slices.size(); ++k) {
        const int row = base + static_cast<int>(k);
        R[row] = -slices[k].c;
        for (int j = 0; j < n; ++j) J[row + m * j] = j < nu ? slices[k].a[j] : 0.0;
        for (int i = 0; i < nu; ++i) R[row] += slices[k].a[i] * U[i];
      }
    };
  }
  return Residual(n, value, series, std::move(jacobian));
}

Eigen::MatrixXd MechanismModel::boundary_parameter_jacobian(const std::vector<double>& parameters,
                                                            const std::vector<Slice>& slices,
                                                            Singularity kind,
                                                            const Eigen::VectorXd& U) const {
  const System& system = checked_system(parameters, slices, kind);
  const int rows = unknowns() - 1, np = sizes_.parameters;  // the equations of boundary()
  Eigen::MatrixXd Rp = Eigen::MatrixXd::Zero(rows, np);
  if (np == 0) return Rp;
  if (system.parameter_jacobian) {
    system.parameter_jacobian(U.data(), parameters.data(), Rp.data(), rows);
    return Rp;
  }
  // More parameters than a Jet holds: central differences, with a relative step that balances their
  // truncation (h^2) against rounding (eps / h).
  for (int k = 0; k < np; ++k) {
    std::vector<double> up = parameters, down = parameters;
    const double h = 1e-6 * std::max(1.0, std::fabs(parameters[static_cast<std::size_t>(k)]));
    up[static_cast<std::size_t>(k)] += h;
    down[static_cast<std::size_t>(k)] -= h;
    Rp.col(k) = (boundary(up, slices, kind)(U) - boundary(down, slices, kind)(U)) / (2 * h);
  }
  return Rp;
}

std::function<void(const double*, const double*, double*)> MechanismModel::loop(
    const std::vector<double>& parameters) const {
  return [f = loop_, parameters](const double* u, const double* v, double* RW) {
    f(u, v, parameters.data(), RW);
  };
}

std::function<void(const double*, const double*, double*, double*)> MechanismModel::loop_jacobian(
    const std::vector<double>& parameters) const {
  if (!loop_jacobian_) return {};
  return [f = loop_jacobian_, parameters](const double* u, const double* v, double* RW, double* Rv) {
    f(u, v, parameters.data(), RW, Rv);
  };
}

Eigen::VectorXd MechanismModel::joint_coordinates(const Eigen::VectorXd& v) const {
  Eigen::VectorXd theta(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const Joint& j = spec_.joints[static_cast<std::size_t>(i)];
    theta[i] = j.limited ? 0.5 * (j.lower + j.upper) + 0.5 * (j.upper - j.lower) * std::sin(v[i]) : v[i];
  }
  return theta;
}

Eigen::VectorXd MechanismModel::identity(const Eigen::VectorXd& U) const {
  const int nu = sizes_.outputs, nv = sizes_.inputs, ne = sizes_.equations;
  int free_joints = 0;
  for (const Joint& j : spec_.joints) free_joints += j.limited ? 0 : 1;
  Eigen::VectorXd id(nu + nv + free_joints + ne * (ne + 1) / 2);
  id.head(nu) = U.head(nu);
  int k = nu;
  for (int i = 0; i < nv; ++i) {
    const Joint& j = spec_.joints[static_cast<std::size_t>(i)];
    const double v = U[nu + i];
    if (j.limited) {
      // θ scaled to the unit range, so that every joint weighs the same in identity distances.
      id[k++] = std::sin(v);
    } else {
      id[k++] = std::cos(v);
      id[k++] = std::sin(v);
    }
  }
  for (int a = 0; a < ne; ++a) {
    for (int b = a; b < ne; ++b) id[k++] = U[nu + nv + a] * U[nu + nv + b];
  }
  return id;
}

Eigen::VectorXd MechanismModel::configuration(const Eigen::VectorXd& U) const {
  // u and v themselves, not θ(v): at a joint limit θ is stationary in v, and a direction that moves the
  // joint off its limit must still count as moving the configuration.
  return U.head(sizes_.outputs + sizes_.inputs);
}

Box MechanismModel::box(double margin) const {
  const int n = unknowns();
  Box box{Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity()),
          Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity())};
  for (int i = 0; i < sizes_.inputs; ++i) {
    if (!spec_.joints[static_cast<std::size_t>(i)].limited) continue;
    box.lower[sizes_.outputs + i] = -M_PI / 2 - margin;
    box.upper[sizes_.outputs + i] = M_PI / 2 + margin;
  }
  return box;
}

Eigen::VectorXd MechanismModel::periods() const {
  Eigen::VectorXd T = Eigen::VectorXd::Zero(unknowns());
  for (int i = 0; i < sizes_.inputs; ++i) {
    if (!spec_.joints[static_cast<std::size_t>(i)].limited) T[sizes_.outputs + i] = 2 * M_PI;
  }
  return T;
}

std::vector<std::string> MechanismModel::unknown_names() const {
  std::vector<std::string> names = spec_.outputs;
  for (const Joint& j : spec_.joints) names.push_back("v_" + j.name);
  for (int i = 0; i < sizes_.equations; ++i) names.push_back("xi" + std::to_string(i + 1));
  return names;
}

std::vector<std::string> MechanismModel::equation_names(Singularity kind) const {
  std::vector<std::string> names;
  for (int i = 0; i < sizes_.equations; ++i) names.push_back("RW[" + std::to_string(i) + "]");
  if (kind == Singularity::kParallel) {
    for (const std::string& o : spec_.outputs) names.push_back("(R_u^T xi)_" + o);
  } else {
    for (const Joint& j : spec_.joints) names.push_back("(R_v^T xi)_" + j.name);
  }
  names.push_back("xi.xi - 1");
  return names;
}

Eigen::VectorXd MechanismModel::checked_start(const std::vector<double>& parameters, double tolerance) const {
  if (spec_.start.empty()) throw MechanismError("mechanism '" + name_ + "' declares no start point");
  const Eigen::VectorXd U = Eigen::Map<const Eigen::VectorXd>(spec_.start.data(), unknowns());
  const int equations = static_cast<int>(equation_names().size());
  Eigen::VectorXd R(equations);
  serial_.value(U.data(), parameters.data(), R.data());
  Eigen::Index worst = 0;
  const double norm = R.cwiseAbs().maxCoeff(&worst);
  if (!(norm <= tolerance)) {
    std::ostringstream out;
    out << source_ << ": mechanism '" << name_ << "': the start point does not solve the boundary system: |"
        << equation_names()[static_cast<std::size_t>(worst)] << "| = " << norm << " > " << tolerance
        << ". Give a point (u, v, xi) on the boundary in describe(), or none to have one found from samples.";
    throw MechanismError(out.str());
  }
  return U;
}

double MechanismModel::start_residual(const std::vector<double>& parameters) const {
  if (spec_.start.empty() || !serial_) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd U = Eigen::Map<const Eigen::VectorXd>(spec_.start.data(), unknowns());
  Eigen::VectorXd R(static_cast<Eigen::Index>(equation_names().size()));
  serial_.value(U.data(), parameters.data(), R.data());
  return R.lpNorm<Eigen::Infinity>();
}

}  // namespace frontier
