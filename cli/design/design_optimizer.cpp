// Design optimisation with NLopt's SLSQP: the area or the volume and its gradient at each design the
// optimiser asks for.
#include "design/design_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlopt.hpp>
#include <stdexcept>

#include "number_text.hpp"
#include "version.hpp"

namespace frontier::design {

namespace {

// What the objective needs between the optimiser's calls.
struct Problem {
  const MechanismModel& mechanism;
  Measure measure;
  const MeasureOptions& options;
  const std::vector<Variable>& variables;
  std::vector<std::size_t> indices;  // of the variables among the mechanism's parameters
  Optimum& out;
  std::string failure;  // the first design that could not be computed
};

std::size_t parameter_index(const MechanismModel& m, const std::string& name) {
  const auto& ps = m.spec().parameters;
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (ps[k].name == name) return k;
  throw MechanismError("mechanism '" + m.name() + "' has no parameter '" + name + "'");
}

// The measure at x and, when asked, its gradient in the variables. NLopt minimises, so both change sign.
double negative_measure(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  std::map<std::string, double> parameters;
  for (std::size_t k = 0; k < x.size(); ++k) parameters[p.variables[k].name] = x[k];
  const Measured m = measure_design(p.mechanism, parameters, p.measure, p.options);
  ++p.out.iterations;
  if (m.status != "ok") {
    p.failure = "the design at the optimiser's evaluation " + std::to_string(p.out.iterations) + " is " +
                m.status + ": " + m.message;
    throw nlopt::forced_stop();
  }
  p.out.history.push_back(Evaluation{x, m.value});
  if (!gradient.empty()) {
    for (std::size_t k = 0; k < x.size(); ++k) gradient[k] = -m.gradient[p.indices[k]];
  }
  p.out.values = x;  // the last design computed: the optimum once the optimiser stops there
  p.out.value = m.value;
  p.out.gradient = m.gradient;
  return -m.value;
}

// The budget's equality constraint: sum of the variables it names plus the fixed ones, minus the total.
struct BudgetTerms {
  std::vector<double> weights;  // 1 for a variable in the budget
  double offset = 0;            // the fixed parameters' share, minus the total
};

double budget_excess(const BudgetTerms& t, const std::vector<double>& x) {
  double sum = t.offset;
  for (std::size_t k = 0; k < x.size(); ++k) sum += t.weights[k] * x[k];
  return sum;
}

double budget_residual(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  const BudgetTerms& t = *static_cast<const BudgetTerms*>(data);
  if (!gradient.empty()) gradient = t.weights;
  return budget_excess(t, x);
}

BudgetTerms budget_terms(const MechanismModel& m, const std::vector<Variable>& variables,
                         const Budget& budget) {
  BudgetTerms t{std::vector<double>(variables.size(), 0.0), -budget.total};
  const std::vector<double> defaults = m.parameters({});
  for (const std::string& name : budget.names) {
    const auto v =
        std::find_if(variables.begin(), variables.end(), [&](const Variable& x) { return x.name == name; });
    if (v != variables.end()) {
      t.weights[static_cast<std::size_t>(v - variables.begin())] = 1.0;
    } else {
      t.offset += defaults[parameter_index(m, name)];
    }
  }
  return t;
}

// The middle of the bounds, moved along the budget's variables onto the budget (within their bounds).
std::vector<double> starting_point(const std::vector<Variable>& variables, const BudgetTerms* budget) {
  std::vector<double> x;
  for (const Variable& v : variables) x.push_back(0.5 * (v.lower + v.upper));
  if (!budget) return x;
  double sum = budget->offset, count = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sum += budget->weights[k] * x[k], count += budget->weights[k];
  for (std::size_t k = 0; k < x.size() && count > 0; ++k) {
    if (budget->weights[k] > 0) x[k] = std::clamp(x[k] - sum / count, variables[k].lower, variables[k].upper);
  }
  return x;
}

// The evaluation of largest value whose variables keep the budget (to rounding), or `fallback`.
std::vector<double> best_feasible(const std::vector<Evaluation>& history, const BudgetTerms* budget,
                                  const std::vector<double>& fallback) {
  const Evaluation* best = nullptr;
  for (const Evaluation& e : history) {
    if (budget && std::abs(budget_excess(*budget, e.values)) > 1e-9 * std::max(1.0, std::abs(budget->offset)))
      continue;
    if (!best || e.value > best->value) best = &e;
  }
  return best ? best->values : fallback;
}

std::string stop_reason(nlopt::result r, Measure measure) {
  switch (r) {
    case nlopt::XTOL_REACHED:
      return "the variables changed by less than the tolerance";
    case nlopt::FTOL_REACHED:
      return "the " + to_string(measure) + " changed by less than the tolerance";
    case nlopt::MAXEVAL_REACHED:
      return "stopped at the evaluation limit";
    default:
      return "converged (NLopt result " + std::to_string(static_cast<int>(r)) + ")";
  }
}

}  // namespace

Variable parse_variable(const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':');
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos || colon < eq)
    throw std::invalid_argument("--vary: '" + text + "' is not of the form P=LO:HI");
  Variable v{text.substr(0, eq), cli::parse_finite(text.substr(eq + 1, colon - eq - 1), "--vary"),
             cli::parse_finite(text.substr(colon + 1), "--vary")};
  if (!(v.lower < v.upper)) throw std::invalid_argument("--vary " + v.name + ": LO must be below HI");
  return v;
}

Budget parse_budget(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--sum: '" + text + "' is not P1+P2=S");
  Budget b;
  const std::string names = text.substr(0, eq);
  for (std::size_t begin = 0, end; begin <= names.size(); begin = end + 1) {
    end = std::min(names.find('+', begin), names.size());
    if (end == begin) throw std::invalid_argument("--sum: an empty name in '" + text + "'");
    b.names.push_back(names.substr(begin, end - begin));
  }
  b.total = cli::parse_finite(text.substr(eq + 1), "--sum");
  return b;
}

Optimum maximise(const MechanismModel& mechanism, Measure measure, const std::vector<Variable>& variables,
                 const std::optional<Budget>& budget, const MeasureOptions& options, double x_tolerance,
                 int max_evaluations) {
  Optimum out;
  Problem problem{mechanism, measure, options, variables, {}, out, {}};
  for (const Variable& v : variables) problem.indices.push_back(parameter_index(mechanism, v.name));
  std::optional<BudgetTerms> terms;
  if (budget) terms = budget_terms(mechanism, variables, *budget);

  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(variables.size()));
  std::vector<double> lower, upper;
  for (const Variable& v : variables) lower.push_back(v.lower), upper.push_back(v.upper);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(negative_measure, &problem);
  if (terms) opt.add_equality_constraint(budget_residual, &*terms, 1e-12);
  opt.set_xtol_rel(x_tolerance);
  opt.set_maxeval(max_evaluations);
  std::vector<double> x = starting_point(variables, terms ? &*terms : nullptr);
  double value = 0;
  std::string stopped;
  try {
    stopped = stop_reason(opt.optimize(x, value), measure);
  } catch (const nlopt::roundoff_limited&) {
    // SLSQP stops so where no step is left to take (at a vertex of the bounds and the budget, say), and
    // hands back a point that need not be the best it evaluated: the best that keeps the budget is taken.
    x = best_feasible(out.history, terms ? &*terms : nullptr, x);
    stopped = "roundoff errors limited further progress (the best design evaluated is kept)";
  } catch (const nlopt::forced_stop&) {
    out.complete = false;
    out.status = problem.failure;
    return out;
  } catch (const std::exception& e) {
    out.complete = false;
    out.status = std::string("the optimiser failed: ") + e.what();
    return out;
  }
  out.status = stopped;
  // The optimiser's answer need not be the last point it evaluated (a line search may end past it).
  if (x != out.values) {
    try {
      std::vector<double> gradient;
      negative_measure(x, gradient, &problem);
    } catch (const nlopt::forced_stop&) {
      out.complete = false;
      out.status = problem.failure;
    }
  }
  return out;
}

nlohmann::json optimize_json(const MechanismModel& mechanism, Measure measure,
                             const std::vector<Variable>& variables, const Optimum& best,
                             const std::string& budget_text) {
  const std::string what = to_string(measure);
  nlohmann::json parameters = nlohmann::json::object(), sensitivities = nlohmann::json::object(),
                 history = nlohmann::json::array();
  for (std::size_t k = 0; k < best.values.size(); ++k) parameters[variables[k].name] = best.values[k];
  for (std::size_t k = 0; k < best.gradient.size(); ++k)
    sensitivities[mechanism.spec().parameters[k].name] = best.gradient[k];
  for (const auto& e : best.history) {
    nlohmann::json at = nlohmann::json::object();
    for (std::size_t k = 0; k < e.values.size(); ++k) at[variables[k].name] = e.values[k];
    history.push_back({{"parameters", at}, {what, e.value}});
  }
  nlohmann::json doc;
  doc["frontier"] = cli::kVersion;
  doc["mechanism"] = mechanism.name();
  doc["maximize"] = what;
  doc["parameters"] = parameters;
  doc[what] = best.value;
  doc["sensitivities"] = sensitivities;
  doc["iterations"] = best.iterations;
  doc["history"] = history;
  doc["status"] = best.status;
  doc["complete"] = best.complete;
  if (!budget_text.empty()) doc["budget"] = budget_text;
  return doc;
}

}  // namespace frontier::design
