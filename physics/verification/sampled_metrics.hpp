#pragma once
// Metrics that are costly to measure (a level set found along hundreds of rays), measured
// every `every` steps and repeated in between, and measured again whenever the same step is
// asked for twice: the summary's refresh after the last history row, so summary.json always
// holds the final state's values. The first call always measures.
#include <Teuchos_ParameterList.hpp>

#include "framework/modules/metrics.hpp"
#include "framework/params/declare.hpp"

namespace ispg {

class SampledMetrics {
 public:
  /// Declares the module key `every_steps` (default 10).
  static void declare(Teuchos::ParameterList& v) {
    params::add_integer(v, "every_steps", 10,
                        "The metrics are measured every this many steps (history.csv repeats the last measurement "
                        "between) and for the summary at the end",
                        1, 1000000);
  }
  /// From the module's parameters (declare()).
  explicit SampledMetrics(const Teuchos::ParameterList& p) : every_(p.get<int>("every_steps")) {}

  /// Adds the metrics of step `step` to `m`, calling measure(Metrics&) when they are due.
  template <class Measure>
  void add(long step, Metrics& m, Measure&& measure) {
    const bool due = !measured_ || step % every_ == 0 || step == last_step_;
    last_step_ = step;
    if (due) {
      last_.clear();
      measure(last_);
      measured_ = true;
    }
    for (const Metric& metric : last_.all()) m.set(metric.name, metric.value, metric.unit, metric.description);
  }

 private:
  int every_;
  bool measured_ = false;
  long last_step_ = -1;
  Metrics last_;
};

}  // namespace ispg
