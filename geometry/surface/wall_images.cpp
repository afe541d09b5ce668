#include "geometry/surface/wall_images.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/kernels/kernel_dispatch.hpp"
#include "geometry/walls/wall.hpp"

namespace ispg {

WallImages::WallImages(std::vector<WettingWall> walls, const std::vector<Vec3>& liquid,
                       const std::vector<double>& volume, double reach)
    : walls_(std::move(walls)), liquid_(liquid), volume_(volume) {
  if (liquid_.size() != volume_.size()) throw Error("wall images: one volume per liquid particle expected");
  for (const WettingWall& w : walls_) {
    if (w.wall == nullptr) throw Error("wall images: a wetting wall without a wall");
    if (!(w.contact_angle > 0 && w.contact_angle < kPi))
      throw InputError("wall images: the contact angle of wall '" + w.wall->name() + "' must lie in (0, 180) degrees");
    cot_.push_back(std::cos(w.contact_angle) / std::sin(w.contact_angle));
    std::vector<int> near;
    for (std::size_t j = 0; j < liquid_.size(); ++j)
      if (w.wall->signed_distance(liquid_[j]) < reach) near.push_back(static_cast<int>(j));
    near_.push_back(std::move(near));
  }
}

void WallImages::add_colour(const Vec3& y, const Vec3& outward, double lateral_curvature, const Kernel& kernel,
                            double support, int order, ColourSample& c) const {
  const Vec3 a = Vec3::Constant(support);
  const double a2 = support * support;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const WallPointQuery q = walls_[w].wall->query(y);
    if (q.signed_distance >= support) continue;  // every image lies behind the wall
    const Vec3& n_w = q.normal;
    // t_w: the along-wall part of the outward normal; its length fades the shear out
    // where the normal is nearly the wall's (the header says why that is harmless).
    Vec3 along = outward - outward.dot(n_w) * n_w;
    const double length = along.norm();
    const bool radial = lateral_curvature != 0 && length >= kMinAlongWall;
    along /= std::max(length, kMinAlongWall);
    const Vec3 shear = 2.0 * cot_[w] * along;
    // The centre of curvature of the section parallel to the wall, in the wall's plane.
    const Vec3 centre = q.closest_point - along / (radial ? lateral_curvature : 1.0);
    const double sign = lateral_curvature < 0 ? -1.0 : 1.0;
    // The sphere through a convex contact line (the header: sphere continuation).
    const bool sphere =
        radial && lateral_curvature > 0 && walls_[w].continuation == ContactLineContinuation::sphere;
    const double theta = walls_[w].contact_angle;
    const double r_b = sphere ? 1.0 / lateral_curvature + q.signed_distance * cot_[w] : 0.0;
    const double R = r_b / std::sin(theta), z_c = -R * std::cos(theta);
    // How far an image at depth d moves radially (away from the centre when positive).
    const auto radial_move = [&](double d) {
      const double tangent = sign * 2.0 * cot_[w] * d;
      if (!sphere) return tangent;
      const double above = R * R - (d - z_c) * (d - z_c), below = R * R - (d + z_c) * (d + z_c);
      return above > 0 && below > 0 ? std::sqrt(below) - std::sqrt(above) : tangent;
    };
    const double reach_along = 2.0 * std::abs(cot_[w]);  // the shear moves an image by at most this d
    // The kernel inlined (kernel_dispatch.hpp): this loop runs over every particle near the
    // wall for every surface point near it, at each Newton step.
    dispatch_kernel(kernel, [&](auto inline_kernel) {
      for (int j : near_[w]) {
        const double d = (liquid_[j] - q.closest_point).dot(n_w);
        if (d < 0) continue;  // a particle pushed behind the wall has no image
        // Culls (they skip only images outside the support): the image lies d behind the
        // plane, y is q.signed_distance in front of it; along the wall the image is within
        // |move| (radial) or 2 d |cot| (shear) of the particle.
        if (d + q.signed_distance >= support) continue;
        const double move = radial ? radial_move(d) : 0.0;
        const Vec3 offset = y - liquid_[j];
        const Vec3 lateral = offset - offset.dot(n_w) * n_w;
        const double beyond = support + (radial ? std::abs(move) : reach_along * d);
        if (lateral.squaredNorm() >= beyond * beyond) continue;
        Vec3 image;
        double volume = volume_[j];
        if (radial) {
          const Vec3 foot = liquid_[j] - d * n_w - centre;  // in the wall's plane, from the centre
          const double r = foot.norm();
          const double moved = r + move;
          if (!(r > 0) || !(moved > 0)) continue;  // an image through the centre: none
          image = centre + foot * (moved / r) - d * n_w;
          volume *= moved / r;
        } else {
          image = liquid_[j] - 2.0 * d * n_w + d * shear;
        }
        const Vec3 r = y - image;
        if (r.squaredNorm() >= a2) continue;
        const KernelDerivatives k =
            order >= 2 ? inline_kernel.template evaluate<2>(r, a) : inline_kernel.template evaluate<1>(r, a);
        c.value += volume * k.value;
        c.gradient += volume * k.gradient;
        if (order >= 2) c.hessian += volume * k.hessian;
      }
    });
  }
}

double WallImages::lateral_curvature(const Vec3& y, const ColourSample& c, double support) const {
  const double g = c.gradient.norm();
  if (!(g > 0)) return 0.0;
  const Vec3 n = -c.gradient / g;
  double best = support;
  double k = 0.0;
  for (const WettingWall& w : walls_) {
    const WallPointQuery q = w.wall->query(y);
    if (q.signed_distance >= best) continue;
    best = q.signed_distance;
    const Vec3 along = n - n.dot(q.normal) * q.normal;
    const double length = along.norm();
    if (length < kMinAlongWall) {
      k = 0.0;
      continue;
    }
    const Vec3 e = q.normal.cross(n).normalized();
    const double normal_curvature = -e.dot(c.hessian * e) / g;
    k = std::clamp(normal_curvature / length, -1.0 / support, 1.0 / support);
  }
  return k;
}

}  // namespace ispg
