#pragma once
// The volume constraint of a free body (the module's volume_constraint: surface_mesh): each
// step, one offset delta along the surface normals, the same for all the particles on the
// body's surface, added to their move so that the surface encloses after the move
//   V(x + d + delta n) = V(x) + beta (V_0 - V(x)),
// the surface (geometry/surface/closed_surface_mesh.hpp: the boundary of the particles'
// alpha complex, radius one spacing) built on x, d the move (dt v + shift), n the mesh's
// vertex normals, V_0 the surface's volume at the first step, beta the module's
// volume_constraint_relaxation; Newton steps on delta with dV/d delta = volume_rate(., n).
//
// Why: the free-surface particles carry the Dirichlet rows of Eq. 25, not the continuity
// of Eq. 24, so nothing holds the divergence of the velocity there, and the space inside
// the surface is not kept. Measured on the cube of tests/verification/cube_to_sphere.yaml
// (10 per edge) with the volume inside the outer particles (a material surface,
// tests/verification/surface_particle_volume.py): the velocity's own flux through that
// surface was -0.14 of the volume per unit time at t = 0.05 (-1.7% by t = 0.2, -3.5% at
// t = 3), concentrated at the cube's edges, where the curvature pressure is largest. Two
// corrections built on the sum of V div v over the particles failed: one normal speed for
// the whole surface that zeroes the sum ended at -5.1% (direct nodal integration does not
// satisfy the divergence theorem on a one-sided support: the sum read a flux of the wrong
// sign from t = 0.3 on), one per particle that zeroes div v there burst at t = 0.57
// (10 per edge).
// The constraint is a global Lagrange multiplier on the volume, as level-set and
// front-tracking codes use; it moves the whole surface by the same distance, so it cannot
// undo where the volume went (the edges' share), only that it went.
//
// The surface is that of all the particles, not of those the flow classifies as free
// surface: with a mesh through the free-surface particles only, 70 of the 602 outer
// particles of the 11-per-edge cube had lost that flag by t = 1 (free_surface's filled
// test), the mesh passed under them, and the volume inside the outer particles ended at
// -3.4%.
//
// beta: the mesh's connectivity changes from step to step (particles enter and leave the
// surface, the Delaunay facets flip), and its volume with it: by up to 2.3% around t = 0.4
// on the 11-per-edge cube with beta = 0, where the 12-per-edge run burst at t = 0.34; with
// beta = 1 (the first step's volume every step) the offset jumped to 1.8% of a spacing in
// one step and the 12-per-edge run burst at t = 0.38; beta = 0.1 (the default) ran 8 to 12
// per edge. The volume inside the outer particles at t = 3 against the run without the
// constraint (benchmarks/results/cube-volume-constraint-*.txt):
//   per edge          8         10        11        12
//   none         -3.46%    -3.95%    -2.69%    -2.50%
//   beta 0.1     -1.38%    +0.08%    -3.20%    -0.99%
// but at 8, 11 and 12 the outer particles' grid had folded (6, 27 and 7 quadrilaterals:
// outer particles slipped under their neighbours as the surface shrank from the cube's to
// the sphere's), and that measure then undercounts; it holds at 10 (no fold), where the
// step size's safety factor at 0.49 and 0.51 instead of 0.5 gives -0.38% and -0.18% (1-2
// folds; without the constraint -3.92% and -4.00%), so it is no reliable 0.1%. The straining
// box of benchmarks/cube_strain.yaml (no surface tension): -2.39% without, -0.44% with.
//
// All particles are gathered on every rank (the triangulation is global); a liquid on a
// wall has the wall in its surface, where no flux should be corrected, so the module
// refuses the constraint with walls. On a restart the first step's volume is the
// restart's.
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class Communicator;

struct VolumeConstraintReport {
  bool applied = false;   ///< delta was found and applied
  double offset = 0;      ///< delta (length)
  double volume = 0;      ///< the surface's volume before the move
  long long surface_points = 0;
};

/// Adjusts `move` (per owned particle, positions `position`) of the owned particles on the
/// body's surface by delta times their mesh normal, as the header says. alpha_radius: that
/// of body_surface. target > 0: the volume the surface is to enclose after the move (instead
/// of what it encloses before). Collective.
VolumeConstraintReport constrain_surface_volume(const Communicator& comm, const std::vector<Vec3>& position,
                                                double alpha_radius, double target, double relaxation,
                                                std::vector<Vec3>& move);

}  // namespace ispg
