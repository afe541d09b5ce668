#include "geometry/cells/voronoi_cell_volumes.hpp"

// CGAL's triangulation data structure trips GCC's -Wnull-dereference when inlined (a false
// positive in a system header that the flags of our own code would report).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#pragma GCC diagnostic pop

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace ispg {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
using CellBase = CGAL::Delaunay_triangulation_cell_base_3<Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;
using Point = Kernel::Point_3;

Vec3 to_vec(const Point& p) { return Vec3(p.x(), p.y(), p.z()); }

// The centroid of a planar convex polygon, from its fan of triangles (their centroids
// weighted by their areas).
Vec3 polygon_centroid(const std::vector<Vec3>& polygon) {
  Vec3 sum = Vec3::Zero();
  double weight = 0;
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
    const double piece = (polygon[k] - polygon[0]).cross(polygon[k + 1] - polygon[0]).norm();
    sum += piece * (polygon[0] + polygon[k] + polygon[k + 1]);
    weight += 3 * piece;
  }
  if (weight > 0) return sum / weight;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& y : polygon) mean += y;
  return mean / double(std::max<std::size_t>(polygon.size(), 1));
}
}  // namespace

std::vector<double> voronoi_cell_volumes(const std::vector<Vec3>& points, int count, double max_extent,
                                         std::vector<std::vector<VoronoiFacet>>* facets) {
  if (facets) facets->assign(count, {});
  std::vector<std::pair<Point, int>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Point(points[i].x(), points[i].y(), points[i].z()), static_cast<int>(i));
  const Delaunay dt(input.begin(), input.end());

  std::vector<double> volume(count, -1.0);
  std::vector<Delaunay::Vertex_handle> vertex(count);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    if (v->info() < count) vertex[v->info()] = v;
  std::vector<Delaunay::Edge> edges;
  std::vector<Vec3> polygon;
  const double reach2 = max_extent * max_extent;
  for (int i = 0; i < count; ++i) {
    const Delaunay::Vertex_handle v = vertex[i];
    if (v == Delaunay::Vertex_handle()) continue;  // a duplicate position: no vertex of its own
    const Vec3 x = to_vec(v->point());
    edges.clear();
    dt.finite_incident_edges(v, std::back_inserter(edges));
    double sum = 0.0;
    bool bounded = !edges.empty();
    for (const Delaunay::Edge& e : edges) {
      const Delaunay::Vertex_handle a = e.first->vertex(e.second), b = e.first->vertex(e.third);
      const Vec3 other = to_vec((a == v ? b : a)->point());
      polygon.clear();
      Delaunay::Cell_circulator c = dt.incident_cells(e), end = c;
      do {
        if (dt.is_infinite(c)) {
          bounded = false;
          break;
        }
        const Vec3 centre = to_vec(dt.dual(c));
        if ((centre - x).squaredNorm() > reach2) {
          bounded = false;
          break;
        }
        polygon.push_back(centre);
      } while (++c != end);
      if (!bounded) break;
      // The polygon's area vector (its vertices run around the edge in order).
      Vec3 area = Vec3::Zero();
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
        area += (polygon[k] - polygon[0]).cross(polygon[k + 1] - polygon[0]);
      const Vec3 axis = other - x;
      const double facet_area = std::abs(0.5 * area.dot(axis.normalized()));
      sum += facet_area * axis.norm() / 6.0;
      if (facets) (*facets)[i].push_back({(a == v ? b : a)->info(), facet_area, polygon_centroid(polygon)});
    }
    if (bounded) volume[i] = sum;
    else if (facets) (*facets)[i].clear();
  }
  return volume;
}

}  // namespace ispg
