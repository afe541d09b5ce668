#include "framework/modules/stage.hpp"

namespace ispg {

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::BeginStep: return "begin_step";
    case Stage::Forces: return "forces";
    case Stage::Predict: return "predict";
    case Stage::Boundary: return "boundary";
    case Stage::Project: return "project";
    case Stage::Correct: return "correct";
    case Stage::Move: return "move";
    case Stage::EndStep: return "end_step";
  }
  return "?";
}

}  // namespace ispg
