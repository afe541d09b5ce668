#pragma once
// A Simulation of a case file of the source tree, its parameters validated and filled with
// defaults as `ispg run` does, for tests that drive a module's pieces directly.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/params/case_file.hpp"
#include "framework/params/validate.hpp"
#include "framework/run/case_schema.hpp"
#include "framework/run/simulation.hpp"
#include "physics/registry.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

/// The validated parameters of a case file, with `overrides` ("key=value", as `ispg run
/// --set`) applied; `case_file` is a path relative to the source tree.
inline Teuchos::ParameterList case_input(const std::string& case_file, const std::vector<std::string>& overrides = {}) {
  const std::string path = std::string(ISPG_SOURCE_DIR) + "/" + case_file;
  auto input = params::read_case_file(path);
  const auto valid = case_valid_parameters(module_registry());
  if (!overrides.empty()) params::apply_overrides(input, valid, overrides);
  params::validate_and_fill(input, valid, {path, ISPG_SOURCE_DIR});
  return input;
}

/// The Simulation of case_input(case_file, overrides).
inline std::unique_ptr<Simulation> simulation_of_case(const std::string& case_file, const Communicator& comm,
                                                      const std::vector<std::string>& overrides = {}) {
  return std::make_unique<Simulation>(case_input(case_file, overrides), comm, module_registry());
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
