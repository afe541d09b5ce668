#include "physics/verification/oscillating_drop_reference.hpp"

#include <cmath>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/drop_volume.hpp"

namespace ispg {

Teuchos::ParameterList OscillatingDropReference::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_choice(v, "axis", "z", {"x", "y", "z"}, "Symmetry axis of the l = 2 deformation (theta is measured from it)");
  return v;
}

OscillatingDropReference::OscillatingDropReference(const Teuchos::ParameterList& p, Simulation&)
    : axis_(p.get<std::string>("axis")[0] - 'x') {}

void OscillatingDropReference::initialise(Simulation& sim) {
  if (!(sim.material().surface_tension > 0))
    throw InputError("module oscillating_drop_reference needs material.surface_tension > 0");
}

void OscillatingDropReference::add_metrics(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  const DropVolume drop = drop_volume(sim);
  const Vec3& c = drop.centroid;
  // r^2 P2(cos theta) = z^2 - (x^2 + y^2) / 2 = (3 z^2 - r^2) / 2, z along the axis.
  double q = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3 d = ps.position()[p] - c;
    q += ps.volume()[p] * 0.5 * (3 * d[axis_] * d[axis_] - d.squaredNorm());
  }
  const double R = drop.radius;
  const auto& mat = sim.material();
  const double omega = std::sqrt(8 * mat.surface_tension / (mat.density * R * R * R));
  const double nu = mat.kinematic_viscosity();
  m.set("drop_deformation", 5 * sim.comm().sum(q) / (4 * kPi * std::pow(R, 5)), "",
        "l = 2 amplitude a of r = R (1 + a P2(cos theta)), from the quadrupole moment");
  m.set("rayleigh_period", 2 * kPi / omega, "time", "2 pi / omega, omega^2 = 8 gamma / (rho R^3)");
  m.set("lamb_decay_time", nu > 0 ? R * R / (5 * nu) : 0.0, "time", "R^2 / (5 nu); 0 without viscosity");
}

}  // namespace ispg
