#pragma once
// Named scalar results of a run (errors, heights, energies). A metric may carry a
// reference value computed from a formula; summary.json then reports the relative error.
#include <optional>
#include <string>
#include <vector>

namespace ispg {

struct Metric {
  std::string name;
  double value = 0.0;
  std::string unit;
  std::string description;
  std::optional<double> reference;  ///< analytic or published value, if the case has one
  std::string reference_source;     ///< where the reference comes from (formula, table)
  bool in_history = true;           ///< also a column of history.csv

  /// |value - reference| / |reference| (absolute error if the reference is 0).
  std::optional<double> relative_error() const;
};

class Metrics {
 public:
  /// Sets (or replaces) a metric; returns it so the caller can add a reference.
  Metric& set(const std::string& name, double value, const std::string& unit = "",
              const std::string& description = "");
  const Metric* find(const std::string& name) const;
  const std::vector<Metric>& all() const { return metrics_; }
  void clear() { metrics_.clear(); }

 private:
  std::vector<Metric> metrics_;
};

}  // namespace ispg
