#include "physics/incompressible/velocity_update.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/discretization/galerkin_rows.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "physics/incompressible/velocity_prediction.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

namespace {
// Applies the wall velocity condition to v of owned particle p: no slip stops it; free slip
// keeps what WallsModule::free_slip_velocity allows (why a contact line is held to the wall).
void wall_condition(const ParticleSet& ps, const WallsModule* walls, int p, Vec3& v) {
  if (!walls || !(ps.flags()[p] & kWallContact)) return;
  if (walls->boundary_of(ps, p) == WallBoundaryCondition::no_slip) {
    v = Vec3::Zero();
    return;
  }
  v = walls->free_slip_velocity(ps, p, v);
}
}  // namespace

void correct_velocity(Simulation& sim, const FlowFields& f, const ShapeFunctionTable& shape,
                      const WallsModule* walls, const Mat3& net_force_directions,
                      const std::vector<Vec3>* phi_gradient) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  const double dt = sim.dt();
  const double rho = sim.material().density;
  const auto& phi = ps.scalar(f.phi);

  std::vector<Vec3> grad_phi(ps.num_local(), Vec3::Zero());
  for (int K = 0; K < n; ++K) grad_phi[K] = phi_gradient ? (*phi_gradient)[K] : gradient(shape, K, phi);
  if (!net_force_directions.isZero()) remove_net_force(sim, grad_phi, net_force_directions);
  galerkin_load(ps, disc, shape, grad_phi, f.load);
  galerkin_load(ps, disc, shape, std::vector<double>(ps.num_local(), 1.0), f.lumped_mass);

  auto& V = ps.vector(f.velocity_coefficient);
  const auto& load = ps.vector(f.load);
  const auto& lumped = ps.scalar(f.lumped_mass);
  for (int I = 0; I < n; ++I) {
    // The row sum is close to the particle volume; a small or negative one means the
    // shape functions are degenerate (too few neighbours for the basis).
    if (!(lumped[I] > 0.05 * ps.volume()[I])) {
      throw InstabilityError("velocity correction (Eq. 29): particle " + std::to_string(I) + " (id " +
                             std::to_string(ps.global_id()[I]) + ") has a lumped mass " +
                             std::to_string(lumped[I]) + " against its volume " + std::to_string(ps.volume()[I]) +
                             "; the particle has too few neighbours (increase discretization.dilation)");
    }
    V[I] -= dt / rho * load[I] / lumped[I];
    // What the projection leaves of a flow into the wall is removed (both conditions).
    if (walls && (ps.flags()[I] & kWallContact)) V[I] = walls->free_slip_velocity(ps, I, V[I]);
  }
  disc.update_ghosts(ps, {f.velocity_coefficient.index});
}

namespace {
// S[u]_j = u_j + eps sum_I w_I W(x_j - x_I) (u_I - u_j): the pair weight w_j w_I W is
// symmetric, so sum_j w_j S[u]_j = sum_j w_j u_j exactly (the differences cancel in
// pairs), and a uniform field is left alone. W integrates to one, so in the interior eps
// is the weight of the kernel average (XSPH-like). `u` holds owned and ghost values.
// With `rows` (the rows of G at owned and ghost particles, or null): the linear-exact form
// of move_particles, whose pair term subtracts (G_I + G_j)(x_I - x_j) / 2.
void smooth(const Simulation& sim, const std::vector<Vec3>& u, double eps, std::vector<Vec3>& out,
            const std::vector<Vec3>* const* rows = nullptr) {
  const auto& ps = sim.particles();
  const auto& disc = sim.discretization();
  const auto& list = disc.neighbours(Basis::Linear);
  const auto& support = disc.node_support(Basis::Linear);
  const Kernel& kernel = disc.kernel();
  const int n = ps.num_owned();
  out.resize(n);
  for (int j = 0; j < n; ++j) {
    Vec3 sum = Vec3::Zero();
    for (int k = list.begin(j); k < list.end(j); ++k) {
      const LocalIndex I = list.neighbours[k];
      if (I == j) continue;
      const Vec3 a = 0.5 * (support[j] + support[I]);
      const double W = kernel.value(ps.position()[j] - ps.position()[I], a);
      if (!(W > 0)) continue;
      Vec3 difference = u[I] - u[j];
      if (rows) {
        const Vec3 dx = ps.position()[I] - ps.position()[j];
        for (int r = 0; r < 3; ++r) difference[r] -= 0.5 * ((*rows[r])[I] + (*rows[r])[j]).dot(dx);
      }
      sum += ps.volume()[I] * W * difference;
    }
    out[j] = u[j] + eps * sum;
  }
}
}  // namespace

std::vector<Vec3> particle_shift(const Simulation& sim, const FlowFields& f, const WallsModule* walls,
                                 const ParticleShiftSettings& settings, const std::vector<Vec3>& velocity) {
  const double A = settings.strength;
  const auto& ps = sim.particles();
  const auto& disc = sim.discretization();
  const auto& list = disc.neighbours(Basis::Linear);
  const auto& support = disc.node_support(Basis::Linear);
  const Kernel& kernel = disc.kernel();
  const auto& normal = ps.vector(f.surface_normal);
  const int n = ps.num_owned();
  const double dt = sim.dt();
  std::vector<Vec3> shift(n, Vec3::Zero());
  for (int j = 0; j < n; ++j) {
    Vec3 grad_c = Vec3::Zero();
    // W at the particle spacing, the close-pair term's reference (along x: the kernels'
    // supports are spheres or axis-aligned boxes, and the lattice spacing is along an axis).
    const double w_spacing =
        settings.pair_repulsion > 0 ? kernel.evaluate(Vec3(ps.spacing()[j], 0, 0), support[j], 0).value : 0.0;
    Vec3 surface_normal_near = Vec3::Zero();  // sum of the free-surface neighbours' normals
    for (int k = list.begin(j); k < list.end(j); ++k) {
      const LocalIndex I = list.neighbours[k];
      if (I == j) continue;
      const Vec3 r = ps.position()[j] - ps.position()[I];
      const Vec3 a = 0.5 * (support[j] + support[I]);
      if (!kernel.in_support(r, a)) continue;
      const KernelDerivatives w = kernel.evaluate(r, a, 1);
      double weight = 1.0;
      if (w_spacing > 0) weight += settings.pair_repulsion * std::pow(w.value / w_spacing, 4);
      grad_c += weight * ps.volume()[I] * w.gradient;
      if (settings.tangential_near_surface && (ps.flags()[I] & kFreeSurface))
        surface_normal_near += w.value * normal[I];
    }
    if (walls && settings.wall_images) {
      // Behind a wall the support is empty, and the gradient alone draws the layers next
      // to it towards the wall. The mirror images of the neighbours, and of the particle
      // itself, across the nearest wall's tangent plane fill it as the fluid would.
      // Measured (hence off by default): on a drop spreading on a pad (11 per edge, A = 10,
      // 90 degrees) without them the second layer closed in on the first (0.08 against
      // 0.045 from the wall, h = 0.09) and the drop came to rest at 94.5 degrees with its
      // height 3.7% over the hemisphere's; with them it reached the hemisphere within 0.3%
      // at t = 2.9, but the layers next to the pad thinned out at the contact line, where
      // every run burst later (t = 2.4-2.9). On the dam break (10 across a) they raised the
      // residual column by up to 8.2% (within 1.3% without).
      const WallPointQuery q = walls->walls().wall(walls->walls().nearest(ps.position()[j]).index).query(ps.position()[j]);
      if (q.signed_distance < support[j].maxCoeff()) {
        for (int k = list.begin(j); k < list.end(j); ++k) {
          const LocalIndex I = list.neighbours[k];
          const Vec3& x = ps.position()[I];
          const Vec3 image = WallPlane{q.closest_point, q.normal}.reflect(x);
          const Vec3 r = ps.position()[j] - image;
          const Vec3 a = 0.5 * (support[j] + support[I]);
          if (!kernel.in_support(r, a)) continue;
          grad_c += ps.volume()[I] * kernel.evaluate(r, a, 1).gradient;
        }
      }
    }
    const double h = ps.spacing()[j];
    Vec3 d = -A * h * velocity[j].norm() * dt * grad_c;
    if (ps.flags()[j] & kFreeSurface) {
      d -= d.dot(normal[j]) * normal[j];  // the surface stays where it is
    } else if (settings.tangential_near_surface && surface_normal_near.squaredNorm() > 0 &&
               !(ps.flags()[j] & kWallContact)) {
      // (A wall particle's shift is the walls' business below: at a contact line the
      // surface's normal leans into the wall, and removing the shift along it left a
      // 120-degree drop's corner to empty and burst.)
      const Vec3 m = surface_normal_near.normalized();
      d -= d.dot(m) * m;
    }
    shift[j] = bound_shift(ps, walls, settings, j, d);
  }
  return shift;
}

Vec3 bound_shift(const ParticleSet& ps, const WallsModule* walls, const ParticleShiftSettings& settings, int j,
                 Vec3 d) {
  const double h = ps.spacing()[j];
  if (walls && (ps.flags()[j] & kWallContact))
    d = settings.leave_walls ? walls->remove_inflow(ps.position()[j], h, d) : walls->tangential_part(ps.position()[j], h, d);
  const double limit = 0.1 * h;
  if (d.norm() > limit) d *= limit / d.norm();
  return d;
}

void take_fields_at_shift(ParticleSet& ps, const ShapeFunctionTable& shape, const std::vector<Vec3>& V,
                          const std::vector<Vec3>& shift, const WallsModule* walls) {
  // The shift moves a particle through the flow, not with it: without this it carries its
  // velocity to where the flow has another, a numerical diffusion of momentum (the idea of
  // correcting shifted particles by a Taylor expansion is Xu et al. 2009 and Lind et al.
  // 2012). The gradients are those of the velocity coefficients V and of the pressure
  // coefficients, at the positions before the move; a wall particle's corrected velocity
  // gets the wall condition again.
  const int n = ps.num_owned();
  auto& v_hat = ps.velocity();
  auto& v_smooth = ps.smoothed_velocity();
  const auto& pressure = ps.pressure();
  std::vector<double> p_new(n);
  for (int j = 0; j < n; ++j) {
    const Mat3 L = gradient(shape, j, V);
    v_hat[j] += L * shift[j];
    v_smooth[j] += L * shift[j];
    wall_condition(ps, walls, j, v_hat[j]);
    wall_condition(ps, walls, j, v_smooth[j]);
    p_new[j] = pressure[j] + gradient(shape, j, pressure).dot(shift[j]);
  }
  std::copy(p_new.begin(), p_new.end(), ps.pressure().begin());
}

double move_particles(Simulation& sim, const FlowFields& f, const ShapeFunctionTable& shape, double alpha,
                      double smoothing, bool have_projection, const WallsModule* walls,
                      const ParticleShiftSettings& shift_settings, bool smoothing_linear_exact,
                      const std::function<void(std::vector<Vec3>& move)>& adjust_move) {
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  const double dt = sim.dt();
  const auto& V = ps.vector(f.velocity_coefficient);
  const auto& Vn = ps.vector(f.projected_velocity);
  auto& v_hat = ps.velocity();
  auto& v_smooth = ps.smoothed_velocity();
  // u^{n+1} = sum_I Psi_I V_I^{n+1} at the particles, and the increment over u^n.
  auto& scratch = ps.vector(f.load);
  std::vector<Vec3> u_new(n), increment(n);
  for (int j = 0; j < n; ++j) {
    u_new[j] = interpolate(shape, j, V);
    increment[j] = have_projection ? Vec3(u_new[j] - interpolate(shape, j, Vn)) : Vec3(Vec3::Zero());
  }
  std::vector<Vec3> smoothed_new(u_new), smoothed_increment(increment);
  if (smoothing > 0) {
    // The rows of the MLS gradient of a coefficient field (or of the difference of two), at
    // the owned particles and, through the halo, the ghosts.
    // (The rows are registered only with the linear-exact form: FlowFields::add_gradient_rows.)
    const std::vector<Vec3>* rows[3] = {nullptr, nullptr, nullptr};
    if (smoothing_linear_exact)
      for (int r = 0; r < 3; ++r) rows[r] = &ps.vector(f.gradient_row[r]);
    std::vector<Mat3> G_new;
    const auto gradient_rows = [&](bool of_increment) {
      if (!of_increment) G_new.resize(n);
      for (int j = 0; j < n; ++j) {
        Mat3 G;
        if (!of_increment)
          G = G_new[j] = gradient(shape, j, V);
        else
          G = have_projection ? Mat3(G_new[j] - gradient(shape, j, Vn)) : Mat3(Mat3::Zero());
        for (int r = 0; r < 3; ++r) ps.vector(f.gradient_row[r])[j] = G.row(r).transpose();
      }
      sim.discretization().update_ghosts(
          ps, {f.gradient_row[0].index, f.gradient_row[1].index, f.gradient_row[2].index});
    };
    std::copy(u_new.begin(), u_new.end(), scratch.begin());
    sim.discretization().update_ghosts(ps, {f.load.index});
    if (smoothing_linear_exact) gradient_rows(false);
    smooth(sim, scratch, smoothing, smoothed_new, smoothing_linear_exact ? rows : nullptr);
    std::copy(increment.begin(), increment.end(), scratch.begin());
    sim.discretization().update_ghosts(ps, {f.load.index});
    if (smoothing_linear_exact) gradient_rows(true);
    smooth(sim, scratch, smoothing, smoothed_increment, smoothing_linear_exact ? rows : nullptr);
  }
  double vmax = 0;
  for (int j = 0; j < n; ++j) {
    Vec3 vs = smoothed_new[j];
    wall_condition(ps, walls, j, vs);
    v_smooth[j] = vs;
    v_hat[j] = (1 - alpha) * (v_hat[j] + smoothed_increment[j]) + alpha * smoothed_new[j];
    wall_condition(ps, walls, j, v_hat[j]);
    vmax = std::max(vmax, vs.norm());
  }
  const bool shifting = shift_settings.strength > 0;
  std::vector<Vec3> shift =
      shifting ? particle_shift(sim, f, walls, shift_settings, v_smooth) : std::vector<Vec3>(n, Vec3::Zero());
  if (shifting && shift_settings.projection) shift_settings.projection(shift);
  if (shifting && shift_settings.correct_fields) take_fields_at_shift(ps, shape, V, shift, walls);
  std::vector<Vec3> move(n);
  for (int j = 0; j < n; ++j) move[j] = dt * v_smooth[j] + shift[j];
  if (adjust_move) adjust_move(move);
  for (int j = 0; j < n; ++j) ps.position()[j] += move[j];
  if (walls) walls->keep_out(ps, {VectorFieldId{ps.find_field("velocity")}, VectorFieldId{ps.find_field("smoothed_velocity")}});
  sim.particles_moved();
  return sim.comm().max(vmax);
}

}  // namespace ispg
