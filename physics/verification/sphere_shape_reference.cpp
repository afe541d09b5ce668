#include "physics/verification/sphere_shape_reference.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/drop_volume.hpp"
#include "physics/verification/sphere_shape_measure.hpp"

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
    : measure_(std::make_unique<SphereShapeMeasure>(p.get<double>("colour_support"), p.get<int>("directions"))),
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
  double h = 0;
  for (int p = 0; p < n; ++p) h = std::max(h, ps.spacing()[p]);
  const SphereShape shape = measure_->measure(ps.position(), ps.volume(), n, h, drop.centroid, drop.volume);
  m.set("surface_radius_spread", shape.radius_spread, "",
        "(max - min) radius of the colour level set about the centroid, over R (sphere of the volume)");
  m.set("surface_radius_mean", shape.mean_radius, "",
        "mean radius of the colour level set, over R, corrected for the smoothing's shrinkage to first order");
  m.set("surface_volume_error", shape.volume_error, "",
        "volume inside the colour's level set at half its interior plateau (radii corrected as "
        "surface_radius_mean's) over the particles' volume, minus 1: whether the particles fill the volume "
        "they carry");
}

}  // namespace ispg
