#pragma once
// Module "gravity": the body force g of Eq. (1) and (6), added in the Forces stage to the
// shared particle field "body_acceleration" that the flow module integrates (the term
// F^g of Eq. 21). It reports the explicit-force step limit sqrt(h / |g|) to the step control
// (a particle falls at most about half a spacing per step at safety 1).
#include <Teuchos_ParameterList.hpp>

#include "framework/core/types.hpp"
#include "framework/modules/module.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

class GravityModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  GravityModule(const Teuchos::ParameterList& params, Simulation& sim);

  std::vector<Stage> stages() const override { return {Stage::Forces}; }
  void run(Stage stage, Simulation& sim) override;
  double max_time_step(const Simulation& sim) const override;

  const Vec3& acceleration() const { return g_; }

 private:
  Vec3 g_;
  VectorFieldId body_acceleration_;
};

}  // namespace ispg
