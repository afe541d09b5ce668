#pragma once
// A configured linear solver: a Belos Krylov method (cg, gmres, bicgstab) with a MueLu or
// Ifpack2 preconditioner, built from the solver sublist of a case file. Belos, MueLu and
// Ifpack2 stay in linear_solver.cpp / preconditioner.cpp.
//
//   Teuchos::ParameterList p;  p.set("solver", "gmres"); p.set("preconditioner", "muelu");
//   ispg::LinearSolver pressure("pressure", p);          // validates p (ispg::Error on a typo)
//   ispg::SolveReport r = pressure.solve(A, b, x);        // x: initial guess in, solution out
//   log(r.to_string());
#include <memory>
#include <string>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/linalg/distributed_matrix.hpp"
#include "framework/linalg/solve_report.hpp"

// Declared only: a file that builds or reads parameter lists includes
// <Teuchos_ParameterList.hpp> (or framework/linalg/solver_parameters.hpp) itself, and this
// header stays cheap for the physics modules that only solve.
namespace Teuchos {
class ParameterList;
}

namespace ispg {

struct LinearSolverSettings;  // framework/linalg/solver_parameters.hpp

class LinearSolver {
 public:
  /// `name` labels reports and messages (e.g. "pressure"). `params` is validated against
  /// valid_parameters(); the muelu/ifpack2 sublists are checked against MueLu's / Ifpack2's
  /// names. Throws ispg::Error naming the key and the valid choices.
  LinearSolver(const std::string& name, const Teuchos::ParameterList& params);
  ~LinearSolver();
  LinearSolver(LinearSolver&&) noexcept;
  LinearSolver& operator=(LinearSolver&&) noexcept;
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Every key: type, default, valid values and one sentence of documentation.
  static Teuchos::ParameterList valid_parameters();

  /// Solves A x = b (collective). b and x hold owned entries in the order of
  /// A.owned_rows(); x is the initial guess on entry. When A has the graph of the previous
  /// call and reuse_preconditioner is on, the preconditioner is refreshed, not rebuilt
  /// (report.preconditioner_reused). If Belos stops on its own residual estimate while the
  /// explicit residual is still above the tolerance, the solve restarts from the current x
  /// (at most twice, within max_iterations). A solve that does not converge returns its
  /// report (converged false), or throws ispg::Error with that report if throw_on_failure.
  SolveReport solve(const DistributedMatrix& A, const std::vector<double>& b, std::vector<double>& x);

  /// Owned particle positions, in the order of the matrix's owned rows; MueLu uses them to
  /// repartition coarse levels (Zoltan2). Takes effect at the next full setup.
  void set_coordinates(const std::vector<Vec3>& owned_positions);

  /// Drops the preconditioner so the next solve sets it up from scratch.
  void reset_preconditioner();

  const std::string& name() const;
  const LinearSolverSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ispg
