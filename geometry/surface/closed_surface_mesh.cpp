#include "geometry/surface/closed_surface_mesh.hpp"

// CGAL's triangulation data structure trips GCC's -Wnull-dereference when inlined (a false
// positive in a system header that the flags of our own code would report).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fixed_alpha_shape_3.h>
#include <CGAL/Fixed_alpha_shape_cell_base_3.h>
#include <CGAL/Fixed_alpha_shape_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#pragma GCC diagnostic pop

#include <Eigen/Geometry>

#include <utility>

namespace ispg {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase =
    CGAL::Triangulation_vertex_base_with_info_3<int, Kernel, CGAL::Fixed_alpha_shape_vertex_base_3<Kernel>>;
using CellBase = CGAL::Fixed_alpha_shape_cell_base_3<Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;
using AlphaShape = CGAL::Fixed_alpha_shape_3<Delaunay>;
using Point = Kernel::Point_3;
}  // namespace

ClosedSurfaceMesh body_surface(const std::vector<Vec3>& points, double alpha_radius) {
  ClosedSurfaceMesh mesh;
  mesh.on_surface.assign(points.size(), 0);
  mesh.normal.assign(points.size(), Vec3::Zero());
  if (points.size() < 4) return mesh;
  std::vector<std::pair<Point, int>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Point(points[i].x(), points[i].y(), points[i].z()), static_cast<int>(i));
  Delaunay dt(input.begin(), input.end());
  if (dt.dimension() < 3) return mesh;
  const AlphaShape shape(dt, alpha_radius * alpha_radius);  // takes the triangulation over
  for (auto c = shape.finite_cells_begin(); c != shape.finite_cells_end(); ++c) {
    if (shape.classify(c) != AlphaShape::INTERIOR) continue;
    for (int i = 0; i < 4; ++i) {
      const auto other = c->neighbor(i);
      if (!shape.is_infinite(other) && shape.classify(other) == AlphaShape::INTERIOR) continue;
      std::array<int, 3> t;
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != i) t[j++] = c->vertex(k)->info();
      // Outward: away from the cell's fourth vertex.
      const Vec3& a = points[t[0]];
      const Vec3 area = (points[t[1]] - a).cross(points[t[2]] - a);
      if (area.dot(a - points[c->vertex(i)->info()]) < 0) std::swap(t[1], t[2]);
      const Vec3 oriented = (points[t[1]] - a).cross(points[t[2]] - a);  // twice the area, outward
      for (int v : t) {
        mesh.on_surface[v] = 1;
        mesh.normal[v] += oriented;
      }
      mesh.triangles.push_back(t);
    }
  }
  for (Vec3& n : mesh.normal)
    if (n.squaredNorm() > 0) n.normalize();
  return mesh;
}

double enclosed_volume(const ClosedSurfaceMesh& mesh, const std::vector<Vec3>& x) {
  double six_v = 0;
  for (const auto& t : mesh.triangles) six_v += x[t[0]].dot(x[t[1]].cross(x[t[2]]));
  return six_v / 6.0;
}

double volume_rate(const ClosedSurfaceMesh& mesh, const std::vector<Vec3>& x, const std::vector<Vec3>& u) {
  double six_rate = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = x[t[0]], &b = x[t[1]], &c = x[t[2]];
    six_rate += u[t[0]].dot(b.cross(c)) + a.dot(u[t[1]].cross(c)) + a.dot(b.cross(u[t[2]]));
  }
  return six_rate / 6.0;
}

}  // namespace ispg
