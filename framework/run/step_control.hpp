#pragma once
// Pluggable choice of the time step. The modules state their stability limits
// (Module::max_time_step); a StepControl turns those into the next step.
#include <Teuchos_ParameterList.hpp>

#include <memory>

namespace ispg {

class StepControl {
 public:
  virtual ~StepControl() = default;
  /// The next step, given the previous one and the smallest limit the modules report
  /// (infinity if none). Never exceeds `remaining` (the time left to the end).
  virtual double next(double previous_dt, double module_limit, double remaining) const = 0;
};

/// Always the case's dt (clipped to the time left); the modules' limits are ignored
/// except that a limit below dt is reported by the time loop as a warning once.
class FixedStepControl : public StepControl {
 public:
  explicit FixedStepControl(double dt) : dt_(dt) {}
  double next(double previous_dt, double module_limit, double remaining) const override;

 private:
  double dt_;
};

/// safety * (smallest module limit), growing by at most `growth` per step and capped by
/// max_dt; the first step is the case's dt if that is smaller.
class AdaptiveStepControl : public StepControl {
 public:
  AdaptiveStepControl(double safety, double growth, double max_dt)
      : safety_(safety), growth_(growth), max_dt_(max_dt) {}
  double next(double previous_dt, double module_limit, double remaining) const override;

 private:
  double safety_, growth_, max_dt_;
};

/// From the validated `time` section.
std::unique_ptr<StepControl> make_step_control(const Teuchos::ParameterList& time);

}  // namespace ispg
