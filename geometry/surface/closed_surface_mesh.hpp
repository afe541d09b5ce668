#pragma once
// The surface of the body the particles make, as a closed triangle mesh, and the volume it
// encloses.
//
// Why: the particles' volumes are constant, so their sum cannot show whether the liquid
// keeps its volume; what can is the space inside the surface the outermost particles make.
// That surface moves with them (a material surface), and an incompressible flow keeps its
// volume; the mesh here is its piecewise-linear version, whose volume and rate of change
// are exact sums over the triangles:
//   V = (1/6) sum_t x_a . (x_b x x_c),
//   dV/ds along a motion x + s u: (1/6) sum_t [u_a . (x_b x x_c) + x_a . (u_b x x_c) + x_a . (x_b x u_c)].
// On a fixed connectivity the second is the volume flux of the motion u through the mesh,
// exactly; the module incompressible's volume_constraint uses it (volume_constraint.hpp).
//
// The mesh is the boundary of the regularized alpha complex of all the particles (CGAL's
// Fixed_alpha_shape_3, Edelsbrunner and Muecke 1994): the Delaunay tetrahedra whose
// circumradius is at most alpha_radius are the body, and its boundary facets, oriented
// away from the body, are the triangles. So the surface goes through the outermost
// particles whatever the flow's free-surface classification says, and V is the volume of
// the union of the body's tetrahedra (Gauss on each), closed or pinched. alpha_radius must
// exceed the circumradius of the lattice's tetrahedra (sqrt(3) / 2 spacings) and stay
// below the size of the gaps the surface should not bridge: about one spacing.
#include <array>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

struct ClosedSurfaceMesh {
  std::vector<std::array<int, 3>> triangles;  ///< indices into the points, oriented outward
  std::vector<char> on_surface;               ///< per point: a corner of some triangle
  std::vector<Vec3> normal;                   ///< per point: the area-weighted unit normal (0 off the surface)
};

/// The surface of the alpha complex of `points` (header). Fewer than four points, or points
/// in one plane, give an empty mesh.
ClosedSurfaceMesh body_surface(const std::vector<Vec3>& points, double alpha_radius);

/// The volume the mesh encloses with the points at `x` (any positions for the same points):
/// (1/6) sum_t x_a . (x_b x x_c).
double enclosed_volume(const ClosedSurfaceMesh& mesh, const std::vector<Vec3>& x);

/// d/ds of enclosed_volume(mesh, x + s u) at s = 0: the volume flux of the motion u.
double volume_rate(const ClosedSurfaceMesh& mesh, const std::vector<Vec3>& x, const std::vector<Vec3>& u);

}  // namespace ispg
