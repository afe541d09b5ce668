#pragma once
// The content of summary.json: what ran (case, commit, particles, ranks, modules), how
// long (steps, simulated time, wall seconds per module), and what came out (final
// metrics with their reference values and relative errors, volume drift).
#include <string>

#include "framework/output/json.hpp"

namespace ispg {

class Simulation;
struct RunResult;

/// `status` is "completed" or "unstable"; `message` explains an unstable stop.
JsonValue make_run_summary(Simulation& sim, const RunResult& result, double initial_volume,
                           const std::string& status, const std::string& message);

}  // namespace ispg
