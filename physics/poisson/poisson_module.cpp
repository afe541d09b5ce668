#include "physics/poisson/poisson_module.hpp"

#include <cmath>

#include "framework/discretization/collocation_rows.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/linalg/distributed_matrix.hpp"
#include "framework/linalg/linear_solver.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "physics/poisson/manufactured_solution.hpp"

namespace ispg {

Teuchos::ParameterList PoissonModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_choice(v, "solution", "sine", {"sine", "quadratic"}, "Manufactured solution u (see poisson_module.hpp)");
  add_real(v, "wavenumber", 1.0, "", "Half-waves of the sine solution across the cloud's largest extent", 0.0);
  add_choice(v, "basis", "quadratic", {"linear", "quadratic"},
             "MLS basis of the Laplacian; only the quadratic one is consistent for second derivatives");
  add_real(v, "boundary_layer", 0.75, "spacing",
           "Particles within this many spacings of the cloud's bounding box carry the Dirichlet condition", 0.0);
  add_text(v, "solver", "poisson", "Name of the linear solver section (solvers.<name>) used");
  return v;
}

PoissonModule::PoissonModule(const Teuchos::ParameterList& p, Simulation& sim)
    : solution_kind_(p.get<std::string>("solution")),
      wavenumber_(p.get<double>("wavenumber")),
      basis_(parse_basis(p.get<std::string>("basis"))),
      boundary_layer_(p.get<double>("boundary_layer")),
      solver_name_(p.get<std::string>("solver")) {
  auto& ps = sim.particles();
  u_ = ps.add_scalar({"poisson_u", FieldType::Scalar, "", "nodal coefficients of the Poisson solution", true, true});
  exact_ = ps.add_scalar({"poisson_exact", FieldType::Scalar, "", "exact manufactured solution", true, false});
  error_ = ps.add_scalar({"poisson_error", FieldType::Scalar, "", "u^h - u_exact at the particle", true, false});
}

void PoissonModule::run(Stage, Simulation& sim) {
  if (!solved_) solve(sim);
}

void PoissonModule::solve(Simulation& sim) {
  auto& ps = sim.particles();
  const auto& comm = sim.comm();
  const int n = ps.num_owned();
  const auto& x = ps.position();

  // The cloud's bounding box and spacing decide the boundary particles.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double h = 0;
  for (int i = 0; i < n; ++i) {
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
    h = std::max(h, ps.spacing()[i]);
  }
  for (int d = 0; d < 3; ++d) {
    lo[d] = comm.min(lo[d]);
    hi[d] = -comm.min(-hi[d]);
  }
  h = comm.max(h);
  const ManufacturedSolution exact(solution_kind_, wavenumber_, (hi - lo).maxCoeff() + h);
  auto on_boundary = [&](const Vec3& p) {
    const double tol = boundary_layer_ * h;
    return ((p - lo).array() < tol).any() || ((hi - p).array() < tol).any();
  };

  const ShapeFunctionTable& table = sim.discretization().shape_functions(ps, basis_, 2);
  std::vector<char> dirichlet(n);
  std::vector<double> b(n), u(n, 0.0);
  long long boundary = 0;
  for (int p = 0; p < n; ++p) {
    dirichlet[p] = on_boundary(x[p]);
    boundary += dirichlet[p];
    b[p] = dirichlet[p] ? exact.value(x[p]) : exact.laplacian(x[p]);
  }
  DistributedMatrix A = make_collocation_matrix(comm.raw(), ps, table);
  fill_collocation_matrix(A, ps, table, [&](int p, int k) {
    return dirichlet[p] ? table.value[k] : table.hessian[k].trace();
  });
  boundary_count_ = comm.sum(boundary);

  Teuchos::ParameterList defaults;
  defaults.set("solver", std::string("gmres"));  // collocation rows: not symmetric
  defaults.set("preconditioner", std::string("ifpack2_ilut"));
  defaults.set("tolerance", 1e-10);
  LinearSolver& solver = sim.solver(solver_name_, defaults);
  const SolveReport report = solver.solve(A, b, u);
  sim.record_solve(report);
  iterations_ = report.iterations;
  residual_ = report.relative_residual;

  auto& coeff = ps.scalar(u_);
  for (int p = 0; p < n; ++p) coeff[p] = u[p];
  sim.discretization().update_ghosts(ps, {u_.index});

  // Error of the approximation u^h(x_I) = sum_J Psi_J(x_I) u_J (MLS is not interpolating,
  // so the nodal coefficients themselves are not the values).
  double e2 = 0, u2 = 0, emax = 0, umax = 0;
  for (int p = 0; p < n; ++p) {
    const double ue = exact.value(x[p]);
    const double uh = interpolate(table, p, coeff);
    ps.scalar(exact_)[p] = ue;
    ps.scalar(error_)[p] = uh - ue;
    const double w = ps.volume()[p];
    e2 += w * (uh - ue) * (uh - ue);
    u2 += w * ue * ue;
    emax = std::max(emax, std::abs(uh - ue));
    umax = std::max(umax, std::abs(ue));
  }
  l2_error_ = std::sqrt(comm.sum(e2) / comm.sum(u2));
  max_error_ = comm.max(emax) / comm.max(umax);
  solved_ = true;
}

void PoissonModule::add_metrics(const Simulation&, Metrics& m) const {
  m.set("poisson_relative_l2_error", l2_error_, "", "||u^h - u|| / ||u|| over the particles (volume-weighted)");
  m.set("poisson_relative_max_error", max_error_, "", "max |u^h - u| / max |u|");
  m.set("poisson_solver_iterations", iterations_, "", "Krylov iterations of the solve");
  m.set("poisson_solver_residual", residual_, "", "explicit relative residual after the solve");
  m.set("poisson_boundary_particles", double(boundary_count_), "", "particles carrying the Dirichlet condition");
}

}  // namespace ispg
