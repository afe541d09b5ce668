#include "physics/verification/sphere_shape_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/kernels/kernel_plane_moment.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "physics/verification/drop_volume.hpp"
#include "physics/verification/level_set_rays.hpp"

namespace ispg {

Teuchos::ParameterList SphereShapeReference::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_real(v, "colour_support", 4.0, "spacing",
           "Support of the colour function whose level set C = 1/2 is the measured surface (the header says why 4)",
           1.0, 16.0);
  add_integer(v, "directions", 200, "Directions from the centroid along which the surface radius is found", 6,
              100000);
  SampledMetrics::declare(v);
  return v;
}

SphereShapeReference::SphereShapeReference(const Teuchos::ParameterList& p, Simulation&)
    : colour_support_(p.get<double>("colour_support")),
      directions_(p.get<int>("directions")),
      kernel_(make_kernel("wendland_c2")),
      moment_ratio_(kernel_plane_moment_ratio(*kernel_)),
      sampled_(p) {}

SphereShapeReference::~SphereShapeReference() = default;

void SphereShapeReference::initialise(Simulation& sim) {
  if (sim.comm().size() > 1)
    throw InputError("module sphere_shape_reference runs on one MPI rank only (" + std::to_string(sim.comm().size()) +
                     " ranks requested): its colour function needs every particle near each surface point");
}

void SphereShapeReference::add_metrics(const Simulation& sim, Metrics& m) const {
  sampled_.add(sim.step(), m, [&](Metrics& now) { measure(sim, now); });
}

void SphereShapeReference::measure(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  const int n = ps.num_owned();
  if (n == 0) return;
  const DropVolume drop = drop_volume(sim);
  const double R = drop.radius;
  double h = 0;
  for (int p = 0; p < n; ++p) h = std::max(h, ps.spacing()[p]);
  const double a = colour_support_ * h;

  if (!rays_) rays_ = std::make_unique<LevelSetRays>(fibonacci_directions(directions_), 0.5 * h, 3.0 * R + a);
  const BatchedColour colour = particle_colour(ps.position().data(), ps.volume().data(), n, *kernel_, a);
  const std::vector<double> root = rays_->crossings(colour, drop.centroid, 1e-12 * R);
  // The level set lies (M2 / W2) a^2 / r inside a sphere of radius r (cap_shape_measure.hpp):
  // each ray's radius is lengthened by that for the enclosed volume.
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0, cubes = 0;
  for (int i = 0; i < directions_; ++i) {
    const double radius = root[i];
    lo = std::min(lo, radius);
    hi = std::max(hi, radius);
    sum += radius;
    const double corrected = radius > 0 ? radius + moment_ratio_ * a * a / radius : 0.0;
    cubes += corrected * corrected * corrected;
  }
  m.set("surface_radius_spread", (hi - lo) / R, "",
        "(max - min) radius of the colour level set about the centroid, over R (sphere of the volume)");
  const double mean = sum / directions_;
  const double shrinkage = mean > 0 ? moment_ratio_ * a * a / mean : 0.0;
  m.set("surface_radius_mean", (mean + shrinkage) / R, "",
        "mean radius of the colour level set, over R, corrected for the smoothing's shrinkage to first order");
  // The directions are of equal area (Fibonacci), so the volume of a body star-shaped about
  // its centroid is 4 pi / 3 times the mean of r^3.
  const double enclosed = 4.0 * kPi / 3.0 * cubes / directions_;
  m.set("surface_volume_error", enclosed / drop.volume - 1, "",
        "volume inside the colour level set (radii corrected as surface_radius_mean's) over the particles' "
        "volume, minus 1: whether the particles fill the volume they carry");
}

}  // namespace ispg
