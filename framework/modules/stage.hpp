#pragma once
// The named stages of one time step, in the order the time loop runs them. A module
// hooks into the stages it needs; modules run in the order the case file lists them.
//
// The order follows the paper's step (Sections 3.2-3.5): body forces and the velocity
// prediction (Eq. 15-21), the free-surface and wall boundary values (Eq. 10-13), the
// pressure Poisson solve (Eq. 24-27), the velocity correction (Eq. 29) and the particle
// motion (Eq. 30-31).
#include <array>
#include <string>

namespace ispg {

enum class Stage {
  BeginStep,   ///< after the discretization (neighbours, shape functions) is current
  Forces,      ///< body forces and explicit force terms
  Predict,     ///< velocity prediction
  Boundary,    ///< boundary values (free-surface pressure, wall conditions)
  Project,     ///< pressure projection
  Correct,     ///< velocity correction
  Move,        ///< particle motion
  EndStep,     ///< diagnostics after the particles moved
};

inline constexpr std::array<Stage, 8> kAllStages = {Stage::BeginStep, Stage::Forces, Stage::Predict,
                                                    Stage::Boundary,  Stage::Project, Stage::Correct,
                                                    Stage::Move,      Stage::EndStep};

const char* stage_name(Stage stage);

}  // namespace ispg
