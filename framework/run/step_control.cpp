#include "framework/run/step_control.hpp"

#include <algorithm>
#include <cmath>

namespace ispg {

namespace {
// Do not leave a sliver of a step before the end time: stretch the last full step instead.
double clip_to_end(double dt, double remaining) {
  if (dt >= remaining) return remaining;
  if (dt > 0.5 * remaining) return 0.5 * remaining;
  return dt;
}
}  // namespace

double FixedStepControl::next(double, double, double remaining) const {
  if (dt_ * (1.0 + 1e-9) >= remaining) return remaining;
  return dt_;
}

double AdaptiveStepControl::next(double previous_dt, double module_limit, double remaining) const {
  double dt = std::min(max_dt_, growth_ * previous_dt);
  if (std::isfinite(module_limit)) dt = std::min(dt, safety_ * module_limit);
  return clip_to_end(dt, remaining);
}

std::unique_ptr<StepControl> make_step_control(const Teuchos::ParameterList& time) {
  if (time.get<std::string>("step_control") == "fixed")
    return std::make_unique<FixedStepControl>(time.get<double>("dt"));
  return std::make_unique<AdaptiveStepControl>(time.get<double>("safety"), time.get<double>("growth"),
                                               time.get<double>("max_dt"));
}

}  // namespace ispg
