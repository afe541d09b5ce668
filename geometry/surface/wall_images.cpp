#include "geometry/surface/wall_images.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/kernels/kernel_dispatch.hpp"
#include "geometry/walls/wall.hpp"

namespace ispg {

namespace {
// At most this many images per particle along the arc its cell maps to (add_colour says
// why there are several); a longer arc gets them more than a spacing apart.
constexpr int kMaxArcImages = 64;
// An arc no longer than a spacing by more than this fraction of one is one image.
constexpr double kArcRoundOff = 1e-9;
// At most this many images per side of a particle's scaled cell (sphere_disc).
constexpr int kMaxDiscImages = 8;

}  // namespace

WallImages::WallImages(std::vector<WettingWall> walls, const std::vector<Vec3>& liquid,
                       const std::vector<double>& volume, double reach)
    : walls_(std::move(walls)), liquid_(liquid), volume_(volume) {
  if (liquid_.size() != volume_.size()) throw Error("wall images: one volume per liquid particle expected");
  spacing_.resize(volume_.size());
  for (std::size_t j = 0; j < volume_.size(); ++j) spacing_[j] = std::cbrt(volume_[j]);
  for (const WettingWall& w : walls_) {
    if (w.wall == nullptr) throw Error("wall images: a wetting wall without a wall");
    if (!(w.contact_angle > 0 && w.contact_angle < kPi))
      throw InputError("wall images: the contact angle of wall '" + w.wall->name() + "' must lie in (0, 180) degrees");
    cot_.push_back(std::cos(w.contact_angle) / std::sin(w.contact_angle));
    std::vector<double> distance(liquid_.size());
    for (std::size_t j = 0; j < liquid_.size(); ++j) distance[j] = w.wall->signed_distance(liquid_[j]);
    // The first layer's lift (header): the mean of d - s / 2 over the particles within one
    // own spacing s = V^(1/3) of the wall, at most the smallest such d.
    double lift = 0, layer_volume = 0, closest = reach;
    if (w.first_layer_lift > 0)
      for (std::size_t j = 0; j < liquid_.size(); ++j) {
        const double d = distance[j], s = spacing_[j];
        if (d >= 0 && d < s) {
          lift += volume_[j] * (d - 0.5 * s);
          layer_volume += volume_[j];
          closest = std::min(closest, d);
        }
      }
    lift_.push_back(layer_volume > 0 ? w.first_layer_lift * std::clamp(lift / layer_volume, 0.0, closest) : 0.0);
    // The particles within reach of the raised plane; for sphere_ball also the lattice's
    // spacing, the mean spacing of the first layer (of all the particles if none is within
    // its own spacing of the wall), and the deepest the images reach behind the raised
    // plane (their cells' bottom).
    const bool ball = w.continuation == ContactLineContinuation::sphere_ball;
    std::vector<int> near;
    double first = 0, all = 0, deepest = 0;
    int n_first = 0;
    for (std::size_t j = 0; j < liquid_.size(); ++j) {
      const double above_plane = distance[j] - lift_.back();
      if (above_plane < reach) {
        near.push_back(static_cast<int>(j));
        if (ball) deepest = std::max(deepest, above_plane + 0.5 * spacing_[j]);
      }
      if (!ball) continue;
      all += spacing_[j];
      if (distance[j] >= 0 && distance[j] < spacing_[j]) {
        first += spacing_[j];
        ++n_first;
      }
    }
    image_depth_.push_back(deepest);
    ball_spacing_.push_back(!ball ? 0.0 : n_first > 0 ? first / n_first : (liquid_.empty() ? 0.0 : all / liquid_.size()));
    near_.push_back(std::move(near));
  }
}

void WallImages::add_colour(const Vec3& y, const Vec3& outward, double lateral_curvature, const Kernel& kernel,
                            double support, int order, ColourSample& c) const {
  const Vec3 a = Vec3::Constant(support);
  const double a2 = support * support;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    WallPointQuery q = walls_[w].wall->query(y);
    // The images are reflected across the wall's plane raised by the first layer's lift
    // (header), as if the wall were there.
    q.closest_point += lift_[w] * q.normal;
    q.signed_distance -= lift_[w];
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
    const bool disc = walls_[w].continuation == ContactLineContinuation::sphere_disc;
    const bool sphere = radial && lateral_curvature > 0 &&
                        walls_[w].continuation != ContactLineContinuation::tangent;
    const double theta = walls_[w].contact_angle;
    const double r_b = sphere ? 1.0 / lateral_curvature + q.signed_distance * cot_[w] : 0.0;
    const double R = r_b / std::sin(theta), z_c = -R * std::cos(theta);
    // Far from the imposed angle (header): the weight of the sphere's move against the tangent's.
    double w_sphere = 1.0;
    if (sphere && walls_[w].sphere_blend > 0) {
      const double norm = outward.norm();
      const double up = outward.dot(n_w) / norm, sin_alpha = length / norm;
      const double R_own = 1.0 / (lateral_curvature * sin_alpha);  // the point's own sphere
      const double z_own = q.signed_distance - R_own * up;          // its centre above the wall
      const double theta_own = std::acos(std::clamp(-z_own / R_own, -1.0, 1.0));
      w_sphere = std::clamp(1.0 - std::abs(theta_own - theta) / walls_[w].sphere_blend, 0.0, 1.0);
    }
    // The squared radii r_s(d)^2 and r_s(-d)^2 of the sphere's sections at height d above
    // and depth d below the wall (the header: sphere continuation); either is <= 0 where
    // the sphere has no section there.
    const auto section_radii_squared = [&](double d) {
      return std::pair<double, double>{R * R - (d - z_c) * (d - z_c), R * R - (d + z_c) * (d + z_c)};
    };
    // How far an image at depth d moves radially (away from the centre when positive);
    // radii: section_radii_squared(d), worked out once per particle for this and the disc.
    const auto radial_move = [&](double d, const std::pair<double, double>& radii) {
      const double tangent = sign * 2.0 * cot_[w] * d;
      if (!sphere) return tangent;
      const auto [above, below] = radii;
      if (!(above > 0 && below > 0)) return tangent;
      const double along_sphere = std::sqrt(below) - std::sqrt(above);
      return w_sphere < 1.0 ? w_sphere * along_sphere + (1.0 - w_sphere) * tangent : along_sphere;
    };
    if (sphere && walls_[w].continuation == ContactLineContinuation::sphere_ball && ball_spacing_[w] > 0) {
      // The contact line of the point's own sphere (centred on its normal's line at
      // 1 / (k sin alpha), as the blend's), not r_b above: the ball's size, unlike the
      // images' move, depends on it directly, and r_b = 1 / k + d cot(theta) is the tangent
      // extrapolation (at 90 degrees the section's own radius at the point's height).
      const double norm = outward.norm();
      const double up = outward.dot(n_w) / norm, sin_alpha = length / norm;
      const double R_own = 1.0 / (lateral_curvature * sin_alpha);
      const double z_own = q.signed_distance - R_own * up;
      const double base2 = R_own * R_own - z_own * z_own;
      const double r_base = base2 > 0 ? std::sqrt(base2) : r_b;
      const double R_ball = r_base / std::sin(theta);
      add_ball_colour(y, q, centre, R_ball, -R_ball * std::cos(theta), kernel, support, order, ball_spacing_[w],
                      image_depth_[w], c);
    }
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
        const std::pair<double, double> radii = sphere ? section_radii_squared(d) : std::pair<double, double>{};
        const double move = radial ? radial_move(d, radii) : 0.0;
        const Vec3 offset = y - liquid_[j];
        const Vec3 lateral = offset - offset.dot(n_w) * n_w;
        const double beyond = support + (radial ? std::abs(move) : reach_along * d);
        if (!radial && lateral.squaredNorm() >= beyond * beyond) continue;
        double volume = volume_[j];
        // One image's colour (the volume is the particle's share of it).
        const auto add_image = [&](const Vec3& image) {
          const Vec3 r = y - image;
          if (r.squaredNorm() >= a2) return;
          const KernelDerivatives kw =
              order >= 2 ? inline_kernel.template evaluate<2>(r, a) : inline_kernel.template evaluate<1>(r, a);
          c.value += volume * kw.value;
          c.gradient += volume * kw.gradient;
          if (order >= 2) c.hessian += volume * kw.hessian;
        };
        if (!radial) {
          add_image(liquid_[j] - 2.0 * d * n_w + d * shear);
          continue;
        }
        const Vec3 foot = liquid_[j] - d * n_w - centre;  // in the wall's plane, from the centre
        // The map r -> r + move widens the particle's cell (width s = V^(1/3), angle
        // s / r about the centre) by the Jacobian (r + move) / r. A cell that reaches the
        // centre (r < s/2) is taken as one at s/2, and its angle grows to the whole circle
        // as r goes to 0. One image would carry that widened volume at a single point (a
        // particle 1e-3 s from the centre of a lattice cap took 1e12 times its volume:
        // tests/unit/test_wall_images.cpp, a lifted layer), so the images are spread
        // along the arc the cell maps to, one per particle spacing of it, the volume
        // shared. (Two spacings apart, a quarter of the tutorial's colour support, the
        // 60-degree cap of tutorial 01 stood at h +1.15%, w +1.13% at 7.7 ms, against
        // +0.67%, +0.67% at 8 ms one spacing apart:
        // benchmarks/results/cap-11-per-edge-first-layer-and-arc-images-52e92ca.txt.)
        const double s = spacing_[j];
        const double r2 = foot.squaredNorm();
        if (disc && sphere && w_sphere == 1.0 && move > 0) {
          // The section at height d (radius r_s(d)) scaled to the one at depth d (r_s(-d)):
          // the cell of side s becomes one of side lambda s, as n x n images (the header:
          // sphere disc). The cull: the images lie within lambda s of the scaled foot.
          const auto [above, below] = radii;
          if (above > 0 && below > 0) {
            const double lambda = std::sqrt(below / above);
            const int n = std::clamp(static_cast<int>(std::ceil(lambda - kArcRoundOff)), 1, kMaxDiscImages);
            const double share = volume * lambda * lambda / (n * n);
            const double r = std::sqrt(r2);
            const Vec3 e_r = r > 0 ? Vec3(foot / r) : Vec3(along);
            const Vec3 e_t = n_w.cross(e_r);
            const Vec3 mid = centre + lambda * foot - d * n_w;
            const Vec3 to_mid = y - mid;
            const double lateral_mid = (to_mid - to_mid.dot(n_w) * n_w).norm();
            if (lateral_mid >= support + lambda * s) continue;
            const double step = lambda * s / n;
            volume = share;  // add_image's volume: this particle's share per image
            for (int i_r = 0; i_r < n; ++i_r)
              for (int i_t = 0; i_t < n; ++i_t)
                add_image(mid + ((i_r + 0.5) * step - 0.5 * lambda * s) * e_r +
                          ((i_t + 0.5) * step - 0.5 * lambda * s) * e_t);
            continue;
          }
        }
        // The cull: away from the centre the arc reaches at most s/2 + |move| beyond the
        // radial image (its half length (s / r)(r + move) / 2 with r >= s/2).
        const double arc_beyond = beyond + 0.5 * s + std::abs(move);
        if (r2 >= 0.25 * s * s && lateral.squaredNorm() >= arc_beyond * arc_beyond) continue;
        const double r = std::sqrt(r2);
        const double moved = r + move;
        if (!(r > 0) || !(moved > 0)) continue;  // an image through the centre: none
        const double r_cell = std::max(r, 0.5 * s);
        const double angle = r < 0.5 * s ? 2.0 + (2.0 * kPi - 2.0) * (1.0 - 2.0 * r / s) : s / r;
        // The arc's length in spacings is exactly 1 + move / r where the cell does not reach
        // the centre: where move is 0 (theta = 90 degrees, cot of the order of 1e-17) the
        // ceiling of its rounded value made one image or two by round-off, and a change
        // that only reordered sums moved the curvature of test_wall_images' 90-degree caps
        // by 3e-3 of its bias. kArcRoundOff takes such an arc as one spacing long.
        const int count =
            std::clamp(static_cast<int>(std::ceil(angle * moved / s - kArcRoundOff)), 1, kMaxArcImages);
        volume *= (r_cell + move) / r_cell / count;
        const Vec3 e_r = foot / r;
        if (count == 1) {
          add_image(centre + moved * e_r - d * n_w);
          continue;
        }
        // The images sit at beta = angle ((i + 1/2) / count - 1/2), symmetric about e_r, so
        // they come in pairs +-beta, one step of angle / count apart: the cosines and sines
        // follow by rotating one step at a time from the middle, and a cap run calls one
        // sincos per particle instead of one per image (sincos took 9.7% of the run:
        // perf over 100 steps of tutorial 01 at 60 degrees; the surface tension's time
        // fell to 0.874 of it, benchmarks/results/compare-01_solder_cube_to_cap-arc-
        // image-rotation.txt).
        const Vec3 e_t = n_w.cross(e_r);
        const Vec3 mid = centre + moved * e_r - d * n_w;
        const Vec3 u = moved * e_r, v = moved * e_t;  // the image at beta is mid + (cos - 1) u + sin v
        // The half step's sine and cosine give the step's (double angle), and the first
        // beta > 0 is the step for an odd count (the middle image at beta = 0), the half
        // step for an even one.
        const double half_step = 0.5 * angle / count;
        const double cos_half = std::cos(half_step), sin_half = std::sin(half_step);
        const double cos_step = 1.0 - 2.0 * sin_half * sin_half, sin_step = 2.0 * sin_half * cos_half;
        double cos_beta = count % 2 == 1 ? cos_step : cos_half;
        double sin_beta = count % 2 == 1 ? sin_step : sin_half;
        if (count % 2 == 1) add_image(mid);
        for (int pair = 0; pair < count / 2; ++pair) {
          const Vec3 radial_part = mid + (cos_beta - 1.0) * u;
          add_image(radial_part + sin_beta * v);
          add_image(radial_part - sin_beta * v);
          const double next_cos = cos_beta * cos_step - sin_beta * sin_step;
          sin_beta = sin_beta * cos_step + cos_beta * sin_step;
          cos_beta = next_cos;
        }
      }
    });
  }
}

void WallImages::add_ball_colour(const Vec3& y, const WallPointQuery& q, const Vec3& centre, double R, double z_c,
                                 const Kernel& kernel, double support, int order, double spacing,
                                 double below, ColourSample& c) const {
  const Vec3& n = q.normal;
  // The wall's own axes (the same for every point of a plane wall): the lattice does not
  // move with the point.
  int axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  const Vec3 e1 = n.cross(Vec3::Unit(axis)).normalized(), e2 = n.cross(e1);
  const Vec3 origin = q.closest_point - q.closest_point.dot(e1) * e1 - q.closest_point.dot(e2) * e2;
  const Vec3 ball_centre = centre + z_c * n;
  const Vec3 a = Vec3::Constant(support);
  const double a2 = support * support, node_volume = spacing * spacing * spacing;
  const Vec3 from_origin = y - origin;
  const double u = from_origin.dot(e1) / spacing, v = from_origin.dot(e2) / spacing;
  dispatch_kernel(kernel, [&](auto inline_kernel) {
    for (int layer = static_cast<int>(std::ceil(below / spacing - 1e-9));; ++layer) {
      const double depth = (layer + 0.5) * spacing;
      const double vertical = q.signed_distance + depth;
      if (vertical >= support) break;
      const double rho = std::sqrt(a2 - vertical * vertical) / spacing;  // the support's circle, in spacings
      for (int i = static_cast<int>(std::ceil(u - rho)); i <= static_cast<int>(std::floor(u + rho)); ++i) {
        const double half = std::sqrt(std::max(rho * rho - (i - u) * (i - u), 0.0));
        for (int j = static_cast<int>(std::ceil(v - half)); j <= static_cast<int>(std::floor(v + half)); ++j) {
          const Vec3 x = origin + (i * spacing) * e1 + (j * spacing) * e2 - depth * n;
          const double weight = std::clamp(0.5 + (R - (x - ball_centre).norm()) / spacing, 0.0, 1.0);
          if (!(weight > 0)) continue;
          const Vec3 r = y - x;
          if (r.squaredNorm() >= a2) continue;
          const KernelDerivatives kw =
              order >= 2 ? inline_kernel.template evaluate<2>(r, a) : inline_kernel.template evaluate<1>(r, a);
          const double volume = weight * node_volume;
          c.value += volume * kw.value;
          c.gradient += volume * kw.gradient;
          if (order >= 2) c.hessian += volume * kw.hessian;
        }
      }
    }
  });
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
