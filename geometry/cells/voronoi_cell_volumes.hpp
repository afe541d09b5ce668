#pragma once
// The volume of each particle's Voronoi cell, from CGAL's 3D Delaunay triangulation of the
// particle positions: the space the particle has to itself, whatever the arrangement of
// its neighbours.
//
// Why not a kernel sum: the kernel number density of relative_density.hpp weights the
// nearest neighbours most, so particles that cluster in pairs read as dense while the body
// they make up has grown. Measured on the 11-per-edge cube of
// tests/verification/cube_to_sphere.yaml at t = 3 (its settings before shift_projection and
// this measure): the interior rows' kernel density (support 2.1 spacings) read 0.976 of the
// lattice's while the Voronoi cells of the particles within R / 2 of the centre were 7.5%
// larger than the particles' volume; the interior particles' nearest neighbours were 0.92
// spacings away on average, and 15% of all particles had one closer than 0.8 spacings.
//
// The cell of vertex v is the union of the pyramids with apex v over the Voronoi facets
// dual to its Delaunay edges (v, w): each facet is the polygon of the circumcentres of the
// tetrahedra around the edge, at distance |vw| / 2 from v, so the pyramid's volume is
// area * |vw| / 6. A cell with an infinite tetrahedron around one of its edges is unbounded
// (the particle is on the convex hull); a cell with a circumcentre farther than
// `max_extent` from its particle (a particle under a gap in the free surface) is
// reported as unbounded too.
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

/// One facet of a bounded Voronoi cell: the point across it (an index into `points`), the
/// facet's area and the centroid of its polygon. With the distance d between the two points
/// they give the derivatives of the cell's volume by the points' positions (the facet is the
/// bisector plane, so a move delta of the point across it moves the facet's points along the
/// normal by (x_across - y) . delta / d):
///   dV_i / dx_j = (A_ij / d_ij) (x_j - c_ij),   dV_i / dx_i = sum_j (A_ij / d_ij) (c_ij - x_i).
struct VoronoiFacet {
  int across;
  double area;
  Vec3 centroid;
};

/// Per point among the first `count` of `points` (the others only shape the cells): the
/// volume of its Voronoi cell among all the points, or a negative number for an unbounded
/// cell or one reaching farther than max_extent from its point. facets (optional): resized
/// to `count`, each bounded cell's facets (none for the others).
std::vector<double> voronoi_cell_volumes(const std::vector<Vec3>& points, int count, double max_extent,
                                         std::vector<std::vector<VoronoiFacet>>* facets = nullptr);

}  // namespace ispg
