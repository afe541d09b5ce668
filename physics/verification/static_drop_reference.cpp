#include "physics/verification/static_drop_reference.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/drop_volume.hpp"

namespace ispg {

Teuchos::ParameterList StaticDropReference::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_real(v, "ambient_pressure", 0.0, "pressure", "The gas pressure outside the drop (the flow module's p_air)");
  return v;
}

StaticDropReference::StaticDropReference(const Teuchos::ParameterList& p, Simulation&)
    : ambient_(p.get<double>("ambient_pressure")) {}

void StaticDropReference::initialise(Simulation& sim) {
  if (!(sim.material().surface_tension > 0))
    throw InputError("module static_drop_reference needs material.surface_tension > 0");
  if (sim.step() == 0) initial_centroid_ = drop_volume(sim).centroid;
}

void StaticDropReference::run(Stage, Simulation& sim) {
  const auto& ps = sim.particles();
  double vmax = 0;
  for (int p = 0; p < ps.num_owned(); ++p) vmax = std::max(vmax, ps.velocity()[p].norm());
  capillary_max_ =
      std::max(capillary_max_, sim.material().viscosity * sim.comm().max(vmax) / sim.material().surface_tension);
}

void StaticDropReference::add_metrics(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  const DropVolume drop = drop_volume(sim);
  const Vec3& c = drop.centroid;
  const double R = drop.radius;
  double pv = 0, v = 0, vmax = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    vmax = std::max(vmax, ps.velocity()[p].norm());
    if ((ps.position()[p] - c).norm() >= R / 2) continue;
    pv += ps.volume()[p] * ps.pressure()[p];
    v += ps.volume()[p];
  }
  const double inside = sim.comm().sum(pv) / sim.comm().sum(v) - ambient_;
  const double reference = 2 * sim.material().surface_tension / R;
  m.set("laplace_pressure", inside, "pressure", "mean pressure within R/2 of the centroid, minus the ambient");
  m.set("laplace_reference", reference, "pressure", "2 gamma / R, R the radius of a sphere of the drop's volume");
  m.set("laplace_error", inside / reference - 1, "", "laplace_pressure / laplace_reference - 1");
  m.set("capillary_number", sim.material().viscosity * sim.comm().max(vmax) / sim.material().surface_tension, "",
        "mu max |v| / gamma: the spurious currents");
  m.set("capillary_number_max", capillary_max_, "", "the largest capillary_number so far");
  m.set("centroid_drift", (c - initial_centroid_).norm() / R, "", "distance the centroid moved, over R");
}

void StaticDropReference::save_state(ModuleState& s) const {
  s["initial_centroid_x"] = initial_centroid_.x();
  s["initial_centroid_y"] = initial_centroid_.y();
  s["initial_centroid_z"] = initial_centroid_.z();
  s["capillary_max"] = capillary_max_;
}

void StaticDropReference::load_state(const ModuleState& s) {
  initial_centroid_ = Vec3(s.at("initial_centroid_x"), s.at("initial_centroid_y"), s.at("initial_centroid_z"));
  capillary_max_ = s.at("capillary_max");
}

}  // namespace ispg
