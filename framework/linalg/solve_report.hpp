#pragma once
// What one linear solve did: solver, iterations, the residual measured after the solve, and
// the time spent. Identical on every rank (all figures are global reductions).
#include <string>

namespace ispg {

struct SolveReport {
  /// "<solver name>: <krylov method> + <preconditioner>", e.g. "pressure: cg + muelu".
  std::string solver;
  /// Krylov iterations, summed over the refinement passes (see LinearSolver::solve).
  int iterations = 0;
  /// ||b - A x|| / ||b|| (2-norms), computed explicitly from the returned x, not Belos'
  /// recursively updated estimate.
  double relative_residual = 0.0;
  double tolerance = 0.0;
  /// relative_residual <= tolerance.
  bool converged = false;
  /// The preconditioner of the previous solve was refreshed instead of built from scratch
  /// (same graph, reuse_preconditioner true).
  bool preconditioner_reused = false;
  /// Wall time of the preconditioner setup (or refresh), max over ranks.
  double setup_seconds = 0.0;
  /// Wall time of the whole solve() call including setup, max over ranks.
  double seconds = 0.0;

  /// One log line, e.g. "pressure: cg + muelu converged: 12 iterations, relative residual
  /// 3.1e-09 <= tolerance 1e-08; setup 0.021 s (reused), total 0.05 s".
  std::string to_string() const;
};

}  // namespace ispg
