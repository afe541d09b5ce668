#include "framework/modules/metrics.hpp"

#include <cmath>

namespace ispg {

std::optional<double> Metric::relative_error() const {
  if (!reference) return std::nullopt;
  const double diff = std::abs(value - *reference);
  return *reference == 0.0 ? diff : diff / std::abs(*reference);
}

Metric& Metrics::set(const std::string& name, double value, const std::string& unit,
                     const std::string& description) {
  for (auto& m : metrics_)
    if (m.name == name) {
      m.value = value;
      if (!unit.empty()) m.unit = unit;
      if (!description.empty()) m.description = description;
      return m;
    }
  metrics_.push_back(Metric{name, value, unit, description, std::nullopt, "", true});
  return metrics_.back();
}

const Metric* Metrics::find(const std::string& name) const {
  for (const auto& m : metrics_)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace ispg
