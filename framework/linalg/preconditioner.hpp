#pragma once
// INTERNAL to framework/linalg (pulls in Tpetra through tpetra_backend.hpp): builds the
// MueLu or Ifpack2 preconditioner chosen in LinearSolverSettings, and refreshes it instead of
// rebuilding it when the matrix keeps its graph.
#include <cstdint>
#include <memory>
#include <string>

#include "framework/linalg/solver_parameters.hpp"
#include "framework/linalg/tpetra_backend.hpp"

namespace ispg::linalg_detail {

/// Checks the muelu/ifpack2 sublists against MueLu's master list / Ifpack2's own validation
/// without a matrix, so a misspelt name fails when the solver is created, not at the first
/// solve. Throws ispg::Error naming the solver (`where`) and the parameter.
void check_preconditioner_parameters(const std::string& where, const LinearSolverSettings& settings);

/// The MueLu list actually used: the user's muelu sublist plus the framework's defaults for
/// the keys the user did not set (see the comment in preconditioner.cpp for why).
Teuchos::ParameterList effective_muelu_parameters(const LinearSolverSettings& settings, bool have_coordinates);

/// The Ifpack2 list actually used for preconditioner "ifpack2_ilut" / "ifpack2_relaxation".
Teuchos::ParameterList effective_ifpack2_parameters(const LinearSolverSettings& settings);

class Preconditioner {
 public:
  Preconditioner(std::string where, const LinearSolverSettings& settings);
  ~Preconditioner();

  struct Update {
    Teuchos::RCP<TpetraOperator> op;  // null for preconditioner "none"
    bool reused = false;
  };
  /// Sets up the preconditioner for `matrix`, or refreshes the previous one when reuse is on
  /// and `graph_version` and the matrix object are those of the previous call.
  /// `coordinates` (3 columns on the row map, may be null) feed MueLu's repartitioning.
  Update update(const Teuchos::RCP<TpetraMatrix>& matrix, std::uint64_t graph_version,
                const Teuchos::RCP<TpetraMultiVector>& coordinates);
  /// Forgets the current setup; the next update() builds from scratch.
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ispg::linalg_detail
