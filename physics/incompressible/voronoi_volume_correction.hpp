#pragma once
// The Voronoi volume correction of the particle moves (the module's volume_constraint:
// voronoi_cells): after each step's move (dt v + shift) is known, Jacobi sweeps over the
// constraints C_i = |cell_i(x + d)| - V_i of the particles whose Voronoi cell is bounded
// (geometry/cells/voronoi_cell_volumes.hpp), V_i the particle's volume, add to the move d
// the position change that brings each cell to its particle's volume to first order.
//
// Why: the projection (Eq. 24-29) holds the MLS divergence of the velocity at the
// particles, which is not the rate at which the space between them changes. Measured on the
// 11-per-edge cube of tests/verification/cube_to_sphere.yaml (t = 2.25-3): the smoothed
// velocity's rate of change of the Voronoi volume was a quarter of its nodal sum of
// V div v, which the density relaxation sets, and the shift swelled the cells by about
// 0.13% of the volume per unit time; the sum of the cells ended +0.29% where the particles'
// volumes sum to the cube's. A constraint on the cells themselves acts on what is measured.
//
// One sweep (the ideas of position-based fluids, Macklin and Mueller 2013, with the kernel
// density constraint replaced by the exact cell volume): for each constrained i
//   lambda_i = -C_i / (sum_k |dV_i/dx_k|^2),   delta x_k += lambda_i dV_i/dx_k
// over i itself and the particles k across its facets (the derivatives of VoronoiFacet),
// summed over the constraints, and each particle moves by step times its sum. The step
// (volume_constraint_step) damps the Jacobi overshoot where neighbouring constraints pull one
// particle the same way. Measured on 512 cells of a lattice whose particles were jittered by
// 0.15 spacings (tests/mpi/test_voronoi_volume_correction.cpp, RMS of C_i / V_i from 0.084):
// after 1 / 4 / 16 sweeps 0.047 / 0.017 / 0.003 with step 0.5, 0.037 / 0.011 / 0.002 with 0.7;
// the mean of the asked changes instead of their sum (the constraint averaging of Jacobi
// position solvers) gave 0.078 / 0.063 / 0.031.
//
// Held (not moved, no constraint of their own): the free-surface particles, whose cells
// reach into the gas and which carry the surface's curvature pressure, and (by default) the
// wall particles, which the wall conditions move. On the cube of cube_to_sphere.yaml (t = 3,
// 8 / 10 / 11 / 12 per edge; Voronoi volume against edge^3, radius spread; without the
// correction +0.07 / +0.08 / +0.29 / +0.06% and 2.2 / 1.8 / 1.5 / 1.9%):
//   1 sweep, step 0.5 (the defaults)   -0.04 / -0.02 / -0.02 / -0.02% ;    2.0 / 1.1 / 1.5 / 0.7%
//   4 sweeps, the mean of the changes  -0.24 / -0.03 / -0.04 / -0.01% ;    2.1 / 1.2 / 1.3 / 0.7%
//     (8 and 12 per edge measured with the same sweeps before this file was written)
//   2 sweeps, step 0.7                 -0.01 / -0.01 / -0.01 / -0.00% ;    2.0 / 1.3 / 0.9 / 1.0%
//   4 sweeps of the mean, surface moved too (2 sweeps)
//                                      -0.01 / +0.03 / -0.09 / +0.03% ;    3.4 / 3.0 / 1.8 / 2.6%
// (the surface particles then follow the cells under them, not the curvature). The mean
// pressure inside r < R / 2 then reads 0.6 / 1.4 / 1.9 / 1.9% above 2 gamma / R with the
// defaults, 0.9 / 1.1 / 1.5 / 1.3% with 4 sweeps of the mean. Wall seconds with the defaults
// 20.8 / 63.9 / 105 / 163 against 16.5 / 54.7 / 94.7 / 174.9 without (serial, another run on
// the other core in both, so the ratio is noisy); 4 sweeps of the mean took 72 / 121 s at
// 10 / 11 per edge.
//
// Walls (volume_constraint_walls). held: the wall particles are held as above. along: the
// cells end at the wall faces (mirror images of the particles across them, which move with
// their sources and are not moved by the sweep; the facet with a particle's own image is the
// face, which does not move with it), the wall particles are constrained too, and their
// changes keep only the part along the walls. Measured on the solder cube of tutorial 01
// (11 per edge, 8 ms; height, width, angle of the shape, level-set volume, Voronoi volume,
// kinetic energy at the end over its peak; `ispg run tutorials/01_solder_cube_to_cap/case.yaml
// --set modules.walls.surfaces.pad.contact_angle=A --set modules.incompressible.volume_constraint=
// voronoi_cells ...`):
//   120 degrees, without the correction  +1.74%, +0.61%, 120.97, +1.36%, +0.89%, 1.9e-3
//               held                     +3.54%, -0.70%, 123.68, +1.93%, +0.56%, 2.0e-2
//               along                    +0.97%, +0.53%, 120.00, +0.85%, +0.37%, 2.9e-4
//    60 degrees, without the correction  +0.51%, +0.71%,  59.90, +0.49%, +4.03%, 2.0e-3
//               held                     -1.82%, +8.20%,  55.30, +6.34%, +1.46%, 6.8e-3
//               along                    burst at t = 2.59 ms (a wall particle at the contact line)
//               along, step 0.25         +2.57%, -2.23%,  62.40, -1.61%, +1.04%, 7.2e-4
// At 60 degrees the Voronoi volume without the correction is +4.03% while the level set reads
// +0.49%: the layer on the pad is sparse (its 240 wall particles' cells average 1.19 times
// their volume, 3.4% of the drop; the layer above 1.01). So neither is the tutorial's default.
//
// Parallel: the cells are those of the owned particles among owned and ghosts (the halo
// reaches the kernel support, past the two spacings a counted cell may reach); the moves of
// ghosts come from their owners, and what a constraint asks of a ghost is added to its
// owner (reverse_add), so the sweep is the same on any number of ranks.
#include <cstdint>
#include <functional>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

class Simulation;

struct VoronoiCorrectionReport {
  long long constraints = 0;    ///< bounded cells constrained at the first sweep (all ranks)
  double worst_before = 0;      ///< max |C_i| / V_i at the first sweep
  double worst_after = 0;       ///< the same at the last sweep, before its change
};

class VoronoiVolumeCorrection {
 public:
  /// Appends images to the points (owned, then ghosts, at their moved positions) that shape
  /// the cells; `reach` is apply's max_extent.
  using AddImages = std::function<void(std::vector<Vec3>& points, double reach)>;
  /// The part of owned particle p's change it may take (a wall particle's along the wall).
  using Restrict = std::function<Vec3(int p, const Vec3& change)>;

  /// Registers its scratch field on the particles. step: the fraction of the summed change
  /// applied per sweep, in (0, 1].
  VoronoiVolumeCorrection(ParticleSet& particles, int sweeps, double step);

  /// Adds the correction to `move` (per owned particle). held: per owned and ghost particle,
  /// 1 = not moved and not constrained (the same rule on every rank, so the sweep does not
  /// depend on the partition). max_extent: a cell reaching farther than this from its
  /// particle is not constrained. add_images, restrict_change: optional. Collective.
  VoronoiCorrectionReport apply(Simulation& sim, const std::vector<char>& held, double max_extent,
                                const AddImages& add_images, const Restrict& restrict_change,
                                std::vector<Vec3>& move) const;

  int sweeps() const { return sweeps_; }

 private:
  int sweeps_;
  double step_;
  VectorFieldId change_;  ///< scratch: the sweep's move, then its summed change (reverse-added)
};

}  // namespace ispg
