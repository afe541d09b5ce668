#include "framework/modules/module.hpp"

namespace ispg {

const ModuleFactory* find_module(const ModuleRegistry& registry, const std::string& name) {
  for (const auto& m : registry)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace ispg
