#pragma once
// Module "hydrostatic_reference": compares a fluid column at rest under gravity with the
// exact state v = 0, p = rho |g| (H - z) (H the free-surface height, z along -g). Metrics:
//   pressure_error_l2      relative L2 error of the particle pressures (volume-weighted)
//   speed_ratio_max        max over the run of max |v| / sqrt(|g| H)
//   surface_drift_max      max over the run of |mean height of the top layer - its initial
//                          value| / spacing
// Gravity comes from the gravity module, which the case must list.
#include <Teuchos_ParameterList.hpp>

#include "framework/modules/module.hpp"

namespace ispg {

class HydrostaticReference : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  HydrostaticReference(const Teuchos::ParameterList& params, Simulation& sim);

  std::vector<Stage> stages() const override { return {Stage::EndStep}; }
  void initialise(Simulation& sim) override;
  void run(Stage stage, Simulation& sim) override;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;
  void save_state(ModuleState& state) const override;
  void load_state(const ModuleState& state) override;

 private:
  double top_layer_height(const Simulation& sim) const;

  double height_;
  double g_ = 0.0;
  double initial_top_ = 0.0;
  double speed_ratio_max_ = 0.0;
  double drift_max_ = 0.0;
};

}  // namespace ispg
