// Galerkin assembly with direct nodal integration (framework/discretization/galerkin_rows):
// the fast refill through the assembly map equals the entry-by-entry fill, the DNI mass
// matrix (Eq. 17) has the lumped volumes sum_K w_K Psi_I(x_K) as row sums, and the sum of
// M f over all rows is the same at 1 and 2 ranks (Export-ADD of rows owned elsewhere).
#include <gtest/gtest.h>

#include <cmath>

#include "framework/discretization/discretization.hpp"
#include "framework/discretization/galerkin_rows.hpp"
#include "framework/params/case_file.hpp"
#include "framework/params/validate.hpp"
#include "framework/run/case_schema.hpp"
#include "framework/run/simulation.hpp"
#include "physics/registry.hpp"

namespace ispg {
namespace {

const std::string kCase = std::string(ISPG_SOURCE_DIR) + "/tests/cases/free_ball.yaml";

std::unique_ptr<Simulation> make_simulation(const Communicator& comm) {
  auto input = params::read_case_file(kCase);
  const auto valid = case_valid_parameters(module_registry());
  params::validate_and_fill(input, valid, {kCase, ISPG_SOURCE_DIR});
  return std::make_unique<Simulation>(input, comm, module_registry());
}

double field(const Vec3& x) { return 1.0 + std::sin(3 * x.x()) * std::cos(2 * x.y()) + x.z(); }

TEST(GalerkinAssembly, MapRefillEqualsEntryByEntryFillAndRowSumsAreLumpedVolumes) {
  Communicator comm;
  auto sim = make_simulation(comm);
  auto& ps = sim->particles();
  auto& disc = sim->discretization();
  const ShapeFunctionTable& shape = disc.shape_functions(ps, Basis::Linear, 1);
  const ShapeFunctionTable& wide = disc.shape_functions(ps, Basis::Quadratic, 1);
  const auto& w = ps.volume();
  const int n = ps.num_owned();

  // Mass matrix with a linear test table and the quadratic (wider) trial table, so the
  // two-table path and entry_map are exercised: trial value = the linear value at that node.
  const std::vector<int> linear_of = entry_map(shape, wide);
  auto term = [&](int K, int a, int b) {
    return linear_of[b] < 0 ? 0.0 : w[K] * shape.value[a] * shape.value[linear_of[b]];
  };
  GalerkinAssembly fast(comm.raw(), ps, shape, wide);
  fast.fill(ps, shape, wide, term);
  DistributedMatrix slow = make_galerkin_matrix(comm.raw(), ps, shape, wide);
  fill_galerkin_matrix(slow, ps, shape, wide, term);

  std::vector<double> f(n), ones(n, 1.0);
  for (int p = 0; p < n; ++p) f[p] = field(ps.position()[p]);
  const std::vector<double> a = fast.matrix().apply(f), b = slow.apply(f);
  double diff = 0, scale = 0;
  for (int p = 0; p < n; ++p) diff = std::max(diff, std::abs(a[p] - b[p])), scale = std::max(scale, std::abs(b[p]));
  EXPECT_LT(comm.max(diff), 1e-14 * comm.max(scale));

  // Row sums: sum_J M_IJ = sum_K w_K Psi_I(x_K) (partition of unity over J).
  const std::vector<double> rows = fast.matrix().apply(ones);
  const ScalarFieldId lumped = ps.add_scalar({"test_lumped", FieldType::Scalar, "", "", false, false});
  galerkin_load(ps, disc, shape, std::vector<double>(ps.num_local(), 1.0), lumped);
  double worst = 0;
  for (int p = 0; p < n; ++p) worst = std::max(worst, std::abs(rows[p] - ps.scalar(lumped)[p]) / w[p]);
  EXPECT_LT(comm.max(worst), 1e-12);

  // Total of M f: sum_I (M f)_I = sum_K w_K f^h(x_K); printed so 1 and 2 ranks can be compared,
  // and checked against the same sum computed from the table.
  double total = 0, direct = 0;
  for (int p = 0; p < n; ++p) total += a[p];
  ps.add_scalar({"test_f", FieldType::Scalar, "", "", false, false});
  auto& fl = ps.scalar(ScalarFieldId{ps.find_field("test_f")});
  for (int p = 0; p < n; ++p) fl[p] = f[p];
  disc.update_ghosts(ps, {ps.find_field("test_f")});
  for (int K = 0; K < n; ++K) {
    double fh = 0;
    for (int k = shape.begin(K); k < shape.end(K); ++k) fh += shape.value[k] * fl[shape.nodes[k]];
    direct += w[K] * fh;
  }
  EXPECT_NEAR(comm.sum(total), comm.sum(direct), 1e-13 * std::abs(comm.sum(direct)));
  double sw = 0, swf = 0;
  for (int p = 0; p < n; ++p) sw += w[p], swf += w[p] * f[p];
  sw = comm.sum(sw);
  swf = comm.sum(swf);
  const double global_total = comm.sum(total);  // collective: outside the rank-0 branch
  const long long count = sim->global_particle_count();
  if (comm.rank() == 0)
    std::printf("sum of M f over %d rank(s): %.15g (sum w %.15g, sum w f %.15g, particles %lld)\n", comm.size(),
                global_total, sw, swf, count);
}

}  // namespace
}  // namespace ispg
