#include "physics/incompressible/pressure_poisson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "framework/discretization/collocation_rows.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/linalg/linear_solver.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/mls_shape_functions.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "physics/incompressible/mirrored_wall_rows.hpp"
#include "physics/incompressible/surface_ghost_nodes.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

PressurePoisson::~PressurePoisson() = default;

namespace {
enum class RowKind { interior, dirichlet, wall, mirrored_wall, pinned };

// The linear-basis shape functions at points[p] for the owned particles with rows[p], on
// the candidate nodes of row p of `lap` (entry for entry): the difference form of the
// Neumann rows (header). row[p] indexes `table`, or is -1 where the row keeps the
// gradient form: a point with no node in its support (above a lone wall particle, in the
// gas) has no values that sum to one.
void offset_point_table(Simulation& sim, const ShapeFunctionTable& lap, const std::vector<char>& rows,
                        const std::vector<Vec3>& points, ShapeFunctionTable& table, std::vector<int>& row) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  row.assign(n, -1);
  std::vector<Vec3> at;
  std::vector<GlobalId> ids;
  NeighbourList candidates;
  for (int p = 0; p < n; ++p) {
    if (!rows[p]) continue;
    row[p] = static_cast<int>(at.size());
    at.push_back(points[p]);
    ids.push_back(ps.global_id()[p]);
    candidates.neighbours.insert(candidates.neighbours.end(), lap.nodes.begin() + lap.begin(p),
                                 lap.nodes.begin() + lap.end(p));
    candidates.offsets.push_back(static_cast<int>(candidates.neighbours.size()));
  }
  MlsShapeFunctions mls(disc.kernel(), disc.shape_function_settings(Basis::Linear, 0));
  run_on_every_rank([&] { mls.compute(ps.position(), disc.node_support(Basis::Linear), at, candidates, table, &ids); },
                    sim.comm());
  for (int p = 0; p < n; ++p)
    if (row[p] >= 0 && !reproduces_constants(table, row[p])) row[p] = -1;
}

Teuchos::ParameterList solver_defaults() {
  Teuchos::ParameterList defaults;
  defaults.set("solver", std::string("gmres"));
  defaults.set("preconditioner", std::string("ifpack2_ilut"));
  defaults.set("tolerance", 1e-10);
  return defaults;
}
}

PressureStepReport PressurePoisson::run(Simulation& sim, const FlowFields& f, const ShapeFunctionTable& shape,
                                        const ShapeFunctionTable& lap, const std::vector<char>& dirichlet,
                                        const WallsModule* walls, const std::vector<double>& target_divergence,
                                        const MirroredWallRows* mirrored) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  const double dt = sim.dt();
  const double rho = sim.material().density;
  const double mu = rotational_factor_ * sim.material().viscosity;  // the rotational terms' coefficient
  const auto& flags = ps.flags();
  const auto& h = ps.spacing();
  const auto& V = ps.vector(f.velocity_coefficient);

  PressureStepReport report;
  std::vector<RowKind> kind(n, RowKind::interior);
  long long local_dirichlet = 0;
  for (int p = 0; p < n; ++p) {
    if (dirichlet[p]) {
      kind[p] = RowKind::dirichlet;
      ++local_dirichlet;
    } else if (walls && (flags[p] & kWallContact)) {
      kind[p] = mirrored && mirrored->has_row(p) ? RowKind::mirrored_wall : RowKind::wall;
    }
  }
  report.dirichlet_rows = sim.comm().sum(local_dirichlet);
  report.ghost_nodes = ghosts_ ? ghosts_->global_count() : 0;
  if (report.dirichlet_rows == 0 && report.ghost_nodes == 0) {
    // Pin the particle of smallest global id (one rank owns it).
    long long smallest = std::numeric_limits<long long>::max();
    for (int p = 0; p < n; ++p) smallest = std::min<long long>(smallest, ps.global_id()[p]);
    const long long global_smallest = -sim.comm().max(-smallest);
    for (int p = 0; p < n; ++p)
      if (ps.global_id()[p] == global_smallest) kind[p] = RowKind::pinned;
    report.pinned = true;
  }
  long long walls_here = 0, mirrored_here = 0, interior_here = 0;
  for (int p = 0; p < n; ++p) {
    walls_here += kind[p] == RowKind::wall;
    mirrored_here += kind[p] == RowKind::mirrored_wall;
    interior_here += kind[p] == RowKind::interior;
  }
  report.wall_rows = sim.comm().sum(walls_here);
  report.mirrored_wall_rows = sim.comm().sum(mirrored_here);
  report.interior_rows = sim.comm().sum(interior_here);
  last_pinned_ = report.pinned;

  if (!matrix_ || pattern_version_ != disc.pattern_version()) {
    matrix_ = std::make_unique<DistributedMatrix>(make_collocation_matrix(sim.comm().raw(), ps, lap));
    pattern_version_ = disc.pattern_version();
  }
  // The difference form of Eq. 26 (header): the shape functions at x_I + delta h_I n_w.
  wall_normal_ = walls ? &ps.vector(walls->wall_normal_field()) : nullptr;
  inward_row_.assign(n, -1);
  if (wall_row_offset_ > 0 && walls) {
    std::vector<Vec3> points(n);
    std::vector<char> rows(n);
    for (int p = 0; p < n; ++p) {
      rows[p] = kind[p] == RowKind::wall;
      if (rows[p]) points[p] = ps.position()[p] + wall_row_offset_ * h[p] * (*wall_normal_)[p];
    }
    offset_point_table(sim, lap, rows, points, inward_, inward_row_);
  }
  row_kind_.resize(n);
  for (int p = 0; p < n; ++p) row_kind_[p] = static_cast<char>(kind[p]);
  mirrored_ = mirrored;
  fill_collocation_matrix(*matrix_, ps, lap, [&](int p, int k) { return row_coefficient(ps, lap, p, k); });

  const auto& pressure = ps.pressure();
  const auto& p_fs = ps.scalar(f.surface_pressure);
  std::vector<double> divergence_star(n), p_interp(n), b(n), phi(n);
  for (int p = 0; p < n; ++p) {
    divergence_star[p] = divergence(shape, p, V);
    p_interp[p] = incremental_ ? interpolate(lap, p, pressure) : 0.0;  // p* of Eq. 5
  }
  if (ghosts_) {
    // The ghosts' coefficients (header), at their owners, through the halo to every rank.
    auto& scratch = ps.scalar(ghost_scratch_);
    const auto& normal = ps.vector(f.surface_normal);
    for (int p = 0; p < n; ++p) {
      if (!ghosts_->carries(p)) continue;
      double p_star = p_interp[p];
      if (incremental_) p_star += ghosts_->offset() * h[p] * normal[p].dot(gradient(shape, p, pressure));
      scratch[p] = p_fs[p] - p_star + mu * divergence_star[p];
    }
    disc.update_ghosts(ps, {ghost_scratch_.index});
    ghost_phi_ = ghosts_->owner_values(scratch);
  } else {
    ghost_phi_.clear();
  }
  for (int p = 0; p < n; ++p) {
    switch (kind[p]) {
      case RowKind::interior: {
        double source = divergence_star[p];
        if (moving_configuration_) {
          const Mat3 L = gradient(shape, p, V);  // L(i, j) = d v*_i / d x_j
          source -= dt * (L * L).trace();
        }
        if (!target_divergence.empty()) source -= target_divergence[p];
        b[p] = h[p] * h[p] * rho / dt * source;
        break;
      }
      case RowKind::mirrored_wall: {
        const Mat3 L = mirrored->velocity_gradient(p, V);
        double source = L.trace() + mirrored->neumann_shift(p, V);
        if (moving_configuration_) source -= dt * (L * L).trace();
        if (!target_divergence.empty()) source -= target_divergence[p];
        b[p] = h[p] * h[p] * rho / dt * source;
        break;
      }
      case RowKind::wall: b[p] = h[p] * rho / dt * (*wall_normal_)[p].dot(interpolate(shape, p, V)); break;
      case RowKind::dirichlet: b[p] = p_fs[p] - p_interp[p] + mu * divergence_star[p]; break;
      case RowKind::pinned: b[p] = 0.0; break;
    }
    // The ghosts' terms of interior and Dirichlet rows, known, to the right-hand side.
    const auto [first, last] = ghost_entries(lap, p);
    for (int e = first; e < last; ++e) {
      const ShapeFunctionTable& g = ghosts_->laplacian();
      const double c = kind[p] == RowKind::interior ? h[p] * h[p] * g.hessian[e].trace() : g.value[e];
      b[p] -= c * ghost_phi_[g.nodes[e] - ghosts_->num_local()];
    }
  }
  if (report.pinned && report.wall_rows == 0 && report.mirrored_wall_rows == 0) {
    // A periodic domain without walls: sum_I V_I div v*(x_I) vanishes in the continuum
    // (Gauss), not in the discrete sums. Its residual would all land on the pinned
    // particle (measured on the Taylor-Green vortex: the pressure error peaked there and
    // grew every step), so the mean source is removed first. With walls the balance
    // includes the wall rows' fluxes, whose areas the rows do not carry, so nothing is
    // removed (removing the interior mean raised the divergence of the channel flow 8x).
    double sum = 0, volume = 0;
    for (int p = 0; p < n; ++p) {
      if (kind[p] != RowKind::interior) continue;
      sum += ps.volume()[p] * b[p] / (h[p] * h[p]);
      volume += ps.volume()[p];
    }
    const double mean = sim.comm().sum(sum) / sim.comm().sum(volume);
    for (int p = 0; p < n; ++p)
      if (kind[p] == RowKind::interior) b[p] -= h[p] * h[p] * mean;
  }
  auto& phi_field = ps.scalar(f.phi);
  std::copy(phi_field.begin(), phi_field.begin() + n, phi.begin());
  const Teuchos::ParameterList defaults = solver_defaults();
  sim.record_solve(sim.solver(solver_name_, defaults).solve(*matrix_, b, phi));
  std::copy(phi.begin(), phi.end(), phi_field.begin());
  disc.update_ghosts(ps, {f.phi.index});

  // Eq. 27, evaluated at the particles; the values are the next step's coefficients.
  std::vector<double> p_new(n);
  if (ghosts_) {
    const std::vector<double> phi_all = ghosts_->extend(phi_field, ghost_phi_);
    for (int p = 0; p < n; ++p)
      p_new[p] = interpolate(ghosts_->laplacian(), p, phi_all) + p_interp[p] - mu * divergence_star[p];
  } else {
    for (int p = 0; p < n; ++p) p_new[p] = interpolate(lap, p, phi_field) + p_interp[p] - mu * divergence_star[p];
  }
  std::copy(p_new.begin(), p_new.end(), ps.pressure().begin());
  disc.update_ghosts(ps, {ps.find_field("pressure")});
  return report;
}

bool PressurePoisson::solve_projection(Simulation& sim, const std::vector<double>& divergence,
                                       std::vector<double>& psi) {
  if (!matrix_ || last_pinned_) return false;
  const auto& h = sim.particles().spacing();
  const int n = static_cast<int>(row_kind_.size());
  std::vector<double> b(n, 0.0);
  for (int p = 0; p < n; ++p)
    if (continuity_row(p)) b[p] = h[p] * h[p] * divergence[p];
  const Teuchos::ParameterList defaults = solver_defaults();
  psi.resize(n);
  sim.record_solve(sim.solver(solver_name_, defaults).solve(*matrix_, b, psi));
  return true;
}

bool PressurePoisson::continuity_row(int p) const {
  const auto kind = static_cast<RowKind>(row_kind_[p]);
  return kind == RowKind::interior || kind == RowKind::mirrored_wall;
}

std::pair<int, int> PressurePoisson::ghost_entries(const ShapeFunctionTable& lap, int p) const {
  const auto kind = static_cast<RowKind>(row_kind_[p]);
  if (!ghosts_ || (kind != RowKind::interior && kind != RowKind::dirichlet)) return {0, 0};
  const ShapeFunctionTable& g = ghosts_->laplacian();
  return {g.begin(p) + (lap.end(p) - lap.begin(p)), g.end(p)};
}

double PressurePoisson::row_coefficient(const ParticleSet& ps, const ShapeFunctionTable& lap, int p, int k) const {
  const auto& h = ps.spacing();
  // With ghosts the interior and Dirichlet rows read the completed table, whose row p
  // starts with lap's entries, entry for entry.
  const ShapeFunctionTable& table = ghosts_ ? ghosts_->laplacian() : lap;
  const int e = ghosts_ ? ghosts_->laplacian().begin(p) + (k - lap.begin(p)) : k;
  switch (static_cast<RowKind>(row_kind_[p])) {
    case RowKind::interior: return h[p] * h[p] * table.hessian[e].trace();
    case RowKind::wall:
      if (inward_row_[p] >= 0)  // the candidate lists are the same, entry for entry
        return (inward_.value[inward_.begin(inward_row_[p]) + (k - lap.begin(p))] - lap.value[k]) / wall_row_offset_;
      {
        // The gradient form, with the term c (phi^h(x_I) - phi_I) (header) when c > 0.
        double coefficient = h[p] * (*wall_normal_)[p].dot(lap.gradient[k]);
        if (wall_row_stabilization_ > 0)
          coefficient += wall_row_stabilization_ * (lap.value[k] - (lap.nodes[k] == p ? 1.0 : 0.0));
        return coefficient;
      }
    case RowKind::mirrored_wall: return h[p] * h[p] * mirrored_->laplacian(k);
    case RowKind::dirichlet: return table.value[e];
    case RowKind::pinned: return ps.global_id()[lap.nodes[k]] == ps.global_id()[p] ? 1.0 : 0.0;
  }
  return 0.0;
}

bool PressurePoisson::solve_projection_closed_surface(Simulation& sim, const ShapeFunctionTable& lap,
                                                      const std::vector<Vec3>& surface_normal,
                                                      const std::vector<double>& divergence, std::vector<double>& psi) {
  if (!matrix_ || last_pinned_) return false;
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  const auto& h = ps.spacing();
  if (!closed_matrix_ || closed_pattern_version_ != disc.pattern_version()) {
    closed_matrix_ = std::make_unique<DistributedMatrix>(make_collocation_matrix(sim.comm().raw(), ps, lap));
    closed_pattern_version_ = disc.pattern_version();
  }
  // The free-surface rows become no-flux rows, in the walls' difference form over
  // wall_row_offset spacings into the liquid (the gradient form without it).
  ShapeFunctionTable inside;
  std::vector<int> inside_row(n, -1);
  const double offset = wall_row_offset_ > 0 ? wall_row_offset_ : 1.0;
  {
    std::vector<Vec3> points(n);
    std::vector<char> rows(n);
    for (int p = 0; p < n; ++p) {
      rows[p] = static_cast<RowKind>(row_kind_[p]) == RowKind::dirichlet;
      if (rows[p]) points[p] = ps.position()[p] - offset * h[p] * surface_normal[p];
    }
    offset_point_table(sim, lap, rows, points, inside, inside_row);
  }
  // The closed problem's null space (a constant psi) is removed by fixing psi at the
  // continuity particle of smallest global id.
  long long smallest = std::numeric_limits<long long>::max();
  for (int p = 0; p < n; ++p)
    if (continuity_row(p)) smallest = std::min<long long>(smallest, ps.global_id()[p]);
  const long long pinned_id = -sim.comm().max(-smallest);
  fill_collocation_matrix(*closed_matrix_, ps, lap, [&](int p, int k) {
    if (ps.global_id()[p] == pinned_id) return ps.global_id()[lap.nodes[k]] == pinned_id ? 1.0 : 0.0;
    if (static_cast<RowKind>(row_kind_[p]) != RowKind::dirichlet) return row_coefficient(ps, lap, p, k);
    if (inside_row[p] >= 0)
      return (inside.value[inside.begin(inside_row[p]) + (k - lap.begin(p))] - lap.value[k]) / offset;
    return -h[p] * surface_normal[p].dot(lap.gradient[k]);
  });
  // No flux through the surface or the walls: the sources must sum to zero (Gauss), and
  // what the shift's divergence does not balance inside is spread over the continuity
  // particles (a uniform dilation) instead of landing on the pinned one.
  double sum = 0, volume = 0;
  for (int p = 0; p < n; ++p) {
    if (!continuity_row(p)) continue;
    sum += ps.volume()[p] * divergence[p];
    volume += ps.volume()[p];
  }
  const double mean = sim.comm().sum(sum) / sim.comm().sum(volume);
  std::vector<double> b(n, 0.0);
  for (int p = 0; p < n; ++p)
    if (continuity_row(p) && ps.global_id()[p] != pinned_id) b[p] = h[p] * h[p] * (divergence[p] - mean);
  const Teuchos::ParameterList defaults = solver_defaults();
  psi.resize(n);
  sim.record_solve(sim.solver(solver_name_, defaults).solve(*closed_matrix_, b, psi));
  return true;
}

}  // namespace ispg
