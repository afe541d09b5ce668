#include "physics/verification/hydrostatic_reference.hpp"

#include <cmath>

#include "framework/core/error.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "physics/gravity/gravity_module.hpp"

namespace ispg {

Teuchos::ParameterList HydrostaticReference::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_real(v, "height", 1.0, "length", "H: height of the free surface above z = 0 (gravity along -z)", 0.0);
  return v;
}

HydrostaticReference::HydrostaticReference(const Teuchos::ParameterList& p, Simulation&)
    : height_(p.get<double>("height")) {}

void HydrostaticReference::initialise(Simulation& sim) {
  const auto* gravity = dynamic_cast<const GravityModule*>(sim.find_module("gravity"));
  if (!gravity) throw InputError("module hydrostatic_reference needs the gravity module in the case");
  const Vec3 g = gravity->acceleration();
  if (g.x() != 0 || g.y() != 0 || !(g.z() < 0))
    throw InputError("module hydrostatic_reference expects gravity along -z");
  g_ = -g.z();
  if (sim.step() == 0) initial_top_ = top_layer_height(sim);
}

// Mean height of the particles within half a spacing of the highest one.
double HydrostaticReference::top_layer_height(const Simulation& sim) const {
  const auto& ps = sim.particles();
  double top = -1e300;
  for (int p = 0; p < ps.num_owned(); ++p) top = std::max(top, ps.position()[p].z());
  top = sim.comm().max(top);
  double sum = 0, count = 0;
  for (int p = 0; p < ps.num_owned(); ++p)
    if (ps.position()[p].z() > top - 0.5 * ps.spacing()[p]) sum += ps.position()[p].z(), count += 1;
  return sim.comm().sum(sum) / sim.comm().sum(count);
}

void HydrostaticReference::run(Stage, Simulation& sim) {
  const auto& ps = sim.particles();
  double vmax = 0, h = 1e300;
  for (int p = 0; p < ps.num_owned(); ++p) {
    vmax = std::max(vmax, ps.velocity()[p].norm());
    h = std::min(h, ps.spacing()[p]);
  }
  speed_ratio_max_ = std::max(speed_ratio_max_, sim.comm().max(vmax) / std::sqrt(g_ * height_));
  drift_max_ = std::max(drift_max_, std::abs(top_layer_height(sim) - initial_top_) / sim.comm().min(h));
}

void HydrostaticReference::add_metrics(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  const double rho = sim.material().density;
  double err2 = 0, ref2 = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    const double exact = rho * g_ * (height_ - ps.position()[p].z());
    err2 += ps.volume()[p] * std::pow(ps.pressure()[p] - exact, 2);
    ref2 += ps.volume()[p] * exact * exact;
  }
  m.set("pressure_error_l2", std::sqrt(sim.comm().sum(err2) / sim.comm().sum(ref2)), "",
        "relative L2 error of the pressure against rho g (H - z)");
  m.set("speed_ratio_max", speed_ratio_max_, "", "max over the run of max |v| / sqrt(g H)");
  m.set("surface_drift_max", drift_max_, "spacing", "max over the run of the top layer's height change");
}

void HydrostaticReference::save_state(ModuleState& s) const {
  s["initial_top"] = initial_top_;
  s["speed_ratio_max"] = speed_ratio_max_;
  s["drift_max"] = drift_max_;
}

void HydrostaticReference::load_state(const ModuleState& s) {
  initial_top_ = s.at("initial_top");
  speed_ratio_max_ = s.at("speed_ratio_max");
  drift_max_ = s.at("drift_max");
}

}  // namespace ispg
