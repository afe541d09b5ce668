#include "framework/linalg/solver_parameters.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <limits>
#include <sstream>

#include "framework/core/error.hpp"

namespace ispg {

namespace {

const std::vector<std::string>& solver_choices() {
  static const std::vector<std::string> choices{"cg", "gmres", "bicgstab"};
  return choices;
}
const std::vector<std::string>& preconditioner_choices() {
  static const std::vector<std::string> choices{"muelu", "ifpack2_ilut", "ifpack2_relaxation", "none"};
  return choices;
}
const std::vector<std::string>& verbosity_choices() {
  static const std::vector<std::string> choices{"quiet", "summary", "iterations"};
  return choices;
}

Teuchos::RCP<const Teuchos::ParameterEntryValidator> choice_validator(
    const std::vector<std::string>& choices) {
  return Teuchos::rcp(new Teuchos::StringValidator(Teuchos::Array<std::string>(choices)));
}

template <class T>
Teuchos::RCP<const Teuchos::ParameterEntryValidator> range_validator(T min, T max) {
  return Teuchos::rcp(new Teuchos::EnhancedNumberValidator<T>(min, max));
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_name(const std::string& given, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(given, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best_distance <= std::max<std::size_t>(2, given.size() / 3) ? best : std::string();
}

namespace {

std::string type_phrase(const Teuchos::ParameterEntry& entry) {
  if (entry.isList()) return "a sublist";
  if (entry.isType<double>()) return "a real number";
  if (entry.isType<int>()) return "an integer";
  if (entry.isType<bool>()) return "true or false";
  if (entry.isType<std::string>()) return "a string";
  return "a value of type " + entry.getAny().typeName();
}

std::string value_text(const Teuchos::ParameterEntry& entry) {
  if (entry.isList()) return "a sublist";
  std::ostringstream os;
  os << entry.getAny();
  return entry.isType<std::string>() ? "\"" + os.str() + "\"" : os.str();
}

/// Checks one key of `given` against `valid` and returns the (possibly int->double
/// converted) entry. `where` names the solver for the message.
void check_entry(const std::string& where, const std::string& key, Teuchos::ParameterList& given,
                 const Teuchos::ParameterList& valid) {
  if (!valid.isParameter(key)) {
    std::vector<std::string> keys;
    for (auto it = valid.begin(); it != valid.end(); ++it) keys.push_back(valid.name(it));
    const std::string guess = closest_name(key, keys);
    throw Error(where + ": unknown key '" + key + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                "; valid keys: " + join(keys));
  }
  const Teuchos::ParameterEntry& expected = valid.getEntry(key);
  Teuchos::ParameterEntry& entry = given.getEntry(key);
  // YAML writes `tolerance: 1` as an integer; a real number is meant.
  if (expected.isType<double>() && entry.isType<int>()) {
    given.set(key, static_cast<double>(Teuchos::getValue<int>(entry)));
  }
  const Teuchos::ParameterEntry& checked = given.getEntry(key);
  if (checked.isList() != expected.isList() ||
      (!expected.isList() && checked.getAny().type() != expected.getAny().type())) {
    const std::string default_text = expected.isList() ? "" : " (default " + value_text(expected) + ")";
    const std::string given_text = checked.isList() ? "a sublist" : type_phrase(checked) + " " + value_text(checked);
    throw Error(where + ": key '" + key + "' must be " + type_phrase(expected) + default_text + ", got " + given_text);
  }
  const auto validator = expected.validator();
  if (validator.is_null()) return;
  if (const auto choices = validator->validStringValues(); !choices.is_null()) {
    const std::string value = Teuchos::getValue<std::string>(checked);
    const std::vector<std::string> list(choices->begin(), choices->end());
    if (std::find(list.begin(), list.end(), value) == list.end()) {
      const std::string guess = closest_name(value, list);
      throw Error(where + ": key '" + key + "' has the invalid value \"" + value + "\"" +
                  (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)") + "; valid choices: " + join(list));
    }
    return;
  }
  try {
    validator->validate(checked, key, where);
  } catch (const std::exception&) {
    std::ostringstream range;
    if (auto d = Teuchos::rcp_dynamic_cast<const Teuchos::EnhancedNumberValidator<double>>(validator); !d.is_null())
      range << "between " << d->getMin() << " and " << d->getMax();
    else if (auto i = Teuchos::rcp_dynamic_cast<const Teuchos::EnhancedNumberValidator<int>>(validator); !i.is_null())
      range << "between " << i->getMin() << " and " << i->getMax();
    throw Error(where + ": key '" + key + "' has the invalid value " + value_text(checked) + "; it must be " +
                range.str());
  }
}

}  // namespace

Teuchos::ParameterList linear_solver_valid_parameters() {
  const LinearSolverSettings defaults;
  Teuchos::ParameterList valid("linear solver");
  valid.set("solver", defaults.solver,
            "Krylov method (Belos): cg (symmetric positive definite matrices), gmres (restarted), bicgstab.",
            choice_validator(solver_choices()));
  valid.set("preconditioner", defaults.preconditioner,
            "muelu: algebraic multigrid (smoothed aggregation); ifpack2_ilut: incomplete LU with threshold "
            "on each rank's rows; ifpack2_relaxation: symmetric Gauss-Seidel (or Jacobi via the ifpack2 "
            "sublist); none.",
            choice_validator(preconditioner_choices()));
  valid.set("tolerance", defaults.tolerance,
            "Convergence when the relative residual ||b-Ax||/||b|| (2-norm, checked explicitly) is below this.",
            range_validator<double>(1e-300, 1.0));
  valid.set("max_iterations", defaults.max_iterations, "Most Krylov iterations per solve, over all restarts.",
            range_validator<int>(1, 100000000));
  valid.set("restart", defaults.restart, "GMRES: Krylov vectors kept before a restart (Belos \"Num Blocks\").",
            range_validator<int>(1, 100000));
  valid.set("reuse_preconditioner", defaults.reuse_preconditioner,
            "When the matrix keeps its graph, refresh the preconditioner instead of rebuilding it (MueLu: keeps "
            "aggregates and prolongators, \"reuse: type\" RP; Ifpack2: numeric compute() only).");
  valid.set("throw_on_failure", defaults.throw_on_failure,
            "Throw ispg::Error when a solve does not reach the tolerance, instead of returning the report.");
  valid.set("verbosity", defaults.verbosity,
            "quiet: nothing; summary: Belos' final summary and MueLu's hierarchy; iterations: also every "
            "iteration's residual.",
            choice_validator(verbosity_choices()));
  valid.sublist("muelu", false,
                "Passed to MueLu with MueLu's own names (e.g. \"coarse: type\", \"smoother: type\", "
                "\"reuse: type\"); names are checked against MueLu's master list.");
  valid.sublist("ifpack2", false,
                "Passed to Ifpack2 (e.g. \"relaxation: type\", \"relaxation: sweeps\", \"fact: ilut level-of-fill\"); "
                "checked by Ifpack2.");
  return valid;
}

std::vector<std::string> linear_solver_choices(const std::string& key) {
  if (key == "solver") return solver_choices();
  if (key == "preconditioner") return preconditioner_choices();
  if (key == "verbosity") return verbosity_choices();
  throw Error("linear_solver_choices: key '" + key + "' has no fixed choices; keys with choices: solver, "
              "preconditioner, verbosity");
}

LinearSolverSettings parse_linear_solver_settings(const std::string& solver_name,
                                                  const Teuchos::ParameterList& params) {
  const std::string where = "linear solver '" + solver_name + "'";
  const Teuchos::ParameterList valid = linear_solver_valid_parameters();
  Teuchos::ParameterList given = params;
  std::vector<std::string> keys;
  for (auto it = given.begin(); it != given.end(); ++it) keys.push_back(given.name(it));
  for (const auto& key : keys) check_entry(where, key, given, valid);

  LinearSolverSettings s;
  s.solver = given.get("solver", s.solver);
  s.preconditioner = given.get("preconditioner", s.preconditioner);
  s.tolerance = given.get("tolerance", s.tolerance);
  s.max_iterations = given.get("max_iterations", s.max_iterations);
  s.restart = given.get("restart", s.restart);
  s.reuse_preconditioner = given.get("reuse_preconditioner", s.reuse_preconditioner);
  s.throw_on_failure = given.get("throw_on_failure", s.throw_on_failure);
  s.verbosity = given.get("verbosity", s.verbosity);
  if (given.isSublist("muelu")) s.muelu = given.sublist("muelu");
  if (given.isSublist("ifpack2")) s.ifpack2 = given.sublist("ifpack2");
  return s;
}

}  // namespace ispg
