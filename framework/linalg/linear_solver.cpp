#include "framework/linalg/linear_solver.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/core/error.hpp"
#include "framework/linalg/preconditioner.hpp"
#include "framework/linalg/solver_parameters.hpp"
#include "framework/linalg/tpetra_backend.hpp"

namespace ispg {

namespace {

using linalg_detail::TpetraMultiVector;
using linalg_detail::TpetraOperator;
using BelosProblem = Belos::LinearProblem<double, TpetraMultiVector, TpetraOperator>;
using BelosSolverFactory = Belos::SolverFactory<double, TpetraMultiVector, TpetraOperator>;

// Belos' canonical names (the Tpetra SolverFactory also accepts "CG"/"GMRES" as aliases).
std::string belos_name(const std::string& solver) {
  if (solver == "cg") return "PSEUDOBLOCK CG";
  if (solver == "gmres") return "PSEUDOBLOCK GMRES";
  return "BICGSTAB";
}

int belos_verbosity(const std::string& verbosity) {
  int v = Belos::Errors;
  if (verbosity != "quiet") v |= Belos::Warnings | Belos::FinalSummary;
  if (verbosity == "iterations") v |= Belos::StatusTestDetails;
  return v;
}

Teuchos::RCP<Teuchos::ParameterList> belos_parameters(const LinearSolverSettings& s, int max_iterations) {
  auto p = Teuchos::rcp(new Teuchos::ParameterList);
  p->set("Convergence Tolerance", s.tolerance);
  p->set("Maximum Iterations", max_iterations);
  // Scale by ||b|| so Belos' test matches the reported ||b-Ax||/||b|| (the Belos defaults
  // scale by the initial residual, which differs for a nonzero initial guess).
  p->set("Implicit Residual Scaling", std::string("Norm of RHS"));
  p->set("Verbosity", belos_verbosity(s.verbosity));
  p->set("Output Style", static_cast<int>(Belos::Brief));
  p->set("Output Frequency", s.verbosity == "iterations" ? 1 : -1);
  if (s.solver == "gmres") {
    p->set("Explicit Residual Scaling", std::string("Norm of RHS"));
    p->set("Num Blocks", s.restart);
    p->set("Maximum Restarts", max_iterations / s.restart + 1);
  }
  return p;
}

double max_over_ranks(MPI_Comm comm, double v) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}

}  // namespace

struct LinearSolver::Impl {
  std::string name;
  LinearSolverSettings settings;
  linalg_detail::Preconditioner preconditioner;
  std::vector<Vec3> coordinates;
  bool have_coordinates = false;  // set on every rank, also those owning no particles

  Impl(std::string n, LinearSolverSettings s)
      : name(std::move(n)), settings(std::move(s)), preconditioner("linear solver '" + name + "'", settings) {}

  std::string label() const { return name + ": " + settings.solver + " + " + settings.preconditioner; }

  Teuchos::RCP<TpetraMultiVector> coordinate_vector(const DistributedMatrix& A) const {
    if (!have_coordinates) return Teuchos::null;
    if (static_cast<int>(coordinates.size()) != A.owned_row_count()) {
      throw Error("linear solver '" + name + "': set_coordinates was given " + std::to_string(coordinates.size()) +
                  " positions but the matrix owns " + std::to_string(A.owned_row_count()) + " rows on this rank");
    }
    auto c = Teuchos::rcp(new TpetraMultiVector(linalg_detail::MatrixAccess::owned_map(A), 3));
    for (std::size_t d = 0; d < 3; ++d) {
      auto column = c->getDataNonConst(d);
      for (std::size_t i = 0; i < coordinates.size(); ++i) column[i] = coordinates[i][static_cast<int>(d)];
    }
    return c;
  }
};

LinearSolver::LinearSolver(const std::string& name, const Teuchos::ParameterList& params) {
  LinearSolverSettings settings = parse_linear_solver_settings(name, params);
  linalg_detail::check_preconditioner_parameters("linear solver '" + name + "'", settings);
  impl_ = std::make_unique<Impl>(name, std::move(settings));
}

LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

Teuchos::ParameterList LinearSolver::valid_parameters() { return linear_solver_valid_parameters(); }

void LinearSolver::set_coordinates(const std::vector<Vec3>& owned_positions) {
  impl_->coordinates = owned_positions;
  impl_->have_coordinates = true;
}

void LinearSolver::reset_preconditioner() { impl_->preconditioner.reset(); }
const std::string& LinearSolver::name() const { return impl_->name; }
const LinearSolverSettings& LinearSolver::settings() const { return impl_->settings; }

SolveReport LinearSolver::solve(const DistributedMatrix& A, const std::vector<double>& b, std::vector<double>& x) {
  Impl& s = *impl_;
  const LinearSolverSettings& cfg = s.settings;
  const double start = MPI_Wtime();
  const auto n = static_cast<std::size_t>(A.owned_row_count());
  if (b.size() != n || x.size() != n) {
    throw Error("linear solver '" + s.name + "': b has " + std::to_string(b.size()) + " and x " +
                std::to_string(x.size()) + " entries; the matrix owns " + std::to_string(n) +
                " rows on this rank (vectors hold owned entries in the order of owned_rows())");
  }
  if (!A.is_fill_complete()) {
    throw Error("linear solver '" + s.name + "': the matrix is not assembled; call end_fill() before solve()");
  }
  auto matrix = linalg_detail::MatrixAccess::owned_matrix(A);
  auto map = linalg_detail::MatrixAccess::owned_map(A);
  auto B = linalg_detail::to_tpetra(map, b);
  auto X = linalg_detail::to_tpetra(map, x);

  SolveReport report;
  report.solver = s.label();
  report.tolerance = cfg.tolerance;

  const double setup_start = MPI_Wtime();
  const auto prec = s.preconditioner.update(matrix, A.graph_version(), s.coordinate_vector(A));
  report.setup_seconds = MPI_Wtime() - setup_start;
  report.preconditioner_reused = prec.reused;

  // Explicit residual ||b - A x|| / ||b||.
  TpetraMultiVector R(map, 1);
  std::vector<double> norm(1);
  B->norm2(Teuchos::ArrayView<double>(norm));
  const double b_norm = norm[0];
  auto relative_residual = [&]() {
    if (b_norm == 0.0) return 0.0;
    matrix->apply(*X, R);
    R.update(1.0, *B, -1.0);
    R.norm2(Teuchos::ArrayView<double>(norm));
    return norm[0] / b_norm;
  };

  if (b_norm == 0.0) {
    X->putScalar(0.0);  // the exact solution; Belos' scaling by ||b|| would divide by zero
  } else {
    BelosSolverFactory factory;
    // Belos may stop on its recursively updated residual while the true one is still a little
    // above the tolerance (CG, BiCGStab); restarting from the current x fixes that.
    constexpr int kMaxPasses = 3;
    double residual = relative_residual();
    for (int pass = 0; pass < kMaxPasses && residual > cfg.tolerance && report.iterations < cfg.max_iterations;
         ++pass) {
      try {
        auto problem = Teuchos::rcp(new BelosProblem(matrix, X, B));
        if (!prec.op.is_null()) problem->setRightPrec(prec.op);
        problem->setProblem();
        auto solver = factory.create(belos_name(cfg.solver),
                                     belos_parameters(cfg, cfg.max_iterations - report.iterations));
        solver->setProblem(problem);
        solver->solve();
        report.iterations += solver->getNumIters();
      } catch (const std::exception& e) {
        throw Error("linear solver '" + s.name + "' (" + report.solver + "): Belos failed: " + std::string(e.what()));
      }
      residual = relative_residual();
    }
  }
  report.relative_residual = relative_residual();
  report.converged = report.relative_residual <= cfg.tolerance;
  linalg_detail::from_tpetra(*X, x);

  report.seconds = MPI_Wtime() - start;
  const MPI_Comm comm = A.comm();
  report.setup_seconds = max_over_ranks(comm, report.setup_seconds);
  report.seconds = max_over_ranks(comm, report.seconds);
  if (!report.converged && cfg.throw_on_failure) {
    throw Error("linear solver '" + s.name + "' failed: " + report.to_string() + " (max_iterations " +
                std::to_string(cfg.max_iterations) + ")");
  }
  return report;
}

}  // namespace ispg
