// Reproduction properties of the MLS shape functions, over every kernel and over a regular
// and a randomly perturbed lattice. Reference values are the fields' own formulas: the linear
// basis must reproduce linear fields and their gradients, the quadratic basis quadratic
// fields with gradients, Hessians and Laplacians, to round-off.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "framework/shape/mls_shape_functions.hpp"

namespace ispg {
namespace {

constexpr double kSpacing = 0.1;
constexpr int kLattice = 10;  // 10^3 particles on [0, 0.9]^3

struct Cloud {
  std::vector<Vec3> position;
  std::vector<Vec3> support;  // per node
};

/// n^3 lattice of the given spacing; each point moved by up to `perturbation` spacings per
/// axis, and (when perturbed) each node's support radius varied by up to +-10 %, as
/// variable particle spacing would.
Cloud make_lattice(double dilation, double perturbation, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Cloud c;
  for (int i = 0; i < kLattice; ++i)
    for (int j = 0; j < kLattice; ++j)
      for (int k = 0; k < kLattice; ++k) {
        Vec3 x = kSpacing * Vec3(i, j, k);
        double radius = dilation * kSpacing;
        if (perturbation > 0.0) {
          x += perturbation * kSpacing * Vec3(u(rng), u(rng), u(rng));
          radius *= 1.0 + 0.1 * u(rng);
        }
        c.position.push_back(x);
        c.support.push_back(Vec3::Constant(radius));
      }
  return c;
}

/// Brute-force candidates: every node whose support *box* contains the point. For the
/// spherical kernels this includes nodes outside the support, which must get zero entries.
NeighbourList box_candidates(const Cloud& c, const std::vector<Vec3>& points) {
  NeighbourList list;
  for (const Vec3& x : points) {
    for (int j = 0; j < static_cast<int>(c.position.size()); ++j) {
      if (((x - c.position[j]).cwiseAbs() - c.support[j]).maxCoeff() < 0.0) list.neighbours.push_back(j);
    }
    list.offsets.push_back(static_cast<int>(list.neighbours.size()));
  }
  return list;
}

/// Particles at least `layers` lattice layers away from the boundary.
std::vector<Vec3> interior_particles(const Cloud& c, int layers) {
  std::vector<Vec3> points;
  for (int i = layers; i < kLattice - layers; ++i)
    for (int j = layers; j < kLattice - layers; ++j)
      for (int k = layers; k < kLattice - layers; ++k)
        points.push_back(c.position[(i * kLattice + j) * kLattice + k]);
  return points;
}

// Test fields with O(1) coefficients.
double linear_field(const Vec3& x) { return 0.7 - 1.3 * x.x() + 0.4 * x.y() + 2.1 * x.z(); }
const Vec3 kLinearGradient(-1.3, 0.4, 2.1);

Mat3 quadratic_coefficients() {
  Mat3 a;
  a << 1.2, -0.5, 0.3,  //
      -0.5, 0.8, 0.9,   //
      0.3, 0.9, -1.7;
  return a;
}
double quadratic_field(const Vec3& x) { return linear_field(x) + x.dot(quadratic_coefficients() * x); }
Vec3 quadratic_gradient(const Vec3& x) { return kLinearGradient + 2.0 * quadratic_coefficients() * x; }

template <class F>
std::vector<double> sample(const Cloud& c, F f) {
  std::vector<double> values;
  for (const Vec3& x : c.position) values.push_back(f(x));
  return values;
}

/// Parameters: kernel name, perturbed lattice or not.
class ShapeFunctionProperties : public ::testing::TestWithParam<std::tuple<std::string, bool>> {
 protected:
  void SetUp() override { kernel = make_kernel(std::get<0>(GetParam())); }
  double perturbation() const { return std::get<1>(GetParam()) ? 0.25 : 0.0; }

  /// Table at the interior particles for the given basis, derivative order 2.
  ShapeFunctionTable table_at_interior(Basis basis, double dilation, Cloud& cloud, std::vector<Vec3>& points) {
    cloud = make_lattice(dilation, perturbation(), 12345);
    points = interior_particles(cloud, 3);
    ShapeFunctionTable table;
    MlsShapeFunctions(*kernel, {basis, 2, 1e-10}).compute(cloud.position, cloud.support, points,
                                                          box_candidates(cloud, points), table);
    return table;
  }

  std::unique_ptr<Kernel> kernel;
};

TEST_P(ShapeFunctionProperties, PartitionOfUnityAndVanishingDerivativeSums) {
  for (Basis basis : {Basis::Linear, Basis::Quadratic}) {
    Cloud cloud;
    std::vector<Vec3> points;
    const ShapeFunctionTable t = table_at_interior(basis, basis == Basis::Linear ? 1.5 : 2.4, cloud, points);
    ASSERT_EQ(t.num_points(), static_cast<int>(points.size()));
    for (int p = 0; p < t.num_points(); ++p) {
      double sum = 0.0;
      Vec3 grad_sum = Vec3::Zero();
      Mat3 hess_sum = Mat3::Zero();
      for (int k = t.begin(p); k < t.end(p); ++k) {
        sum += t.value[k];
        grad_sum += t.gradient[k];
        hess_sum += t.hessian[k];
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << basis_name(basis) << " point " << p;
      EXPECT_NEAR(grad_sum.cwiseAbs().maxCoeff(), 0.0, 1e-12) << basis_name(basis) << " point " << p;
      EXPECT_NEAR(hess_sum.cwiseAbs().maxCoeff(), 0.0, 1e-10) << basis_name(basis) << " point " << p;
      EXPECT_TRUE(reproduces_constants(t, p)) << basis_name(basis) << " point " << p;
    }
  }
}

TEST(ShapeFunctionRowCheck, RejectsRowsThatMissThePartitionOfUnityOrAreNotFinite) {
  ShapeFunctionTable t;
  t.nodes = {0, 1, 2, 0, 1, 2, 0, 1, 2};
  t.value = {0.5, 0.3, 0.2, 0.5, 0.3, 0.2 + 2e-6, 0.5, std::nan(""), 0.5};
  t.offsets = {0, 3, 6, 9};
  EXPECT_TRUE(reproduces_constants(t, 0));
  EXPECT_FALSE(reproduces_constants(t, 1));
  EXPECT_TRUE(reproduces_constants(t, 1, 1e-5));
  EXPECT_FALSE(reproduces_constants(t, 2));
}

TEST_P(ShapeFunctionProperties, LinearBasisReproducesLinearFieldsAndGradients) {
  Cloud cloud;
  std::vector<Vec3> points;
  const ShapeFunctionTable t = table_at_interior(Basis::Linear, 1.5, cloud, points);
  const std::vector<double> f = sample(cloud, linear_field);
  const std::vector<Vec3> coordinates = cloud.position;  // the field u(x) = x
  for (int p = 0; p < t.num_points(); ++p) {
    EXPECT_NEAR(interpolate(t, p, f), linear_field(points[p]), 1e-12);
    EXPECT_NEAR((gradient(t, p, f) - kLinearGradient).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    EXPECT_NEAR(laplacian(t, p, f), 0.0, 1e-10);
    EXPECT_NEAR((interpolate(t, p, coordinates) - points[p]).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    EXPECT_NEAR((gradient(t, p, coordinates) - Mat3::Identity()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    EXPECT_NEAR(divergence(t, p, coordinates), 3.0, 1e-12);
  }
}

TEST_P(ShapeFunctionProperties, QuadraticBasisReproducesQuadraticFieldsGradientsAndLaplacian) {
  Cloud cloud;
  std::vector<Vec3> points;
  const ShapeFunctionTable t = table_at_interior(Basis::Quadratic, 2.4, cloud, points);
  const std::vector<double> f = sample(cloud, quadratic_field);
  const Mat3 exact_hessian = 2.0 * quadratic_coefficients();
  std::vector<Vec3> vector_field;  // u = grad f, so div u = lap f and lap u = 0
  for (const Vec3& x : cloud.position) vector_field.push_back(quadratic_gradient(x));
  for (int p = 0; p < t.num_points(); ++p) {
    EXPECT_NEAR(interpolate(t, p, f), quadratic_field(points[p]), 1e-10);
    EXPECT_NEAR((gradient(t, p, f) - quadratic_gradient(points[p])).cwiseAbs().maxCoeff(), 0.0, 1e-10);
    EXPECT_NEAR((hessian(t, p, f) - exact_hessian).cwiseAbs().maxCoeff(), 0.0, 1e-10);
    EXPECT_NEAR(laplacian(t, p, f), exact_hessian.trace(), 1e-10);
    EXPECT_NEAR(divergence(t, p, vector_field), exact_hessian.trace(), 1e-10);
    EXPECT_NEAR(laplacian(t, p, vector_field).cwiseAbs().maxCoeff(), 0.0, 1e-10);
  }
}

TEST_P(ShapeFunctionProperties, LinearBasisDoesNotReproduceQuadraticFields) {
  // The consistency is exactly first order: a quadratic field is interpolated with an
  // error of order (support radius)^2, which shows the tests above can tell the bases apart.
  Cloud cloud;
  std::vector<Vec3> points;
  const ShapeFunctionTable t = table_at_interior(Basis::Linear, 1.5, cloud, points);
  const std::vector<double> f = sample(cloud, quadratic_field);
  double worst = 0.0;
  for (int p = 0; p < t.num_points(); ++p) worst = std::max(worst, std::abs(laplacian(t, p, f) - 2.0 * quadratic_coefficients().trace()));
  EXPECT_GT(worst, 1e-3);
}

TEST_P(ShapeFunctionProperties, DerivativesMatchFiniteDifferencesOfTheShapeFunctions) {
  // At points between the particles: gradients against central differences of values, and
  // Hessians against central differences of gradients, node by node. This checks that the
  // derivatives of the moment matrix are included.
  for (Basis basis : {Basis::Linear, Basis::Quadratic}) {
    const Cloud cloud = make_lattice(basis == Basis::Linear ? 1.5 : 2.4, perturbation(), 777);
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(0.35, 0.55);
    const double step = 1e-6 * kSpacing;
    std::vector<Vec3> points;
    for (int i = 0; i < 10; ++i) {
      const Vec3 x(u(rng), u(rng), u(rng));
      points.push_back(x);
      for (int axis = 0; axis < 3; ++axis) {
        points.push_back(x + step * Vec3::Unit(axis));
        points.push_back(x - step * Vec3::Unit(axis));
      }
    }
    // Observed errors are ~1e-8 (gradients, size ~10) and ~2e-7 (Hessians, size ~100),
    // round-off of values divided by the step; the tolerances keep a margin of about 50.
    // One candidate row shared by a point and its six shifted copies, so entries line up.
    const NeighbourList own = box_candidates(cloud, points);
    NeighbourList candidates;
    for (int p = 0; p < static_cast<int>(points.size()); ++p) {
      const int centre = p - p % 7;
      for (int k = own.begin(centre); k < own.end(centre); ++k) candidates.neighbours.push_back(own.neighbours[k]);
      candidates.offsets.push_back(static_cast<int>(candidates.neighbours.size()));
    }
    // (A shift of 1e-7 moves no node across a support boundary unless one lies within 1e-7
    // of it, which these random points avoid; the kernels vanish there to first order anyway.)
    ShapeFunctionTable t;
    MlsShapeFunctions(*kernel, {basis, 2, 1e-10}).compute(cloud.position, cloud.support, points, candidates, t);
    for (int p = 0; p < t.num_points(); p += 7) {
      const int n = t.end(p) - t.begin(p);
      for (int e = 0; e < n; ++e) {
        const int k = t.begin(p) + e;
        Vec3 fd_gradient;
        Mat3 fd_hessian;
        for (int axis = 0; axis < 3; ++axis) {
          const int plus = t.begin(p + 1 + 2 * axis) + e, minus = t.begin(p + 2 + 2 * axis) + e;
          fd_gradient[axis] = (t.value[plus] - t.value[minus]) / (2 * step);
          fd_hessian.col(axis) = (t.gradient[plus] - t.gradient[minus]) / (2 * step);
        }
        EXPECT_NEAR((t.gradient[k] - fd_gradient).cwiseAbs().maxCoeff(), 0.0, 1e-7 / kSpacing)
            << basis_name(basis) << " point " << p << " node " << t.nodes[k];
        EXPECT_NEAR((t.hessian[k] - fd_hessian).cwiseAbs().maxCoeff(), 0.0, 1e-7 / (kSpacing * kSpacing))
            << basis_name(basis) << " point " << p << " node " << t.nodes[k];
      }
    }
  }
}

TEST_P(ShapeFunctionProperties, NodesOutsideTheSupportKeepZeroEntries) {
  // All nodes as candidates of a few points: the table keeps the candidate layout, entries
  // outside the support are exactly zero, and the rest equals the tight-candidate result.
  const Cloud cloud = make_lattice(1.5, perturbation(), 5);
  const std::vector<Vec3> points{Vec3(0.41, 0.52, 0.47), Vec3(0.3, 0.3, 0.3)};
  NeighbourList all;
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (int j = 0; j < static_cast<int>(cloud.position.size()); ++j) all.neighbours.push_back(j);
    all.offsets.push_back(static_cast<int>(all.neighbours.size()));
  }
  const NeighbourList tight = box_candidates(cloud, points);
  const MlsShapeFunctions mls(*kernel, {Basis::Linear, 2, 1e-10});
  ShapeFunctionTable wide_table, tight_table;
  mls.compute(cloud.position, cloud.support, points, all, wide_table);
  mls.compute(cloud.position, cloud.support, points, tight, tight_table);
  EXPECT_EQ(wide_table.offsets, all.offsets);
  EXPECT_EQ(wide_table.nodes, all.neighbours);
  for (int p = 0; p < 2; ++p) {
    int nonzero = 0;
    for (int k = wide_table.begin(p); k < wide_table.end(p); ++k) {
      const int node = wide_table.nodes[k];
      if (!kernel->in_support(points[p] - cloud.position[node], cloud.support[node])) {
        EXPECT_EQ(wide_table.value[k], 0.0);
        EXPECT_EQ(wide_table.gradient[k], Vec3::Zero());
        EXPECT_EQ(wide_table.hessian[k], Mat3::Zero());
        continue;
      }
      ++nonzero;
      for (int q = tight_table.begin(p); q < tight_table.end(p); ++q) {
        if (tight_table.nodes[q] != node) continue;
        EXPECT_NEAR(wide_table.value[k], tight_table.value[q], 1e-15);
        EXPECT_NEAR((wide_table.gradient[k] - tight_table.gradient[q]).norm(), 0.0, 1e-13);
      }
    }
    EXPECT_GE(nonzero, 4);
  }
}

TEST_P(ShapeFunctionProperties, VirtualKernelPathGivesTheSameTable) {
  // A kernel type the framework does not know goes through the virtual interface instead
  // of the inlined one; the numbers must not depend on the path.
  class ForwardingKernel final : public Kernel {
   public:
    explicit ForwardingKernel(const Kernel& inner) : inner_(inner) {}
    std::string name() const override { return "forwarding"; }
    bool box_support() const override { return inner_.box_support(); }
    int continuity() const override { return inner_.continuity(); }
    double value(const Vec3& r, const Vec3& a) const override { return inner_.value(r, a); }
    KernelDerivatives evaluate(const Vec3& r, const Vec3& a, int order) const override {
      return inner_.evaluate(r, a, order);
    }

   private:
    const Kernel& inner_;
  };
  const ForwardingKernel forwarding(*kernel);
  const Cloud cloud = make_lattice(1.5, perturbation(), 6);
  const std::vector<Vec3> points = interior_particles(cloud, 3);
  const NeighbourList candidates = box_candidates(cloud, points);
  ShapeFunctionTable inlined, virtual_path;
  MlsShapeFunctions(*kernel, {Basis::Linear, 2, 1e-10}).compute(cloud.position, cloud.support, points, candidates, inlined);
  MlsShapeFunctions(forwarding, {Basis::Linear, 2, 1e-10}).compute(cloud.position, cloud.support, points, candidates, virtual_path);
  ASSERT_EQ(inlined.value.size(), virtual_path.value.size());
  for (std::size_t k = 0; k < inlined.value.size(); ++k) {
    EXPECT_NEAR(inlined.value[k], virtual_path.value[k], 1e-14);
    EXPECT_NEAR((inlined.hessian[k] - virtual_path.hessian[k]).norm(), 0.0, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllKernels, ShapeFunctionProperties, ::testing::Combine(::testing::ValuesIn(kernel_names()), ::testing::Bool()),
    [](const ::testing::TestParamInfo<ShapeFunctionProperties::ParamType>& param) {
      return std::get<0>(param.param) + (std::get<1>(param.param) ? "_perturbed" : "_regular");
    });

TEST(MlsAnisotropicSupport, ReproductionHoldsForUnequalDilationPerAxis) {
  // Spacing (0.1, 0.07, 0.03) with support radii dilation * spacing per axis (DX, DY, DZ
  // acting on different spacings): the basis scaling per axis must keep M well posed.
  const Vec3 spacing(0.1, 0.07, 0.03);
  for (Basis basis : {Basis::Linear, Basis::Quadratic}) {
    const double dilation = basis == Basis::Linear ? 1.5 : 2.4;
    Cloud cloud;
    std::vector<Vec3> points;
    for (int i = 0; i < kLattice; ++i)
      for (int j = 0; j < kLattice; ++j)
        for (int k = 0; k < kLattice; ++k) {
          cloud.position.push_back(spacing.cwiseProduct(Vec3(i, j, k)));
          cloud.support.push_back(dilation * spacing);
          if (std::min({i, j, k}) >= 3 && std::max({i, j, k}) < kLattice - 3) points.push_back(cloud.position.back());
        }
    const std::vector<double> f = sample(cloud, quadratic_field);
    const std::vector<double> g = sample(cloud, linear_field);
    for (const std::string& name : kernel_names()) {
      const auto kernel = make_kernel(name);
      ShapeFunctionTable t;
      MlsShapeFunctions(*kernel, {basis, 2, 1e-10}).compute(cloud.position, cloud.support, points,
                                                            box_candidates(cloud, points), t);
      for (int p = 0; p < t.num_points(); ++p) {
        EXPECT_NEAR((gradient(t, p, g) - kLinearGradient).cwiseAbs().maxCoeff(), 0.0, 1e-12) << name;
        if (basis == Basis::Quadratic) {
          EXPECT_NEAR((gradient(t, p, f) - quadratic_gradient(points[p])).cwiseAbs().maxCoeff(), 0.0, 1e-10) << name;
          EXPECT_NEAR(laplacian(t, p, f), 2.0 * quadratic_coefficients().trace(), 1e-10) << name;
        }
      }
    }
  }
}

// --- degenerate neighbourhoods ------------------------------------------------------

std::string error_message(const MlsShapeFunctions& mls, const Cloud& cloud, const std::vector<Vec3>& points,
                          const std::vector<GlobalId>* ids = nullptr) {
  ShapeFunctionTable t;
  try {
    mls.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), t, ids);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MlsDegenerateNeighbourhood, PointWithTwoNodesInItsSupportIsReported) {
  Cloud cloud = make_lattice(1.5, 0.0, 1);
  // An evaluation point far from the lattice with only two nodes near it.
  const Vec3 far(3.0, 3.0, 3.0);
  cloud.position.push_back(far + Vec3(0.05, 0.0, 0.0));
  cloud.position.push_back(far + Vec3(0.0, -0.07, 0.0));
  cloud.support.push_back(Vec3::Constant(0.15));
  cloud.support.push_back(Vec3::Constant(0.15));
  const std::vector<Vec3> points{Vec3(0.45, 0.45, 0.45), far};
  for (const std::string& name : kernel_names()) {
    const auto kernel = make_kernel(name);
    const std::string message = error_message(MlsShapeFunctions(*kernel, {}), cloud, points);
    EXPECT_NE(message.find("evaluation point 1 "), std::string::npos) << name << ": " << message;
    EXPECT_NE(message.find("only 2 node(s)"), std::string::npos) << message;
    EXPECT_NE(message.find("4 terms"), std::string::npos) << message;
    EXPECT_NE(message.find("(3, 3, 3)"), std::string::npos) << message;
    EXPECT_NE(message.find("dilation"), std::string::npos) << message;
    const std::vector<GlobalId> ids{17, 4242};
    EXPECT_NE(error_message(MlsShapeFunctions(*kernel, {}), cloud, points, &ids).find("global id 4242"),
              std::string::npos);
  }
}

TEST(MlsDegenerateNeighbourhood, PlanarCloudIsIllConditionedForTheLinearBasis) {
  // 6 x 6 particles in the plane z = 0: plenty of nodes, but no information across the plane.
  Cloud cloud;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      cloud.position.push_back(kSpacing * Vec3(i, j, 0.0));
      cloud.support.push_back(Vec3::Constant(1.8 * kSpacing));
    }
  const std::vector<Vec3> points{cloud.position[7], cloud.position[14], Vec3(0.25, 0.25, 0.1)};
  for (const std::string& name : kernel_names()) {
    const auto kernel = make_kernel(name);
    const std::string message = error_message(MlsShapeFunctions(*kernel, {}), cloud, points);
    EXPECT_NE(message.find("evaluation point 0 "), std::string::npos) << name << ": " << message;
    EXPECT_NE(message.find("ill-conditioned"), std::string::npos) << message;
    EXPECT_NE(message.find("dilation"), std::string::npos) << message;
  }
}

TEST(MlsDegenerateNeighbourhood, QuadraticBasisNeedsTenNodes) {
  // Dilation 1.2 on a regular lattice: the spherical supports hold 7 nodes, fewer than the
  // 10 quadratic terms; the linear basis is fine there.
  const Cloud cloud = make_lattice(1.2, 0.0, 1);
  const std::vector<Vec3> points{Vec3(0.4, 0.4, 0.4)};
  const auto kernel = make_kernel("cubic_sphere");
  EXPECT_EQ(error_message(MlsShapeFunctions(*kernel, {Basis::Linear, 1, 1e-10}), cloud, points), "");
  const std::string message = error_message(MlsShapeFunctions(*kernel, {Basis::Quadratic, 1, 1e-10}), cloud, points);
  EXPECT_NE(message.find("only 7 node(s)"), std::string::npos) << message;
  EXPECT_NE(message.find("10 terms of the quadratic basis"), std::string::npos) << message;
}

TEST(MlsSupportGrowth, DegeneratePointIsRecoveredOnAGrownSupportAndStillReproducesQuadraticFields) {
  // Dilation 1.2 with the quadratic basis: 7 nodes in the support, too few (see above).
  // With max_support_growth 1.2 the supports grow to 1.44 spacings (19 nodes, all among the
  // candidates) and the point gets shape functions that reproduce quadratic fields exactly,
  // as any MLS table must.
  const Cloud cloud = make_lattice(1.2, 0.0, 1);
  const std::vector<Vec3> points{Vec3(0.4, 0.4, 0.4)};
  const auto kernel = make_kernel("cubic_sphere");
  EXPECT_NE(error_message(MlsShapeFunctions(*kernel, {Basis::Quadratic, 1, 1e-10, 1.0}), cloud, points), "");
  EXPECT_NE(error_message(MlsShapeFunctions(*kernel, {Basis::Quadratic, 1, 1e-10, 1.19}), cloud, points), "");
  MlsShapeFunctions grown(*kernel, {Basis::Quadratic, 2, 1e-10, 1.2});
  ShapeFunctionTable table;
  grown.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), table);
  EXPECT_EQ(grown.grown_points(), 1);
  std::vector<double> f(cloud.position.size());
  auto field = [](const Vec3& x) { return 1.0 + 2.0 * x.x() - x.y() + 0.5 * x.z() + x.x() * x.y() - 3.0 * x.z() * x.z(); };
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = field(cloud.position[i]);
  EXPECT_NEAR(interpolate(table, 0, f), field(points[0]), 1e-10);
  EXPECT_NEAR(laplacian(table, 0, f), -6.0, 1e-8);
}

// --- reduced-basis fallback --------------------------------------------------------

/// A single layer of 6 x 6 particles on a tilted plane through `origin`, spanned by u and v.
Cloud tilted_layer(const Vec3& origin, const Vec3& u, const Vec3& v, double dilation) {
  Cloud cloud;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      cloud.position.push_back(origin + kSpacing * (i * u + j * v));
      cloud.support.push_back(Vec3::Constant(dilation * kSpacing));
    }
  return cloud;
}

TEST(MlsReducedBasis, SingleLayerGetsTheExactInPlaneGradientOfLinearFields) {
  // The linear basis is singular on a plane (see above); the reduced basis in the layer's
  // plane reproduces every linear field there, so the interpolant is exact and its gradient
  // is the field's gradient projected onto the plane (P = I - n n^T), with no normal part.
  const Vec3 u = Vec3(1.0, 0.3, -0.2).normalized();
  const Vec3 v = u.cross(Vec3(0.1, -0.4, 1.0)).normalized();
  const Vec3 n = u.cross(v);
  const Cloud cloud = tilted_layer(Vec3(0.2, -0.1, 0.3), u, v, 1.8);
  const std::vector<Vec3> points{cloud.position[0], cloud.position[14], cloud.position[35]};
  const Vec3 projected = kLinearGradient - n * n.dot(kLinearGradient);
  const std::vector<double> f = sample(cloud, linear_field);
  for (const std::string& name : kernel_names()) {
    const auto kernel = make_kernel(name);
    ShapeFunctionSettings settings{Basis::Linear, 2, 1e-3};
    settings.reduced_basis_fallback = true;
    const MlsShapeFunctions mls(*kernel, settings);
    ShapeFunctionTable t;
    mls.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), t);
    EXPECT_EQ(mls.reduced_basis_points(), 3) << name;
    EXPECT_EQ(mls.shepard_points(), 0) << name;
    for (int p = 0; p < 3; ++p) {
      EXPECT_NEAR(interpolate(t, p, f), linear_field(points[p]), 1e-11) << name << " point " << p;
      EXPECT_LT((gradient(t, p, f) - projected).norm(), 1e-9) << name << " point " << p;
      EXPECT_NEAR(laplacian(t, p, f), 0.0, 1e-7) << name << " point " << p;
    }
  }
  // The Shepard fallback on the same layer: constants only, so the gradient is wrong.
  const auto kernel = make_kernel("cubic_sphere");
  ShapeFunctionSettings shepard{Basis::Linear, 1, 1e-3};
  shepard.shepard_fallback = true;
  ShapeFunctionTable t;
  MlsShapeFunctions(*kernel, shepard).compute(cloud.position, cloud.support, points, box_candidates(cloud, points), t);
  EXPECT_GT((gradient(t, 0, f) - projected).norm(), 0.1 * projected.norm());
}

TEST(MlsReducedBasis, LineOfParticlesGetsTheExactDerivativeAlongTheLine) {
  // Too few directions for the plane: the fallback goes on to the linear basis along the line.
  const Vec3 u = Vec3(0.3, 1.0, 0.5).normalized();
  Cloud cloud;
  for (int i = 0; i < 8; ++i) {
    cloud.position.push_back(Vec3(0.1, 0.2, 0.0) + kSpacing * i * u);
    cloud.support.push_back(Vec3::Constant(1.8 * kSpacing));
  }
  const std::vector<Vec3> points{cloud.position[0], cloud.position[4]};
  const std::vector<double> f = sample(cloud, linear_field);
  const auto kernel = make_kernel("cubic_sphere");
  ShapeFunctionSettings settings{Basis::Linear, 1, 1e-3};
  settings.reduced_basis_fallback = true;
  const MlsShapeFunctions mls(*kernel, settings);
  ShapeFunctionTable t;
  mls.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), t);
  EXPECT_EQ(mls.reduced_basis_points(), 2);
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(interpolate(t, p, f), linear_field(points[p]), 1e-11);
    EXPECT_LT((gradient(t, p, f) - u * u.dot(kLinearGradient)).norm(), 1e-9);
  }
}

TEST(MlsReducedBasis, AGivenPlaneIsTriedFirst) {
  // A layer tilted out of z = 0 with the plane z = 0 named (as a wall's tangent plane is):
  // the basis is then [1, x, y], which reproduces a field of x and y exactly on any nodes,
  // with the gradient (b, c, 0). The layer's own plane would give its projection instead.
  const Vec3 u = Vec3(1.0, 0.0, 0.25).normalized();
  const Vec3 v = Vec3(0.0, 1.0, -0.15).normalized();
  const Cloud cloud = tilted_layer(Vec3::Zero(), u, v, 1.8);
  const std::vector<Vec3> points{cloud.position[14], cloud.position[21]};
  const auto field = [](const Vec3& x) { return 0.7 - 1.3 * x.x() + 0.4 * x.y(); };
  const Vec3 exact(-1.3, 0.4, 0.0);
  const std::vector<double> f = sample(cloud, field);
  const auto kernel = make_kernel("cubic_sphere");
  ShapeFunctionSettings settings{Basis::Linear, 1, 1e-3};
  settings.reduced_basis_fallback = true;
  const MlsShapeFunctions mls(*kernel, settings);
  ShapeFunctionTable named, own;
  const std::vector<Vec3> planes(points.size(), Vec3::UnitZ());
  mls.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), named, nullptr, &planes);
  mls.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), own);
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(interpolate(named, p, f), field(points[p]), 1e-11);
    EXPECT_LT((gradient(named, p, f) - exact).norm(), 1e-9);
    EXPECT_GT((gradient(own, p, f) - exact).norm(), 0.05);
  }
  const std::vector<Vec3> too_few(1, Vec3::UnitZ());
  EXPECT_THROW(mls.compute(cloud.position, cloud.support, points, box_candidates(cloud, points), named, nullptr,
                           &too_few),
               Error);
}

TEST(MlsReducedBasis, PointWithOneNodeIsStillReported) {
  // One node cannot carry even the line basis: without Shepard the point is an error.
  Cloud cloud = make_lattice(1.5, 0.0, 1);
  const Vec3 far(3.0, 3.0, 3.0);
  cloud.position.push_back(far + Vec3(0.05, 0.0, 0.0));
  cloud.support.push_back(Vec3::Constant(0.15));
  const auto kernel = make_kernel("cubic_sphere");
  ShapeFunctionSettings settings{Basis::Linear, 1, 1e-3};
  settings.reduced_basis_fallback = true;
  const std::string message = error_message(MlsShapeFunctions(*kernel, settings), cloud, {far});
  EXPECT_NE(message.find("only 1 node(s)"), std::string::npos) << message;
}

// --- interface checks ---------------------------------------------------------------

TEST(MlsShapeFunctionsInterface, LowerOrdersLeaveDerivativeArraysEmpty) {
  const Cloud cloud = make_lattice(1.5, 0.0, 1);
  const std::vector<Vec3> points{Vec3(0.4, 0.4, 0.4)};
  const auto kernel = make_kernel("cubic_box");
  ShapeFunctionTable t;
  MlsShapeFunctions(*kernel, {Basis::Linear, 0, 1e-10}).compute(cloud.position, cloud.support, points,
                                                               box_candidates(cloud, points), t);
  EXPECT_EQ(t.order, 0);
  EXPECT_TRUE(t.gradient.empty());
  EXPECT_TRUE(t.hessian.empty());
  const std::vector<double> f = sample(cloud, linear_field);
  EXPECT_NEAR(interpolate(t, 0, f), linear_field(points[0]), 1e-12);
  EXPECT_THROW(gradient(t, 0, f), Error);
  EXPECT_THROW(interpolate(t, 0, std::vector<double>(3, 0.0)), Error);  // wrong field size
}

TEST(MlsShapeFunctionsInterface, RejectsInconsistentInput) {
  const Cloud cloud = make_lattice(1.5, 0.0, 1);
  const std::vector<Vec3> points{Vec3(0.4, 0.4, 0.4)};
  const auto kernel = make_kernel("cubic_box");
  const MlsShapeFunctions mls(*kernel, {});
  ShapeFunctionTable t;
  const NeighbourList candidates = box_candidates(cloud, points);
  std::vector<Vec3> short_support(cloud.support.begin(), cloud.support.end() - 1);
  EXPECT_THROW(mls.compute(cloud.position, short_support, points, candidates, t), Error);
  EXPECT_THROW(mls.compute(cloud.position, cloud.support, {points[0], points[0]}, candidates, t), Error);
  std::vector<Vec3> bad_support = cloud.support;
  bad_support[3] = Vec3(0.1, 0.0, 0.1);
  EXPECT_THROW(mls.compute(cloud.position, bad_support, points, candidates, t), Error);
  EXPECT_THROW(MlsShapeFunctions(*kernel, {Basis::Linear, 3, 1e-10}), Error);
  EXPECT_THROW(parse_basis("cubic"), Error);
  EXPECT_EQ(parse_basis("quadratic"), Basis::Quadratic);
}

}  // namespace
}  // namespace ispg
