#include "geometry/surface/colour_curvature.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/error.hpp"
#include "framework/kernels/kernel_dispatch.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/kernels/kernel_plane_moment.hpp"
#include "framework/neighbours/cell_list.hpp"
#include "framework/neighbours/moving_point_neighbours.hpp"
#include "geometry/surface/curvature_averaging.hpp"
#include "geometry/surface/layer_curvature.hpp"

namespace ispg {

namespace {
// The Newton search for the level set stops moving a point once its step is below this
// fraction of its support. Newton converges quadratically: after a step of delta a the
// colour is off 1/2 by about |H| (delta a)^2 / 2, the point off the level set by about
// delta^2 a, 1e-12 of the support here (most points arrive in three or four of the six
// iterations). Measured against 1e-9 over 100 steps of tutorial 01 at 60 degrees: the
// surface tension took 0.81 of the time, and the last history row differed by at most
// 1.9e-5 relative but in the sums that are zero to round-off (angular momentum, the spin
// removed: benchmarks/results/compare-01_solder_cube_to_cap-newton-tolerance.txt).
constexpr double kNewtonTolerance = 1e-6;

// The colour's neighbour rows are searched once per estimate over the support plus this
// fraction of it and kept while the points move (moving_point_neighbours.hpp): the Newton
// steps to the level set, the second pass's images. Searching again at each of the up to
// 14 evaluations of an estimate took 18% of a cap run's time (tutorial 01, 11 per edge,
// perf); kept, with the kernel inlined, the surface tension took 0.58 of the time
// (benchmarks/results/compare-01_solder_cube_to_cap-322f7faa1c62-modified.txt, a build
// whose second pass started from the first's points).
constexpr double kSearchMargin = 0.15;

// The colour's points are shared among a rank's threads in chunks of this many.
constexpr int kPointsPerChunk = 8;
}  // namespace

ColourCurvature::ColourCurvature(ColourCurvatureSettings s) : settings_(std::move(s)) {
  if (!(settings_.support_radius > 0)) throw InputError("colour curvature: support_radius must be > 0 (a length)");
  if (settings_.averaging_radius < 0) throw InputError("colour curvature: averaging_radius must be >= 0 (0 = off)");
  kernel_ = make_kernel(settings_.kernel);
  if (kernel_->continuity() < 2)
    throw InputError("colour curvature: kernel '" + settings_.kernel +
                     "' is not twice continuously differentiable; the curvature takes second derivatives");
  shrinkage_ = kernel_plane_moment_ratio(*kernel_);  // M2 / W2 for support 1 (it scales with a^2)
  if (settings_.diffusion_correction && !(settings_.averaging_radius > 0))
    throw InputError("colour curvature: diffusion_correction needs averaging_radius > 0 (its Laplacian comes "
                     "from a second average)");
  if (settings_.layer_weight > 0 && !(settings_.layer_radius > 0))
    throw InputError("colour curvature: layer_weight needs layer_radius > 0 (a length)");
  if (settings_.curvature_scale > 0 && !(settings_.spacing > 0))
    throw InputError("colour curvature: curvature_scale needs the particle spacing (> 0)");
}

ColourCurvature::~ColourCurvature() = default;

SurfaceCurvature ColourCurvature::estimate(const SurfacePoints& in) const {
  const int total = static_cast<int>(in.position.size());
  const int n = in.num_evaluated;
  if (in.volume_position.empty() || in.volume_position.size() != in.volume.size())
    throw Error("colour curvature: needs the liquid's particles and volumes (SurfacePoints::volume_position, volume)");
  SurfaceCurvature out;
  out.mean_curvature.assign(n, 0.0);
  out.normal.assign(n, Vec3::Zero());
  if (total == 0) return out;

  // Per-point support radii: the first pass everywhere at support_radius, the second (if
  // asked for) on the scale of the surface.
  std::vector<double> radius(total, settings_.support_radius);
  const double a_max = std::max(settings_.support_radius, settings_.max_support_radius);
  const CellList cells(in.volume_position.data(), static_cast<int>(in.volume_position.size()),
                       Vec3::Constant(settings_.curvature_scale > 0 ? a_max : settings_.support_radius));
  using Colour = ColourSample;
  // The liquid behind wetting walls (the volume particles within the largest support of a
  // wall have images there).
  const WallImages images(in.wetting_walls, in.volume_position, in.volume, a_max);
  // The images' shear direction (the hint, then the level set's normal) and the lateral
  // curvature of the contact lines (0 in the first pass; wall_images.hpp).
  std::vector<Vec3> direction = in.outward_hint;
  std::vector<double> lateral(total, 0.0), next_lateral(total, 0.0);
  // C and its derivatives at the points y, point i with support radius[i] (the kernel
  // vanishes beyond each point's own). Only the points listed in `points` are evaluated
  // (the others keep a zero sample).
  // The largest support any pass uses (a second pass on the scale of the surface may grow
  // a point's support up to a_max).
  const double reach = settings_.curvature_scale > 0 ? a_max : settings_.support_radius;
  MovingPointNeighbours near(cells, in.position, reach, kSearchMargin);
  auto colour_at = [&](const std::vector<Vec3>& y, int order, const std::vector<int>& points) {
    near.follow(y, points);
    std::vector<Colour> c(y.size());
    dispatch_kernel(*kernel_, [&](auto kernel) {
      // The points are independent (each sums into its own sample, in the same order on
      // any number of threads, so the result does not depend on it). Dynamic chunks: a
      // point near a wetting wall also sums its images and costs several times one away.
      const int count = static_cast<int>(points.size());
#pragma omp parallel for schedule(dynamic, kPointsPerChunk)
      for (int k = 0; k < count; ++k) {
        const int p = points[k];
        const Vec3 support = Vec3::Constant(radius[p]);
        const double r2_max = radius[p] * radius[p];
        const auto [first, last] = near.row(p);
        Colour& sum = c[p];
        for (const LocalIndex* J = first; J != last; ++J) {
          const Vec3 r = y[p] - in.volume_position[*J];
          if (r.squaredNorm() >= r2_max) continue;
          const double v = in.volume[*J];
          if (order >= 2) {
            const KernelDerivatives w = kernel.template evaluate<2>(r, support);
            sum.value += v * w.value;
            sum.gradient += v * w.gradient;
            sum.hessian += v * w.hessian;
          } else {
            const KernelDerivatives w = kernel.template evaluate<1>(r, support);
            sum.value += v * w.value;
            sum.gradient += v * w.gradient;
          }
        }
        if (!images.empty()) images.add_colour(y[p], direction[p], lateral[p], *kernel_, radius[p], order, sum);
      }
    });
    return c;
  };
  std::vector<int> every_point(total);
  for (int p = 0; p < total; ++p) every_point[p] = p;
  std::vector<double> kappa(total, 0.0);
  std::vector<char> valid(total, 1);
  std::vector<double> offset(total, 0.0);        // (y - x) . n_out, for step 5
  std::vector<Vec3> normal(total, Vec3::Zero());  // n_out at every point, for step 5
  auto level_set_curvature = [&]() {
    // 1. The level set C = 1/2 along each point's colour gradient (Newton steps, each at
    // most a quarter of the support, for points that start far from it).
    // A point whose step has fallen below kNewtonTolerance of its support is on the level
    // set to round-off and is not evaluated again, nor is a point found invalid.
    std::vector<Vec3> y = in.position;
    std::fill(valid.begin(), valid.end(), 1);
    std::vector<int> moving = every_point;
    for (int iteration = 0; iteration < 6 && !moving.empty(); ++iteration) {
      const std::vector<Colour> c = colour_at(y, 1, moving);
      std::vector<int> still_moving;
      for (int p : moving) {
        const double g2 = c[p].gradient.squaredNorm();
        // A point well outside the level set is a protrusion narrower than the support (a
        // particle running ahead on a wall): its gradient leads back to the neck that joins
        // it to the body, whose concave curvature would give it a lower pressure than its
        // neighbours' and draw liquid out after it. Measured on a drop spreading on a pad
        // (11 per edge, 90 degrees): a lone first-layer particle two spacings ahead
        // (C = 0.14) took kappa = 1.67 against 2.6-2.9 around and slid away at five times
        // the speed of the rest. It takes its neighbours' average instead. The threshold
        // is below what a lattice's edges and corners read (C >= 0.35 on the relaxing
        // cube): with 1/2 they all lost their own curvature, the cube's edges stayed sharp
        // and the run blew up at t = 0.43.
        if (iteration == 0 && c[p].value < settings_.protrusion_colour) {
          valid[p] = 0;
          continue;
        }
        if (!(g2 > 0)) {
          valid[p] = 0;
          continue;
        }
        Vec3 step = -(c[p].value - 0.5) / g2 * c[p].gradient;
        const double limit = 0.25 * radius[p];
        if (step.norm() > limit) step *= limit / step.norm();
        y[p] += step;
        if (step.norm() > kNewtonTolerance * radius[p]) still_moving.push_back(p);
      }
      moving.swap(still_moving);
    }
    // 2. kappa = div n_out on the level set.
    const std::vector<Colour> c = colour_at(y, 2, every_point);
    for (int p = 0; p < total; ++p) {
      const Vec3& g = c[p].gradient;
      const double gn = g.norm();
      if (!valid[p] || !(gn > 0) || std::abs(c[p].value - 0.5) > 0.05) {
        valid[p] = 0;  // no level set near this point (an isolated particle, a thin thread)
        continue;
      }
      const double level_set = -(gn * gn * c[p].hessian.trace() - g.dot(c[p].hessian * g)) / (gn * gn * gn);
      // Smoothing shrinks a convex body: on a surface of curvature kappa the level set
      // C = 1/2 lies delta = kappa M2 / (2 W2) inside it (the colour the curved surface
      // removes from the kernel's central plane, to first order), and its curvature is
      // larger by (k1^2 + k2^2) delta, kappa^2 delta / 2 on a sphere. Corrected to first
      // order. (The exact relation for a ball, tabulated from the kernel, was measured
      // too: on cut-lattice spheres its bias was 3.9% and 1.8% at 10 and 20 per diameter
      // against 1.8% and 1.5% for this one.)
      const double shrinkage = shrinkage_ * radius[p] * radius[p];
      kappa[p] = settings_.shrinkage_correction ? level_set * (1 - level_set * level_set * shrinkage / 4) : level_set;
      normal[p] = -g / gn;
      offset[p] = (y[p] - in.position[p]).dot(normal[p]);
      if (!images.empty()) next_lateral[p] = images.lateral_curvature(y[p], c[p], radius[p]);
      if (p < n) out.normal[p] = normal[p];
    }
  };
  level_set_curvature();
  if (!images.empty() && settings_.curved_contact_lines) {
    // Again with the images moved about the contact lines' centres of curvature.
    for (int p = 0; p < total; ++p)
      if (valid[p]) {
        direction[p] = normal[p];
        lateral[p] = next_lateral[p];
      }
    level_set_curvature();
  }
  if (settings_.curvature_scale > 0) {
    // A cut lattice's facets are about sqrt(2 R h) wide (R the radius of curvature): the
    // support must span a few of them, which a support in spacings does only at one
    // resolution. Measured on cut-lattice spheres (verification.curvature): 6 spacings
    // were best at 10 per diameter, 8-10 at 20, beyond 10 at 40; all of them are
    // 2.7 sqrt(h R).
    const std::vector<double> first = average_curvature(in.position, in.outward_hint, kappa, valid, total,
                                                        std::max(settings_.averaging_radius, settings_.support_radius));
    for (int p = 0; p < total; ++p) {
      const double R = std::abs(first[p]) > 0 ? 2 / std::abs(first[p]) : a_max;
      radius[p] = std::clamp(settings_.curvature_scale * std::sqrt(settings_.spacing * R), settings_.support_radius, a_max);
    }
    level_set_curvature();
  }
  // 3. Averaging (over the surface points, at their own positions).
  if (settings_.diffusion_correction) {
    // 4. The average is needed at every point (the second average reads it), and the
    // diffusion time of each: the level set's M2 / (2 W2) a^2 plus the average's m / 4.
    std::vector<double> m;
    const std::vector<double> smoothed =
        average_curvature(in.position, in.outward_hint, kappa, valid, total, settings_.averaging_radius, &m);
    std::vector<double> diffusion_time(n);
    for (int p = 0; p < n; ++p) diffusion_time[p] = 0.5 * shrinkage_ * radius[p] * radius[p] + 0.25 * m[p];
    out.mean_curvature = undo_curvature_diffusion(in.position, in.outward_hint, smoothed, valid, n,
                                                  settings_.averaging_radius, diffusion_time, settings_.diffusion_form);
  } else if (settings_.averaging_radius > 0) {
    out.mean_curvature = average_curvature(in.position, in.outward_hint, kappa, valid, n, settings_.averaging_radius);
  } else {
    // No averaging: a point without an estimate of its own (a protrusion, no level set
    // near it) still takes its valid neighbours' average, over half the support, as it
    // would with averaging; a curvature of 0 would give it the ambient pressure, and the
    // pressure gradient towards it would draw liquid out (tutorial 01 at 60 degrees
    // without averaging had up to 4 such points at a time near the contact line).
    bool any_invalid = false;
    for (int p = 0; p < n; ++p) any_invalid = any_invalid || !valid[p];
    const std::vector<double> fill =
        any_invalid ? average_curvature(in.position, in.outward_hint, kappa, valid, n, 0.5 * settings_.support_radius)
                    : std::vector<double>();
    for (int p = 0; p < n; ++p) out.mean_curvature[p] = valid[p] ? kappa[p] : fill[p];
  }
  if (settings_.layer_weight > 0) {
    std::vector<double> layer;
    if (settings_.layer_wall_images && !in.wetting_walls.empty()) {
      // The layer and its mirror images across the wetting walls (every point, own and ghost).
      std::vector<Vec3> x = in.position, layer_normal = normal;
      std::vector<double> layer_offset = offset;
      std::vector<char> layer_valid = valid;
      std::vector<const Wall*> walls;
      for (const WettingWall& w : in.wetting_walls) walls.push_back(w.wall);
      append_layer_wall_images(x, layer_normal, layer_offset, layer_valid, walls, settings_.layer_radius);
      layer = layer_curvature(x, layer_normal, layer_offset, layer_valid, n, settings_.layer_radius,
                              settings_.layer_form, settings_.layer_offset_limit);
    } else {
      layer = layer_curvature(in.position, normal, offset, valid, n, settings_.layer_radius, settings_.layer_form,
                              settings_.layer_offset_limit);
    }
    for (int p = 0; p < n; ++p) out.mean_curvature[p] += settings_.layer_weight * layer[p];
  }
  for (int p = 0; p < n; ++p) out.failed_points += !valid[p];
  return out;
}

}  // namespace ispg
