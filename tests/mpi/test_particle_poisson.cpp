// The whole discretization path on a manufactured Poisson problem: distribution, halo,
// neighbours, MLS second derivatives, distributed assembly and the solver, at 1 and 2
// ranks. Errors are measured against the exact solution, and a 2-rank run is compared
// particle by particle with the same problem solved on one rank.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <map>

#include "framework/params/case_file.hpp"
#include "framework/params/validate.hpp"
#include "framework/run/case_schema.hpp"
#include "framework/run/run_output.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/time_loop.hpp"
#include "physics/registry.hpp"

namespace ispg {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string poisson_case(int n, const std::string& solution, double jitter, double tolerance,
                         const std::string& kernel = "cubic_sphere") {
  const double h = 1.0 / n;
  return "case: {name: poisson_test}\n"
         "scene:\n  blocks:\n    cube:\n      shape: box\n      min: [0, 0, 0]\n      max: [1, 1, 1]\n"
         "      spacing: " + num(h) + "\n      jitter: " + num(jitter) + "\n"
         "discretization: {kernel: " + kernel + ", dilation: 2.2}\n"
         "modules:\n  poisson: {solution: " + solution + ", wavenumber: 1.5, basis: quadratic}\n"
         "solvers:\n  poisson: {solver: gmres, preconditioner: ifpack2_ilut, tolerance: " +
         num(tolerance) + "}\n"
         "time: {max_steps: 1, stop_at_steady_state: true}\n"
         "output: {progress: none}\n";
}

struct PoissonRun {
  double l2 = 0, max = 0, residual = 0;
  std::map<long long, double> error_by_id;  ///< u^h - u at every particle (gathered on rank 0)
};

PoissonRun run_poisson(const std::string& yaml, MPI_Comm raw) {
  Communicator comm(raw);
  auto input = params::read_case_string(yaml, "poisson_test.yaml");
  params::validate_and_fill(input, case_valid_parameters(module_registry()), {"poisson_test.yaml", ""});
  Simulation sim(input, comm, module_registry());
  RunOutput output("", true, 1, comm);
  RunOptions options;
  TimeLoop(sim, output, options).run();
  PoissonRun r;
  r.l2 = sim.metrics().find("poisson_relative_l2_error")->value;
  r.max = sim.metrics().find("poisson_relative_max_error")->value;
  r.residual = sim.metrics().find("poisson_solver_residual")->value;
  const auto& ps = sim.particles();
  const auto& err = ps.scalar(ScalarFieldId{ps.find_field("poisson_error")});
  // Gather (id, error) on rank 0.
  int n = ps.num_owned();
  std::vector<int> counts(comm.size());
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, raw);
  std::vector<int> displs(comm.size(), 0);
  for (int r2 = 1; r2 < comm.size(); ++r2) displs[r2] = displs[r2 - 1] + counts[r2 - 1];
  const int total = comm.is_root() ? displs.back() + counts.back() : 0;
  std::vector<long long> ids(n), all_ids(total);
  for (int i = 0; i < n; ++i) ids[i] = ps.global_id()[i];
  std::vector<double> all_err(total);
  MPI_Gatherv(ids.data(), n, MPI_LONG_LONG, all_ids.data(), counts.data(), displs.data(), MPI_LONG_LONG, 0, raw);
  MPI_Gatherv(err.data(), n, MPI_DOUBLE, all_err.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, raw);
  for (int i = 0; i < total; ++i) r.error_by_id[all_ids[i]] = all_err[i];
  return r;
}

TEST(ParticlePoisson, QuadraticSolutionIsReproducedExactly) {
  // The quadratic MLS basis reproduces quadratic fields and their Laplacian, so the only
  // error left is the solver's.
  const auto r = run_poisson(poisson_case(10, "quadratic", 0.2, 1e-13), MPI_COMM_WORLD);
  EXPECT_LE(r.residual, 1e-13);
  EXPECT_LT(r.l2, 1e-9);
  EXPECT_LT(r.max, 1e-9);
}

// Second derivatives of quadratic-basis MLS shape functions are first-order consistent on
// an irregular cloud, so collocation converges at least at order 1; measured with this
// case (tutorial 00, ispg run --set scene.blocks.cube.spacing=...): order 1.50 from 10^3 to
// 20^3 and 1.82 from 20^3 to 40^3 particles, approaching 2 as the one-sided boundary rows
// shrink. The bound below sits between the theory and the measurement.
TEST(ParticlePoisson, SineSolutionConvergesFasterThanFirstOrder) {
  const auto coarse = run_poisson(poisson_case(10, "sine", 0.1, 1e-12), MPI_COMM_WORLD);
  const auto fine = run_poisson(poisson_case(20, "sine", 0.1, 1e-12), MPI_COMM_WORLD);
  const double order = std::log(coarse.l2 / fine.l2) / std::log(2.0);
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("sine Poisson, jittered cloud: L2 error %.3e (10^3) %.3e (20^3), observed order %.2f\n",
                coarse.l2, fine.l2, order);
  EXPECT_GT(order, 1.35);
  EXPECT_LT(fine.l2, 1e-2);
  EXPECT_LT(fine.max, 2e-2);
}

class ParticlePoissonKernels : public ::testing::TestWithParam<std::string> {};

// The box kernel's support reaches furthest along the diagonals, which is where a halo
// that is too thin would first lose neighbours.
INSTANTIATE_TEST_SUITE_P(Kernels, ParticlePoissonKernels, ::testing::Values("cubic_sphere", "cubic_box"));

TEST_P(ParticlePoissonKernels, TwoRanksAgreeWithOneRankToTheSolverTolerance) {
  const std::string yaml = poisson_case(GetParam() == "cubic_box" ? 9 : 12, "sine", 0.15, 1e-13, GetParam());
  const auto parallel = run_poisson(yaml, MPI_COMM_WORLD);
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank == 0) {
    const auto serial = run_poisson(yaml, MPI_COMM_SELF);
    ASSERT_EQ(serial.error_by_id.size(), parallel.error_by_id.size());
    double worst = 0;
    for (const auto& [id, e] : serial.error_by_id) worst = std::max(worst, std::abs(e - parallel.error_by_id.at(id)));
    std::printf("%d rank(s) vs 1 rank: largest difference of u^h %.2e, L2 errors %.6e / %.6e\n", size, worst,
                parallel.l2, serial.l2);
    EXPECT_LT(worst, 1e-9);
    EXPECT_NEAR(parallel.l2, serial.l2, 1e-9);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
}  // namespace ispg
