#include "framework/run/run_case.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "framework/params/case_file.hpp"
#include "framework/params/validate.hpp"
#include "framework/parallel/threads.hpp"
#include "framework/run/case_schema.hpp"
#include "framework/run/run_output.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/time_loop.hpp"

namespace ispg {

Teuchos::ParameterList load_case(const RunOptions& options, const ModuleRegistry& registry) {
  auto input = params::read_case_file(options.case_file);
  const auto valid = case_valid_parameters(registry);
  params::apply_overrides(input, valid, options.overrides);
  const auto base = std::filesystem::absolute(options.case_file).parent_path().string();
  params::validate_and_fill(input, valid, {options.case_file, base});
  return input;
}

std::string output_directory(const Teuchos::ParameterList& c, const RunOptions& options) {
  if (!options.output_dir.empty()) return options.output_dir;
  const auto& dir = c.sublist("output").get<std::string>("directory");
  if (!dir.empty()) return dir;
  return "output/" + c.sublist("case").get<std::string>("name");
}

int run_case(const RunOptions& options, const Communicator& comm, const ModuleRegistry& registry) {
  const auto c = load_case(options, registry);
  const std::string dir = output_directory(c, options);
  Simulation sim(c, comm, registry, options.restart_file);
  const long long particles = sim.global_particle_count();
  if (comm.is_root()) {
    std::cout << "ispg: case '" << sim.case_name() << "': " << particles << " particles on "
              << comm.size() << (comm.size() == 1 ? " rank" : " ranks") << " (" << threads_per_rank()
              << (threads_per_rank() == 1 ? " thread" : " threads") << " each), modules:";
    for (const auto& m : sim.modules()) std::cout << " " << m.name;
    if (sim.modules().empty()) std::cout << " (none)";
    std::cout << std::endl;
    if (!options.restart_file.empty())
      std::cout << "ispg: restarting from " << options.restart_file << " at step " << sim.step() << ", t = " << sim.time() << "\n";
  }
  RunOutput output(dir, options.no_output, c.sublist("output").get<int>("checkpoint_keep"), comm);
  TimeLoop loop(sim, output, options);
  const RunResult r = loop.run();
  if (comm.is_root()) {
    std::cout << "ispg: stopped at " << r.stop_reason << " after " << r.steps << " steps, t = " << sim.time()
              << ", " << std::setprecision(3) << r.wall_seconds << " s wall\n";
    const auto& metrics = sim.metrics().all();
    if (!metrics.empty()) {
      std::cout << "  metric                          value          reference      rel. error\n";
      for (const auto& m : metrics) {
        std::cout << "  " << std::left << std::setw(30) << m.name << "  " << std::setw(13) << std::setprecision(6)
                  << m.value;
        if (m.reference)
          std::cout << "  " << std::setw(13) << *m.reference << "  " << std::setprecision(3) << *m.relative_error();
        std::cout << std::right << "\n";
      }
    }
    if (output.enabled()) std::cout << "ispg: output in " << dir << " (summary.json, history.csv, particles.xmf)\n";
  }
  return 0;
}

}  // namespace ispg
