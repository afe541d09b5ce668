// Checkpoint and restart of the full state: a run restarted from a checkpoint halfway
// reproduces the uninterrupted run bit for bit (same rank count), and a blown-up run
// stops with a clear message after saving the last good state.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/output/json.hpp"
#include "framework/params/declare.hpp"
#include "framework/params/case_file.hpp"
#include "framework/params/validate.hpp"
#include "framework/run/case_schema.hpp"
#include "framework/run/run_output.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/time_loop.hpp"
#include "physics/registry.hpp"

namespace ispg {
namespace {

const std::string kCase = std::string(ISPG_SOURCE_DIR) + "/tests/cases/diffusion_periodic.yaml";

// An empty output directory for one run (collective): what an earlier build left there
// (a history with other columns) would make a restarted run refuse to continue it.
std::string scratch(const std::string& name) {
  Communicator comm;
  const std::string dir =
      std::string(ISPG_BINARY_DIR) + "/test_output/restart/np" + std::to_string(comm.size()) + "/" + name;
  if (comm.is_root()) std::filesystem::remove_all(dir);  // one rank: concurrent removal races
  comm.barrier();
  return dir;
}

// Final state by global id: position and one scalar field (temperature, pressure).
using State = std::map<long long, std::array<double, 4>>;

State run(const RunOptions& options, long* final_step = nullptr, const std::string& field = "temperature") {
  Communicator comm;
  auto input = params::read_case_file(options.case_file);
  const auto valid = case_valid_parameters(module_registry());
  params::apply_overrides(input, valid, options.overrides);
  params::validate_and_fill(input, valid, {options.case_file, ISPG_SOURCE_DIR});
  Simulation sim(input, comm, module_registry(), options.restart_file);
  RunOutput output(options.output_dir, false, 4, comm);
  TimeLoop(sim, output, options).run();
  if (final_step) *final_step = sim.step();
  const auto& ps = sim.particles();
  const auto& T = ps.scalar(ScalarFieldId{ps.find_field(field)});
  // Gather the whole state on every rank for the comparison.
  std::vector<double> mine;
  for (int i = 0; i < ps.num_owned(); ++i) {
    mine.insert(mine.end(), {double(ps.global_id()[i]), ps.position()[i].x(), ps.position()[i].y(),
                             ps.position()[i].z(), T[i]});
  }
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(comm.size()), displs(comm.size(), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm.raw());
  for (int r = 1; r < comm.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm.raw());
  State s;
  for (std::size_t k = 0; k < all.size(); k += 5)
    s[static_cast<long long>(all[k])] = {all[k + 1], all[k + 2], all[k + 3], all[k + 4]};
  return s;
}

TEST(Restart, RestartedRunReproducesTheUninterruptedOneBitForBit) {
  RunOptions full;
  full.case_file = kCase;
  full.output_dir = scratch("uninterrupted");
  full.progress = "none";
  long steps = 0;
  const State reference = run(full, &steps);
  ASSERT_EQ(steps, 10);

  const std::string checkpoint = full.output_dir + "/checkpoints/checkpoint_000005.h5";
  ASSERT_TRUE(std::filesystem::exists(checkpoint)) << checkpoint;
  RunOptions resumed = full;
  resumed.output_dir = scratch("restarted");
  resumed.restart_file = checkpoint;
  long resumed_steps = 0;
  const State restarted = run(resumed, &resumed_steps);
  EXPECT_EQ(resumed_steps, 10);

  ASSERT_EQ(reference.size(), restarted.size());
  int differing = 0;
  for (const auto& [id, values] : reference) {
    const auto& other = restarted.at(id);
    for (int c = 0; c < 4; ++c) differing += values[c] != other[c];
  }
  EXPECT_EQ(differing, 0) << "values that differ between the uninterrupted and the restarted run";

  // The restarted run's summary counts all 10 steps and only the 5 it took itself.
  const auto summary = read_json_file(resumed.output_dir + "/summary.json");
  EXPECT_EQ(summary.at("steps").as_number(), 10);
  EXPECT_EQ(summary.at("steps_this_run").as_number(), 5);
}

// Runs `case_file` to its end with a checkpoint every `every` steps, restarts from the one
// at step `every` and counts the values (position, `field`) that differ at the end.
int restart_differences(const std::string& case_file, const std::string& name, std::vector<std::string> overrides,
                        int every, const std::string& field) {
  RunOptions full;
  full.case_file = case_file;
  full.output_dir = scratch(name + "_uninterrupted");
  full.progress = "none";
  overrides.push_back("output.checkpoint_every=" + std::to_string(every));
  overrides.push_back("output.checkpoint_keep=100");
  full.overrides = overrides;
  long steps = 0;
  const State reference = run(full, &steps, field);
  EXPECT_GT(steps, every + 5);
  char file[64];
  std::snprintf(file, sizeof file, "/checkpoints/checkpoint_%06d.h5", every);
  const std::string checkpoint = full.output_dir + file;
  EXPECT_TRUE(std::filesystem::exists(checkpoint)) << checkpoint;
  RunOptions resumed = full;
  resumed.output_dir = scratch(name + "_restarted");
  resumed.restart_file = checkpoint;
  long resumed_steps = 0;
  const State restarted = run(resumed, &resumed_steps, field);
  EXPECT_EQ(resumed_steps, steps);
  EXPECT_EQ(reference.size(), restarted.size());
  int differing = 0;
  for (const auto& [id, values] : reference) {
    const auto& other = restarted.at(id);
    for (int c = 0; c < 4; ++c) differing += values[c] != other[c];
  }
  return differing;
}

TEST(Restart, ACollapsingColumnRestartsBitForBit) {
  // The dam break: particles move, neighbour lists are rebuilt and re-sorted, the solvers
  // reuse their preconditioners; the run after a step-count checkpoint rebuilds all that
  // as the restart does (Simulation::rebuild_as_restarted).
  EXPECT_EQ(restart_differences(std::string(ISPG_SOURCE_DIR) + "/tests/verification/dam_break.yaml", "column",
                                {"time.end_time=0.3"}, 10, "pressure"),
            0)
      << "values that differ between the uninterrupted and the restarted run";
}

TEST(Restart, ADropOnAPadRestartsBitForBit) {
  // Tutorial 01's drop spreading on its pad: walls, free surface, surface tension and
  // wall adhesion. (The walls module's entry hysteresis is checkpointed as well; no
  // particle of this short run is in its band.)
  if (Communicator().size() > 1) GTEST_SKIP() << "module surface_tension runs on one rank only";
  EXPECT_EQ(restart_differences(std::string(ISPG_SOURCE_DIR) + "/tutorials/01_solder_cube_to_cap/case.yaml", "pad",
                                {"time.end_time=0.25"}, 20, "pressure"),
            0)
      << "values that differ between the uninterrupted and the restarted run";
}

// Runs a case (its parameters edited by `edit` before validation) to its end, output in
// `dir`: the InstabilityError's message, or empty if the run completed.
std::string instability_message(const std::string& case_file, const ModuleRegistry& registry,
                                const std::vector<std::string>& overrides, const std::string& dir,
                                const std::function<void(Teuchos::ParameterList&)>& edit = {}) {
  Communicator comm;
  auto input = params::read_case_file(case_file);
  const auto valid = case_valid_parameters(registry);
  params::apply_overrides(input, valid, overrides);
  if (edit) edit(input);
  params::validate_and_fill(input, valid, {case_file, ISPG_SOURCE_DIR});
  Simulation sim(input, comm, registry);
  RunOutput output(dir, false, 2, comm);
  RunOptions options;
  options.progress = "none";
  try {
    TimeLoop(sim, output, options).run();
  } catch (const InstabilityError& e) {
    return e.what();
  }
  return "";
}

// A module that breaks the state on purpose: at step `at_step` it writes NaN into the
// temperature of one particle, as a diverging solver would.
class NanInjector : public Module {
 public:
  static Teuchos::ParameterList valid_parameters() {
    Teuchos::ParameterList v;
    params::add_integer(v, "at_step", 3, "Step after which the NaN appears", 1);
    return v;
  }
  NanInjector(const Teuchos::ParameterList& p, Simulation&) : at_step_(p.get<int>("at_step")) {}
  std::vector<Stage> stages() const override { return {Stage::EndStep}; }
  void run(Stage, Simulation& sim) override {
    auto& ps = sim.particles();
    if (sim.step() + 1 == at_step_ && ps.num_owned() > 0 && sim.comm().is_root())
      ps.scalar(ScalarFieldId{ps.find_field("temperature")})[0] = std::nan("");
  }

 private:
  int at_step_;
};

TEST(Restart, ADropWithAVolumeSetPointRestartsBitForBit) {
  // The set-point of volume_setpoint_gain is an integral over the run's steps: the restart
  // must continue it from the checkpoint (IncompressibleModule::save_state).
  if (Communicator().size() > 1) GTEST_SKIP() << "module surface_tension runs on one rank only";
  EXPECT_EQ(restart_differences(std::string(ISPG_SOURCE_DIR) + "/tutorials/01_solder_cube_to_cap/case.yaml",
                                "pad_setpoint", {"time.end_time=0.25", "modules.incompressible.volume_setpoint_gain=0.02"},
                                20, "pressure"),
            0)
      << "values that differ between the uninterrupted and the restarted run";
}

TEST(Restart, BlowUpStopsWithMessageAndSavesTheLastGoodState) {
  ModuleRegistry registry = module_registry();
  registry.push_back({"nan_injector", "test module", &NanInjector::valid_parameters, &create_module<NanInjector>});
  const std::string dir = scratch("blow_up");
  const std::string message =
      instability_message(kCase, registry, {"output.checkpoint_every=0"}, dir, [](Teuchos::ParameterList& input) {
        input.sublist("modules").sublist("nan_injector").set("at_step", 3);
      });
  ASSERT_FALSE(message.empty()) << "the run should have stopped as unstable";
  EXPECT_NE(message.find("temperature"), std::string::npos) << message;
  EXPECT_NE(message.find("step 3"), std::string::npos) << message;
  EXPECT_NE(message.find("last good state (step 2"), std::string::npos) << message;
  const auto summary = read_json_file(dir + "/summary.json");
  EXPECT_EQ(summary.at("status").as_string(), "unstable");
  // The last good state (step 2) is on disk as a checkpoint; nothing of step 3 is.
  const auto checkpoints = list_checkpoints(dir + "/checkpoints");
  ASSERT_EQ(checkpoints.size(), 1u);
  EXPECT_EQ(read_checkpoint_header(checkpoints.front(), Communicator()).step, 2);
  EXPECT_TRUE(std::filesystem::exists(dir + "/particles/step_000002.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/particles/step_000003.h5"));
}

// A module that states a particle-scale speed and, from step `at_step` on for `duration`
// steps, holds one particle's velocity at `factor` times it, then stops it: a burst that
// the Courant check alone lets through (the periodic diffusion case moves no particle).
class SpeedKicker : public Module {
 public:
  static Teuchos::ParameterList valid_parameters() {
    Teuchos::ParameterList v;
    params::add_integer(v, "at_step", 3, "First step after which the particle is fast", 1);
    params::add_integer(v, "duration", 100, "Steps it stays fast", 1);
    params::add_real(v, "scale", 1.0e-3, "length/time", "The speed scale the module states", 0.0);
    params::add_real(v, "factor", 2.0, "", "The particle's speed over the scale", 0.0);
    return v;
  }
  SpeedKicker(const Teuchos::ParameterList& p, Simulation&)
      : at_step_(p.get<int>("at_step")), duration_(p.get<int>("duration")), scale_(p.get<double>("scale")),
        factor_(p.get<double>("factor")) {}
  std::vector<Stage> stages() const override { return {Stage::EndStep}; }
  void run(Stage, Simulation& sim) override {
    auto& ps = sim.particles();
    const long step = sim.step() + 1;
    if (ps.num_owned() == 0 || !sim.comm().is_root() || step < at_step_) return;
    ps.velocity()[0] = Vec3(step < at_step_ + duration_ ? factor_ * scale_ : 0.0, 0.0, 0.0);
  }
  double particle_speed_scale(const Simulation&) const override { return scale_; }

 private:
  int at_step_, duration_;
  double scale_, factor_;
};

// The periodic diffusion case (10 steps) with a SpeedKicker from step 3 and
// stability.max_fast_steps = 2.
std::string run_with_kicker(double factor, int duration, const std::string& dir) {
  ModuleRegistry registry = module_registry();
  registry.push_back({"speed_kicker", "test module", &SpeedKicker::valid_parameters, &create_module<SpeedKicker>});
  return instability_message(kCase, registry, {"output.checkpoint_every=0", "stability.max_fast_steps=2"}, dir,
                             [&](Teuchos::ParameterList& input) {
                               auto& kicker = input.sublist("modules").sublist("speed_kicker");
                               kicker.set("factor", factor);
                               kicker.set("duration", duration);
                             });
}

TEST(Restart, ParticlesFasterThanThePhysicsSpeedScaleForTooLongStopTheRun) {
  // Courant number of the kicked particle: 2e-3 * dt 0.05 / h 0.083 = 1.2e-3, far below
  // stability.max_courant. Fast after steps 3, 4 and 5: the third fast step is one more than
  // max_fast_steps, and the state saved is the one before the episode.
  const std::string dir = scratch("speed_scale");
  const std::string message = run_with_kicker(2.0, 100, dir);
  ASSERT_FALSE(message.empty()) << "the run should have stopped as unstable";
  EXPECT_NE(message.find("step 5:"), std::string::npos) << message;
  EXPECT_NE(message.find("since step 3"), std::string::npos) << message;
  EXPECT_NE(message.find("module speed_kicker"), std::string::npos) << message;
  EXPECT_NE(message.find("last good state (step 2"), std::string::npos) << message;
  EXPECT_EQ(read_json_file(dir + "/summary.json").at("status").as_string(), "unstable");
  // A short episode, or a particle below the scale, lets the run go on to its end.
  EXPECT_EQ(run_with_kicker(2.0, 2, scratch("speed_scale_short")), "");
  EXPECT_EQ(run_with_kicker(0.9, 100, scratch("speed_scale_below")), "");
}

TEST(Restart, SurfaceTensionStatesTheShortestCapillaryWavesSpeed) {
  // Tutorial 01 with a ratio so small that its first step is fast, and no fast step
  // allowed: the message
  // names the surface tension's scale, sqrt(pi gamma / (rho h)) at h = 1/11 mm.
  if (Communicator().size() > 1) GTEST_SKIP() << "module surface_tension runs on one rank only";
  const std::string case_file = std::string(ISPG_SOURCE_DIR) + "/tutorials/01_solder_cube_to_cap/case.yaml";
  const std::string message = instability_message(
      case_file, module_registry(),
      {"stability.max_speed_ratio=1e-12", "stability.max_fast_steps=0", "output.checkpoint_every=0"},
      scratch("capillary_speed"));
  ASSERT_FALSE(message.empty()) << "the first step should have tripped the check";
  const auto open = message.find("particle scale (");
  ASSERT_NE(open, std::string::npos) << message;
  const double scale = std::stod(message.substr(open + std::string("particle scale (").size()));
  const double gamma = 4.985e-6, rho = 8.93e-6, h = 1.0 / 11.0;
  EXPECT_NEAR(scale, std::sqrt(3.14159265358979 * gamma / (rho * h)), 1e-5 * scale) << message;
  EXPECT_NE(message.find("module surface_tension"), std::string::npos) << message;
}

}  // namespace
}  // namespace ispg
