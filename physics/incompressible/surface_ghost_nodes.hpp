#pragma once
// Ghost pressure nodes outside the free surface (the module's `free_surface_rows:
// ghost_nodes`; the default `dirichlet` keeps the paper's Eq. 25 rows).
//
// Why. With the paper's rows a free-surface particle carries the Dirichlet condition of
// Eq. 25 and no continuity equation (Eq. 24), so nothing holds the divergence of the
// velocity in the outer layer. Measured on the cube relaxing to a sphere (10 per edge,
// tests/verification/cube_to_sphere.yaml): the velocity's flux through the surface of the
// outer particles was -0.11 to -0.15 volumes per unit time for t = 0.03-0.1, at the edges,
// and the volume inside that surface fell 3.95% by t = 3.
//
// What. Every free-surface particle J (not at a wall) gets a ghost node at
//   x_G = x_J + delta h_J n_J,
// delta = ghost_node_offset (0.5: the free surface of a cell-centred lattice lies half a
// spacing outside its outer particles), n_J its outward normal, with J's supports. The
// pressure increment is represented on the particles and the ghosts,
//   phi^h(x) = sum_J Psi_J(x) phi_J + sum_G Psi_G(x) phi_G,
// with the ghosts' coefficients known (the Dirichlet data, Eq. 25, moved to where the
// surface is), so the free-surface particles take the continuity row of Eq. 24 like the
// interior ones, on a support the ghosts complete on the gas side. The ghosts' terms go to
// the right-hand side; the matrix keeps its pattern (one unknown per particle).
//
// The completed tables are computed at every owned particle on the candidate list of the
// pressure step's Laplacian (or of the velocity's shape table), followed by the ghosts of
// the candidates that carry one; the first part of each row is therefore the original row
// entry for entry (the matrix pattern), the rest the ghosts. A ghost of a particle outside
// the candidate list is not a node of that row, even when it lies inside its support (the
// candidate lists reach the support radius of the particles, not of their ghosts).
// A row whose completed neighbourhood is degenerate is marked not completed: a free-surface
// particle there keeps its Dirichlet row, any other its original row.
//
// Ghosts of halo particles are built from the halo's positions, flags and normals, so the
// caller updates the normals' halo first.
//
// Measured (volume inside the outer particles, benchmarks/outer_particle_volume.py; the
// velocity's flux through that surface in volumes per unit time):
//  - the cube in a straining flow without surface tension (benchmarks/cube_strain.yaml,
//    t = 0.4), 8 / 10 / 12 / 14 per edge: Dirichlet rows -1.48 / -2.39 / -2.33 / -2.43%,
//    ghost nodes -0.05 / -0.05 / -0.16 / -0.42% (the flux at t = 0.4: +0.13 and -0.00 at
//    10 per edge); the same on 2 ranks;
//  - the cube relaxing to a sphere (tests/verification/cube_to_sphere.yaml, t = 3), 10 / 11
//    / 12 per edge: -4.35 / -2.93 / -3.06% (Dirichlet rows -3.95 / -2.69 / -2.50%), radius
//    spread 1.83 / 1.36 / 1.47% (1.75 / 1.47 / 1.86%). The flux at t = 0.03-0.1 halves
//    (-0.05 to -0.065 against -0.11 to -0.15), but the surface particles' divergence (the
//    velocity's linear shape functions) stays at 0.18-0.28 on average against 0.02-0.04
//    inside, all of one sign on the faces: the continuity rows hold the completed
//    Laplacian of phi, and the velocity correction and its divergence are other operators
//    whose difference is largest on the one-sided supports of the surface. Later the
//    shift takes the volume (the flux is within +-0.01 from t = 0.5 on). Hence off by
//    default.
#include <vector>

#include "framework/core/types.hpp"
#include "framework/shape/shape_function_table.hpp"

namespace ispg {

class Simulation;

class SurfaceGhostNodes {
 public:
  explicit SurfaceGhostNodes(double offset) : offset_(offset) {}

  /// Builds the ghosts of this configuration and the completed tables of `laplacian` (same
  /// basis and order) and of the velocity's linear shape table (values and gradients).
  /// `normal`: outward normals of the local (owned and halo) free-surface particles.
  void build(Simulation& sim, const ShapeFunctionTable& laplacian, const std::vector<Vec3>& normal);

  /// delta: the ghosts' distance outside their particles, in spacings.
  double offset() const { return offset_; }
  /// Ghosts on this rank (of owned and halo particles); ghost g is node num_local() + g.
  int num_ghosts() const { return static_cast<int>(owner_.size()); }
  long long global_count() const { return global_count_; }
  int num_local() const { return num_local_; }
  /// The local particle ghost g belongs to.
  int owner(int g) const { return owner_[g]; }
  const std::vector<int>& owners() const { return owner_; }
  /// Local particle p carries a ghost.
  bool carries(int p) const { return ghost_of_[p] >= 0; }
  /// Local particle p's ghost, or -1.
  int ghost_of(int p) const { return ghost_of_[p]; }
  /// Owned particle p's completed rows are valid (not degenerate).
  bool completed(int p) const { return completed_[p] != 0; }

  /// The completed Laplacian table: row p (owned) on the nodes [0, num_local()) of the
  /// original row, entry for entry, then its ghosts.
  const ShapeFunctionTable& laplacian() const { return laplacian_; }
  /// The completed linear shape table (values and gradients), likewise.
  const ShapeFunctionTable& shape() const { return shape_; }

  /// A local field followed by one value per ghost: the nodal field of the completed tables.
  template <class T>
  std::vector<T> extend(const std::vector<T>& local, const std::vector<T>& ghost_values) const {
    std::vector<T> out(local.begin(), local.begin() + num_local_);
    out.insert(out.end(), ghost_values.begin(), ghost_values.end());
    return out;
  }
  /// Per ghost, its owner's value of a local field.
  std::vector<double> owner_values(const std::vector<double>& local) const;

 private:
  double offset_;
  int num_local_ = 0;
  long long global_count_ = 0;
  std::vector<int> owner_;     ///< per ghost: the local particle
  std::vector<int> ghost_of_;  ///< per local particle: its ghost, or -1
  std::vector<char> completed_;
  ShapeFunctionTable laplacian_;

  ShapeFunctionTable shape_;
};

}  // namespace ispg
