#pragma once
// The parameters of one linear solver (the solver sublist of a case file), their types,
// defaults and documentation, and their validation. Plain Teuchos: no Tpetra/Belos here.
//
//   solver:               cg | gmres | bicgstab                          (default cg)
//   preconditioner:       muelu | ifpack2_ilut | ifpack2_relaxation | none (default muelu)
//   tolerance:            relative residual ||b-Ax||/||b||              (default 1e-8)
//   max_iterations, restart (GMRES), reuse_preconditioner, throw_on_failure, verbosity,
//   muelu:   sublist passed to MueLu (MueLu's own names, e.g. "coarse: type")
//   ifpack2: sublist passed to Ifpack2 (e.g. "relaxation: type", "fact: ilut level-of-fill")
#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace ispg {

struct LinearSolverSettings {
  std::string solver = "cg";
  std::string preconditioner = "muelu";
  double tolerance = 1e-8;
  int max_iterations = 1000;
  int restart = 50;
  bool reuse_preconditioner = true;
  bool throw_on_failure = false;
  std::string verbosity = "quiet";
  Teuchos::ParameterList muelu;
  Teuchos::ParameterList ifpack2;
};

/// Every key with its type, default, valid values and one sentence of documentation.
Teuchos::ParameterList linear_solver_valid_parameters();

/// The choices accepted for the string-valued key `key` (e.g. "solver").
std::vector<std::string> linear_solver_choices(const std::string& key);

/// The candidate closest to `given` when it is close enough to be a likely typo, else "";
/// for "did you mean" hints in error messages.
std::string closest_name(const std::string& given, const std::vector<std::string>& candidates);

/// Checks `params` against linear_solver_valid_parameters() and fills the defaults.
/// Throws ispg::Error naming the solver, the key, what was given and what is valid, for an
/// unknown key, a value of the wrong type, or a value outside the valid choices or range.
/// An integer is accepted where a real number is expected. The muelu/ifpack2 sublists are
/// copied unchecked here (the preconditioner layer checks them against MueLu/Ifpack2).
LinearSolverSettings parse_linear_solver_settings(const std::string& solver_name,
                                                  const Teuchos::ParameterList& params);

}  // namespace ispg
