// Design optimisation: the parameters, within bounds and an optional budget on a sum of them, that give the
// largest workspace area or volume, with its gradient from the boundary (design_measure.hpp) and NLopt's
// SLSQP.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "design/design_measure.hpp"
#include "frontier/mechanism_model.hpp"

namespace frontier::design {

/// A parameter the optimiser may change, within [lower, upper].
struct Variable {
  std::string name;
  double lower = 0, upper = 0;
};
/// "P=LO:HI". Throws std::invalid_argument with what is wrong.
Variable parse_variable(const std::string& text);

/// sum of the named parameters = total (the paper's "large workspace for its size").
struct Budget {
  std::vector<std::string> names;
  double total = 0;
};
/// "P1+P2+...=S". Throws std::invalid_argument with what is wrong.
Budget parse_budget(const std::string& text);

/// One evaluation of the objective, in the order the optimiser asked for them.
struct Evaluation {
  std::vector<double> values;  // of the variables
  double value = 0;            // the area or the volume
};

struct Optimum {
  std::vector<double> values;    // of the variables, at the optimum
  double value = 0;              // the area or the volume there
  std::vector<double> gradient;  // d value / d p for every parameter of the mechanism, at the optimum
  int iterations = 0;            // evaluations of the area and its gradient
  std::vector<Evaluation> history;
  std::string status;    // why the optimiser stopped
  bool complete = true;  // false when a design on the way could not be computed (then `status` says)
};

/// Maximises `measure` of `mechanism` (the planar workspace's area, or the spatial workspace's volume) over
/// `variables` (the others keep their defaults), subject to `budget` when given (its names must be
/// variables or fixed parameters), from the middle of the bounds moved onto the budget. Stops when a step
/// changes the variables by less than `x_tolerance` relative, or after `max_evaluations`.
Optimum maximise(const MechanismModel& mechanism, Measure measure, const std::vector<Variable>& variables,
                 const std::optional<Budget>& budget, const MeasureOptions& options = {},
                 double x_tolerance = 1e-8, int max_evaluations = 200);

/// optimize.json: the optimum's `parameters`, the measure, `sensitivities` (every parameter), `iterations`,
/// `history`, `status`, `complete`, and the `budget` as given (`budget_text`, left out when empty).
nlohmann::json optimize_json(const MechanismModel& mechanism, Measure measure,
                             const std::vector<Variable>& variables, const Optimum& best,
                             const std::string& budget_text);

}  // namespace frontier::design
