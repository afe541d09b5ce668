#include "physics/diffusion/diffusion_module.hpp"

#include <cmath>

#include "framework/core/error.hpp"
#include "framework/discretization/collocation_rows.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/linalg/linear_solver.hpp"
#include "framework/params/declare.hpp"
#include "framework/parallel/periodic_box.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/apply_shape_functions.hpp"

namespace ispg {

Teuchos::ParameterList DiffusionModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_real(v, "diffusivity", 1.0, "length^2/time", "Thermal diffusivity kappa", 0.0);
  add_real(v, "amplitude", 1.0, "temperature", "Amplitude A of the initial periodic mode");
  add_real(v, "mode", 1.0, "", "Wavenumber m of the initial mode: m periods across the box", 1.0);
  add_choice(v, "basis", "quadratic", {"linear", "quadratic"}, "MLS basis of the Laplacian");
  add_text(v, "solver", "diffusion", "Name of the linear solver section (solvers.<name>) used");
  add_real(v, "steady_rate", 0.0, "1/time",
           "Steady when |dA/dt| / A_initial falls below this (0: never steady)", 0.0);
  return v;
}

DiffusionModule::DiffusionModule(const Teuchos::ParameterList& p, Simulation& sim)
    : diffusivity_(p.get<double>("diffusivity")),
      amplitude_(p.get<double>("amplitude")),
      mode_(p.get<double>("mode")),
      basis_(parse_basis(p.get<std::string>("basis"))),
      solver_name_(p.get<std::string>("solver")),
      steady_rate_(p.get<double>("steady_rate")) {
  temperature_ = sim.particles().add_scalar(
      {"temperature", FieldType::Scalar, "temperature", "nodal coefficients of the temperature", true, true});
}

DiffusionModule::~DiffusionModule() = default;

void DiffusionModule::initialise(Simulation& sim) {
  const auto& box = sim.discretization().periodic_box();
  if (!box.periodic(0) || !box.periodic(1) || !box.periodic(2))
    throw InputError("module diffusion needs a periodic domain: set scene.domain.periodic: [x, y, z]");
  k_ = 2 * M_PI * mode_ / box.length(0);
  // Nodal coefficients are set at step 0 only (a restart brings them back from the
  // checkpoint). Setting coefficients to the field values is the usual MLS start: the
  // difference is O(h^2) and part of the measured error.
  if (sim.step() > 0) return;
  auto& ps = sim.particles();
  auto& T = ps.scalar(temperature_);
  for (int i = 0; i < ps.num_owned(); ++i) {
    const Vec3 x = ps.position()[i] - box.lower();
    T[i] = amplitude_ * std::sin(k_ * x.x()) * std::sin(k_ * x.y()) * std::sin(k_ * x.z());
  }
}

double DiffusionModule::exact_amplitude(double t) const {
  return amplitude_ * std::exp(-3.0 * diffusivity_ * k_ * k_ * t);
}

void DiffusionModule::run(Stage, Simulation& sim) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  const double dt = sim.dt();
  const ShapeFunctionTable& table = disc.shape_functions(ps, basis_, 2);
  auto& T = ps.scalar(temperature_);
  disc.update_ghosts(ps, {temperature_.index});

  const bool new_pattern = !matrix_ || pattern_version_ != disc.pattern_version();
  if (new_pattern) {
    matrix_ = std::make_unique<DistributedMatrix>(make_collocation_matrix(sim.comm().raw(), ps, table));
    pattern_version_ = disc.pattern_version();
  }
  if (new_pattern || dt != matrix_dt_) {
    fill_collocation_matrix(*matrix_, ps, table, [&](int, int k) {
      return table.value[k] - dt * diffusivity_ * table.hessian[k].trace();
    });
    matrix_dt_ = dt;
  }
  std::vector<double> b(n), x(T.begin(), T.begin() + n);
  for (int p = 0; p < n; ++p) b[p] = interpolate(table, p, T);

  Teuchos::ParameterList defaults;
  defaults.set("solver", std::string("gmres"));
  defaults.set("preconditioner", std::string("ifpack2_ilut"));
  defaults.set("tolerance", 1e-12);
  const double before = measured_amplitude(sim);
  const SolveReport report = sim.solver(solver_name_, defaults).solve(*matrix_, b, x);
  sim.record_solve(report);
  std::copy(x.begin(), x.end(), T.begin());
  disc.update_ghosts(ps, {temperature_.index});
  last_rate_ = std::abs(measured_amplitude(sim) - before) / (dt * std::abs(amplitude_));
}

// The mode's amplitude by projection: A = sum V T^h s / sum V s^2, s the mode shape.
double DiffusionModule::measured_amplitude(const Simulation& sim) const {
  const auto& ps = sim.particles();
  const auto& box = sim.discretization().periodic_box();
  const auto& T = ps.scalar(temperature_);
  double num = 0, den = 0;
  for (int i = 0; i < ps.num_owned(); ++i) {
    const Vec3 x = ps.position()[i] - box.lower();
    const double s = std::sin(k_ * x.x()) * std::sin(k_ * x.y()) * std::sin(k_ * x.z());
    num += ps.volume()[i] * T[i] * s;
    den += ps.volume()[i] * s * s;
  }
  return sim.comm().sum(num) / sim.comm().sum(den);
}

bool DiffusionModule::at_steady_state(const Simulation&) const {
  return steady_rate_ > 0 && last_rate_ < steady_rate_;
}

void DiffusionModule::add_metrics(const Simulation& sim, Metrics& m) const {
  auto& a = m.set("diffusion_amplitude", measured_amplitude(sim), "temperature",
                  "amplitude of the periodic mode (projection of the nodal coefficients)");
  a.reference = exact_amplitude(sim.time());
  a.reference_source = "A exp(-3 kappa k^2 t)";
}

}  // namespace ispg
