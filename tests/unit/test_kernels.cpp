// Property tests run over every kernel in kernel_names(): a kernel added to the registry is
// tested without touching this file. Support radii are anisotropic on purpose, so that an
// axis mix-up in a derivative formula shows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/kernel_factory.hpp"

namespace ispg {
namespace {

const Vec3 kSupport(0.30, 0.25, 0.35);

/// Points in the box [-1.2 a, 1.2 a]: about half inside a spherical support.
std::vector<Vec3> sample_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) points.push_back(Vec3(u(rng), u(rng), u(rng)).cwiseProduct(kSupport));
  return points;
}

class KernelProperties : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { kernel = make_kernel(GetParam()); }
  /// Kernel value at the centre: the scale of values; scale/a and scale/a^2 are those
  /// of gradients and Hessians.
  double peak() const { return kernel->value(Vec3::Zero(), kSupport); }
  std::unique_ptr<Kernel> kernel;
};

TEST_P(KernelProperties, NameRoundTripsThroughFactory) { EXPECT_EQ(kernel->name(), GetParam()); }

TEST_P(KernelProperties, PositiveInsideSupportAndZeroOutside) {
  int inside = 0, outside = 0;
  for (const Vec3& r : sample_points(4000, 1)) {
    const KernelDerivatives d = kernel->evaluate(r, kSupport, 2);
    EXPECT_EQ(kernel->value(r, kSupport), kernel->evaluate(r, kSupport, 0).value);
    EXPECT_DOUBLE_EQ(d.value, kernel->value(r, kSupport));
    if (kernel->in_support(r, kSupport)) {
      ++inside;
      EXPECT_GT(d.value, 0.0) << "at r = " << r.transpose();
    } else {
      ++outside;
      EXPECT_EQ(d.value, 0.0) << "at r = " << r.transpose();
      EXPECT_EQ(d.gradient.norm(), 0.0);
      EXPECT_EQ(d.hessian.norm(), 0.0);
    }
  }
  // Both branches exercised, and the support is the documented shape.
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 500);
  const Vec3 corner = 0.9 * kSupport;  // inside the box, outside the sphere (|0.9 (1,1,1)| > 1)
  EXPECT_EQ(kernel->in_support(corner, kSupport), kernel->box_support());
  EXPECT_FALSE(kernel->in_support(Vec3(1.0001 * kSupport.x(), 0.0, 0.0), kSupport));
  EXPECT_TRUE(kernel->in_support(Vec3(0.9999 * kSupport.x(), 0.0, 0.0), kSupport));
}

TEST_P(KernelProperties, EvenInEveryCoordinate) {
  for (const Vec3& r : sample_points(500, 2)) {
    const KernelDerivatives d = kernel->evaluate(r, kSupport, 2);
    const KernelDerivatives m = kernel->evaluate(-r, kSupport, 2);
    const double tol = 1e-14 * peak();
    EXPECT_NEAR(d.value, m.value, tol);
    EXPECT_NEAR((d.gradient + m.gradient).norm(), 0.0, tol / kSupport.minCoeff());
    EXPECT_NEAR((d.hessian - m.hessian).norm(), 0.0, tol / std::pow(kSupport.minCoeff(), 2));
    EXPECT_NEAR((d.hessian - d.hessian.transpose()).norm(), 0.0, tol / std::pow(kSupport.minCoeff(), 2));
    for (int axis = 0; axis < 3; ++axis) {  // reflection of one axis
      Vec3 reflected = r;
      reflected[axis] = -reflected[axis];
      EXPECT_NEAR(kernel->value(reflected, kSupport), d.value, tol);
    }
  }
}

TEST_P(KernelProperties, GradientAndHessianMatchCentralDifferences) {
  // Central differences have error O(step^2) where the kernel is smooth. Where a third
  // derivative jumps (the |r|^3 term at the centre of the cubic spline and of Wendland C2,
  // z = 1/2 of the cubic spline) the difference of gradients has error O(step), about
  // 5e-6 of the Hessian here; at a jump of the second derivative (z = 1/3 and z = 1 of the
  // C1 quadratic spline) the error is O(1) but only within one step of it, which the
  // random points miss.
  const double step = 1e-6 * kSupport.minCoeff();
  const double grad_scale = peak() / kSupport.minCoeff();
  const double hess_scale = kernel->evaluate(Vec3::Zero(), kSupport, 2).hessian.cwiseAbs().maxCoeff();
  std::vector<Vec3> points = sample_points(2000, 3);
  points.push_back(Vec3::Zero());  // the node itself: every nodal integration point sees it
  points.push_back(Vec3(0.0, 0.3 * kSupport.y(), 0.0));
  for (const Vec3& r : points) {
    const KernelDerivatives d = kernel->evaluate(r, kSupport, 2);
    Vec3 fd_gradient;
    Mat3 fd_hessian;
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = step * Vec3::Unit(i);
      fd_gradient[i] = (kernel->value(r + e, kSupport) - kernel->value(r - e, kSupport)) / (2 * step);
      fd_hessian.col(i) =
          (kernel->evaluate(r + e, kSupport, 1).gradient - kernel->evaluate(r - e, kSupport, 1).gradient) /
          (2 * step);
    }
    EXPECT_NEAR((d.gradient - fd_gradient).norm(), 0.0, 1e-7 * grad_scale) << "at r = " << r.transpose();
    EXPECT_NEAR((d.hessian - fd_hessian).norm(), 0.0, 2e-5 * hess_scale) << "at r = " << r.transpose();
    // Lower orders of evaluate() agree with the full one.
    EXPECT_EQ(kernel->evaluate(r, kSupport, 1).gradient, d.gradient);
  }
}

TEST_P(KernelProperties, SphericalKernelsDecreaseAlongRays) {
  if (kernel->box_support()) GTEST_SKIP() << "box kernels decrease along axes, not along every ray";
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int ray = 0; ray < 100; ++ray) {
    const Vec3 direction = Vec3(n(rng), n(rng), n(rng)).normalized();
    // Point at normalised distance t along the ray (|r ./ a| = t).
    const double scale = 1.0 / direction.cwiseQuotient(kSupport).norm();
    double previous = kernel->value(Vec3::Zero(), kSupport);
    for (int k = 1; k <= 120; ++k) {
      const double t = k / 100.0;
      const Vec3 r = t * scale * direction;
      const KernelDerivatives d = kernel->evaluate(r, kSupport, 1);
      if (k < 100) {
        EXPECT_LT(d.value, previous) << "t = " << t;
        EXPECT_LT(d.gradient.dot(r), 0.0) << "radial derivative must be negative at t = " << t;
      } else if (k > 100) {
        EXPECT_EQ(d.value, 0.0) << "t = " << t;
      }
      previous = d.value;
    }
  }
}

TEST_P(KernelProperties, IntegratesToOneOverItsSupport) {
  // Midpoint rule on a 90^3 grid over the bounding box of the support; the kernels are at
  // least C1 across the support boundary, so the rule converges as O(h^2).
  const int n = 90;
  const Vec3 h = 2.0 * kSupport / n;
  double integral = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 r = -kSupport + Vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z());
        integral += kernel->value(r, kSupport);
      }
  EXPECT_NEAR(integral * h.prod(), 1.0, 1e-5);
}

TEST_P(KernelProperties, RejectsDerivativeOrderThree) {
  EXPECT_THROW(kernel->evaluate(Vec3::Zero(), kSupport, 3), Error);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelProperties, ::testing::ValuesIn(kernel_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

TEST(KernelFactory, UnknownNameListsValidNames) {
  try {
    make_kernel("gaussian");
    FAIL() << "expected ispg::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("gaussian"), std::string::npos);
    for (const std::string& name : kernel_names()) EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(KernelFactory, ListsTheFourKernels) {
  EXPECT_EQ(kernel_names(),
            (std::vector<std::string>{"cubic_box", "cubic_sphere", "quadratic_sphere", "wendland_c2"}));
}

}  // namespace
}  // namespace ispg
