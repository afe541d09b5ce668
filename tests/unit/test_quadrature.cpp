// Direct nodal integration: what it integrates exactly, and (documented by tests that
// assert the known error) what it does not.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/quadrature/quadrature_factory.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "framework/shape/mls_shape_functions.hpp"

namespace ispg {
namespace {

constexpr int kCells = 8;                 // particles per axis
constexpr double kSpacing = 1.0 / kCells;  // particles at cell centres of the unit cube

/// Particles at the centres of the kCells^3 cells of the unit cube, volume = cell volume,
/// optionally moved by up to `perturbation` spacings per axis (volumes stay nominal), with
/// the MLS table (linear basis, gradients) at the particles.
struct ParticleBox {
  std::vector<Vec3> position, support;
  std::vector<double> volume;
  ShapeFunctionTable table;

  ParticleBox(const std::string& kernel_name, double dilation, double perturbation, unsigned seed = 2024) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < kCells; ++i)
      for (int j = 0; j < kCells; ++j)
        for (int k = 0; k < kCells; ++k) {
          position.push_back(kSpacing * (Vec3(i, j, k) + Vec3::Constant(0.5)) +
                             perturbation * kSpacing * Vec3(u(rng), u(rng), u(rng)));
          support.push_back(Vec3::Constant(dilation * kSpacing));
          volume.push_back(kSpacing * kSpacing * kSpacing);
        }
    NeighbourList candidates;
    for (const Vec3& x : position) {
      for (int j = 0; j < static_cast<int>(position.size()); ++j)
        if (((x - position[j]).cwiseAbs() - support[j]).maxCoeff() < 0.0) candidates.neighbours.push_back(j);
      candidates.offsets.push_back(static_cast<int>(candidates.neighbours.size()));
    }
    const auto kernel = make_kernel(kernel_name);
    MlsShapeFunctions(*kernel, {Basis::Linear, 1, 1e-10}).compute(position, support, position, candidates, table);
  }

  QuadratureRule direct_nodal_rule() const {
    QuadratureInput input;
    input.positions = &position;
    input.volumes = &volume;
    input.num_points = static_cast<int>(position.size());
    input.particle_shape = &table;
    QuadratureRule rule;
    make_quadrature("direct_nodal")->build(input, rule);
    return rule;
  }
};

class DirectNodalIntegrationTest : public ::testing::TestWithParam<std::tuple<std::string, bool>> {
 protected:
  double perturbation() const { return std::get<1>(GetParam()) ? 0.2 : 0.0; }
};

TEST_P(DirectNodalIntegrationTest, RuleIsTheParticlesWithTheirVolumes) {
  const ParticleBox box(std::get<0>(GetParam()), 1.8, perturbation());
  const QuadratureRule rule = box.direct_nodal_rule();
  ASSERT_EQ(rule.num_points(), static_cast<int>(box.position.size()));
  double total = 0.0;
  for (int p = 0; p < rule.num_points(); ++p) {
    EXPECT_EQ(rule.point[p], box.position[p]);
    EXPECT_EQ(rule.particle[p], p);
    total += rule.weight[p];
  }
  EXPECT_NEAR(total, 1.0, 1e-13);             // the volume of the unit cube
  EXPECT_EQ(&rule.shape(), &box.table);       // DNI shares the MLS table, no copy
}

TEST_P(DirectNodalIntegrationTest, IntegratesTheDivergenceOfLinearFieldsExactly) {
  // u = A x + b: div u = tr A everywhere, so the integral is tr A times the volume. Exact
  // because the linear basis gives exact gradients of linear fields at every particle,
  // boundary particles included, and the weights sum to the volume.
  const ParticleBox box(std::get<0>(GetParam()), 1.8, perturbation());
  const QuadratureRule rule = box.direct_nodal_rule();
  Mat3 a;
  a << 0.9, -0.4, 1.1,  //
      0.3, -1.6, 0.2,   //
      -0.8, 0.5, 0.45;
  const Vec3 b(0.2, -0.3, 1.0);
  std::vector<Vec3> u;
  for (const Vec3& x : box.position) u.push_back(a * x + b);
  double integral = 0.0;
  for (int k = 0; k < rule.num_points(); ++k) integral += rule.weight[k] * divergence(rule.shape(), k, u);
  EXPECT_NEAR(integral, a.trace(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    AllKernels, DirectNodalIntegrationTest, ::testing::Combine(::testing::ValuesIn(kernel_names()), ::testing::Bool()),
    [](const ::testing::TestParamInfo<DirectNodalIntegrationTest::ParamType>& param) {
      return std::get<0>(param.param) + (std::get<1>(param.param) ? "_perturbed" : "_regular");
    });

// --- what DNI does not do exactly ---------------------------------------------------

TEST(DirectNodalIntegrationLimits, IsTheMidpointRuleOnALattice) {
  // One point per cell: the integral of x^2 over the unit cube comes out as 1/3 - h^2/12
  // (midpoint-rule error h^3 f''/24 per cell), not 1/3.
  const ParticleBox box("cubic_box", 1.5, 0.0);
  const QuadratureRule rule = box.direct_nodal_rule();
  double integral = 0.0;
  for (int k = 0; k < rule.num_points(); ++k) integral += rule.weight[k] * rule.point[k].x() * rule.point[k].x();
  EXPECT_NEAR(integral, 1.0 / 3.0 - kSpacing * kSpacing / 12.0, 1e-14);
}

TEST(DirectNodalIntegrationLimits, ViolatesTheIntegrationConstraintOnIrregularParticles) {
  // For a node I whose support stays inside the domain, the divergence theorem gives
  // int grad Psi_I dV = 0. DNI meets it on a regular lattice (point symmetry) but not on
  // perturbed particles, which is why the linear patch test of the Galerkin weak form fails
  // with DNI there (stabilized conforming nodal integration restores it).
  for (bool perturbed : {false, true}) {
    const ParticleBox box("cubic_box", 1.5, perturbed ? 0.2 : 0.0);
    const QuadratureRule rule = box.direct_nodal_rule();
    const ShapeFunctionTable& t = rule.shape();
    const int interior = (4 * kCells + 4) * kCells + 4;  // particle (4, 4, 4)
    Vec3 constraint = Vec3::Zero();
    double scale = 0.0;  // sum of |contributions|, for a relative measure
    for (int k = 0; k < rule.num_points(); ++k)
      for (int e = t.begin(k); e < t.end(k); ++e)
        if (t.nodes[e] == interior) {
          constraint += rule.weight[k] * t.gradient[e];
          scale += rule.weight[k] * t.gradient[e].norm();
        }
    ASSERT_GT(scale, 0.0);
    if (perturbed) {
      EXPECT_GT(constraint.norm() / scale, 1e-2);  // about 0.2 with this seed
    } else {
      EXPECT_LT(constraint.norm() / scale, 1e-13);
    }
  }
}

// --- interface ----------------------------------------------------------------------

TEST(QuadratureFactory, UnknownNameListsValidNames) {
  try {
    make_quadrature("gauss");
    FAIL() << "expected ispg::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("direct_nodal"), std::string::npos) << e.what();
  }
  EXPECT_EQ(quadrature_names(), std::vector<std::string>{"direct_nodal"});
  EXPECT_EQ(make_quadrature("direct_nodal")->name(), "direct_nodal");
}

TEST(QuadratureFactory, DirectNodalRejectsInconsistentInput) {
  ParticleBox box("cubic_box", 1.5, 0.0);
  const auto dni = make_quadrature("direct_nodal");
  QuadratureRule rule;
  QuadratureInput input;
  EXPECT_THROW(dni->build(input, rule), Error);  // nothing given
  input.positions = &box.position;
  input.volumes = &box.volume;
  input.particle_shape = &box.table;
  input.num_points = static_cast<int>(box.position.size()) + 1;  // more points than particles
  EXPECT_THROW(dni->build(input, rule), Error);
  input.num_points = static_cast<int>(box.position.size());
  EXPECT_NO_THROW(dni->build(input, rule));
  box.volume[5] = 0.0;
  EXPECT_THROW(dni->build(input, rule), Error);
  box.volume[5] = 1.0;
  box.table.order = 0;  // values only: no gradients for the weak form
  EXPECT_THROW(dni->build(input, rule), Error);
}

}  // namespace
}  // namespace ispg
