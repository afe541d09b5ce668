#pragma once
// A Simulation of a case file of the source tree, its parameters validated and filled with
// defaults as `ispg run` does, for tests that drive a module's pieces directly.
#include <memory>
#include <stdexcept>
#include <string>

#include "framework/params/case_file.hpp"
#include "framework/params/validate.hpp"
#include "framework/run/case_schema.hpp"
#include "framework/run/simulation.hpp"
#include "physics/registry.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

/// `case_file` is a path relative to the source tree.
inline std::unique_ptr<Simulation> simulation_of_case(const std::string& case_file, const Communicator& comm) {
  const std::string path = std::string(ISPG_SOURCE_DIR) + "/" + case_file;
  auto input = params::read_case_file(path);
  params::validate_and_fill(input, case_valid_parameters(module_registry()), {path, ISPG_SOURCE_DIR});
  return std::make_unique<Simulation>(input, comm, module_registry());
}

/// The case's module "walls" with the particles classified (wall flags, normals), or an
/// exception when the case has none.
inline const WallsModule& classified_walls(Simulation& sim) {
  const auto* walls = dynamic_cast<const WallsModule*>(sim.find_module("walls"));
  if (walls == nullptr) throw std::runtime_error("the case has no module walls");
  walls->classify(sim.particles());
  return *walls;
}

}  // namespace ispg
