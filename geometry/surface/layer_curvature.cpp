#include "geometry/surface/layer_curvature.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/neighbours/cell_list.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "geometry/walls/wall.hpp"

namespace ispg {

namespace {

/// Two unit vectors spanning the plane normal to n.
void tangent_basis(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = n.cross(helper).normalized();
  t2 = n.cross(t1);
}

}  // namespace

void append_layer_wall_images(std::vector<Vec3>& x, std::vector<Vec3>& normal, std::vector<double>& offset,
                              std::vector<char>& valid, const std::vector<const Wall*>& walls, double radius) {
  const std::size_t count = x.size();
  std::vector<WallPlane> planes;
  for (std::size_t p = 0; p < count; ++p) {
    if (!valid[p]) continue;
    for (const Wall* wall : walls) {
      planes.clear();
      wall->near_planes(x[p], radius, planes);
      for (const WallPlane& plane : planes) {
        x.push_back(plane.reflect(x[p]));
        normal.push_back(normal[p] - 2 * normal[p].dot(plane.normal) * plane.normal);
        offset.push_back(offset[p]);
        valid.push_back(1);
      }
    }
  }
}

std::vector<double> layer_curvature(const std::vector<Vec3>& x, const std::vector<Vec3>& normal,
                                    const std::vector<double>& offset, const std::vector<char>& valid, int n,
                                    double R, LayerCurvatureForm form, double offset_limit) {
  std::vector<double> out(n, 0.0);
  if (x.empty() || n == 0) return out;
  const CellList cells(x.data(), static_cast<int>(x.size()), Vec3::Constant(R));
  const NeighbourList near = find_neighbours(cells, x.data(), n, SearchSupport::sphere(R));
  for (int p = 0; p < n; ++p) {
    if (!valid[p]) continue;
    Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero();
    if (form == LayerCurvatureForm::slope_free) tangent_basis(normal[p], t1, t2);
    double weight = 0, mean_offset = 0, moment = 0;
    Eigen::Matrix3d fit = Eigen::Matrix3d::Zero();  // normal equations of (g1, g2, c)
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int k = near.begin(p); k < near.end(p); ++k) {
      const int j = near.neighbours[k];
      if (j == p || !valid[j] || normal[j].dot(normal[p]) <= 0) continue;
      const Vec3 r = x[j] - x[p];
      const double s = r.squaredNorm() / (R * R);
      if (s >= 1) continue;
      const double w = (1 - s) * (1 - s);
      const Vec3 tangential = r - r.dot(normal[p]) * normal[p];
      weight += w;
      mean_offset += w * offset[j];
      moment += w * tangential.squaredNorm();
      if (form == LayerCurvatureForm::slope_free) {
        const Eigen::Vector3d a(tangential.dot(t1), tangential.dot(t2), tangential.squaredNorm());
        fit += w * a * a.transpose();
        rhs += w * (offset[j] - offset[p]) * a;
      }
    }
    if (!(weight > 0) || !(moment > 0)) continue;  // a lone particle: no layer to compare with
    const double l2 = moment / weight;
    // The largest term: that of a particle offset_limit out of its neighbours' mean.
    const double largest = offset_limit > 0 ? 4 * offset_limit / l2 : std::numeric_limits<double>::infinity();
    if (form == LayerCurvatureForm::mean) {
      out[p] = std::clamp(4 * (mean_offset / weight - offset[p]) / l2, -largest, largest);
      continue;
    }
    // Scaled so that the three unknowns weigh alike (rho ~ the spacing, |rho|^2 its square).
    const Eigen::Vector3d scale(1 / std::sqrt(l2), 1 / std::sqrt(l2), 1 / l2);
    const Eigen::Matrix3d scaled = scale.asDiagonal() * fit * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scaled);
    if (!(eigen.eigenvalues()(0) > 1e-3 * eigen.eigenvalues()(2))) continue;  // g and c not fixed
    const Eigen::Vector3d solution = scale.asDiagonal() * scaled.ldlt().solve(scale.asDiagonal() * rhs);
    out[p] = std::clamp(4 * solution(2), -largest, largest);
  }
  return out;
}

}  // namespace ispg
