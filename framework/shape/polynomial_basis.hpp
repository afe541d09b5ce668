#pragma once
// Compile-time polynomial bases for the MLS hot loop: p(xi) and the derivatives of p at
// xi = 0, the only place where the shifted basis p((x - x_eval) / h) is differentiated.
#include <Eigen/Core>

#include "framework/core/types.hpp"
#include "framework/shape/basis.hpp"

namespace ispg {

/// Order of the six independent second derivatives: xx, yy, zz, xy, yz, zx.
constexpr int kHessianPairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};

template <Basis B>
struct PolynomialBasis;

template <>
struct PolynomialBasis<Basis::Linear> {
  static constexpr int kSize = 4;
  using Vector = Eigen::Matrix<double, kSize, 1>;
  static Vector evaluate(const Vec3& xi) { return Vector(1.0, xi.x(), xi.y(), xi.z()); }
  /// Column i: d p / d xi_i at 0.
  static Eigen::Matrix<double, kSize, 3> first_derivatives_at_origin() {
    Eigen::Matrix<double, kSize, 3> d = Eigen::Matrix<double, kSize, 3>::Zero();
    d(1, 0) = d(2, 1) = d(3, 2) = 1.0;
    return d;
  }
  /// Column q: d2 p / d xi_i d xi_j at 0 for the pair kHessianPairs[q].
  static Eigen::Matrix<double, kSize, 6> second_derivatives_at_origin() {
    return Eigen::Matrix<double, kSize, 6>::Zero();
  }
};

template <>
struct PolynomialBasis<Basis::Quadratic> {
  static constexpr int kSize = 10;
  using Vector = Eigen::Matrix<double, kSize, 1>;
  static Vector evaluate(const Vec3& xi) {
    Vector p;
    p << 1.0, xi.x(), xi.y(), xi.z(), xi.x() * xi.x(), xi.y() * xi.y(), xi.z() * xi.z(), xi.x() * xi.y(),
        xi.y() * xi.z(), xi.z() * xi.x();
    return p;
  }
  static Eigen::Matrix<double, kSize, 3> first_derivatives_at_origin() {
    Eigen::Matrix<double, kSize, 3> d = Eigen::Matrix<double, kSize, 3>::Zero();
    d(1, 0) = d(2, 1) = d(3, 2) = 1.0;
    return d;
  }
  static Eigen::Matrix<double, kSize, 6> second_derivatives_at_origin() {
    Eigen::Matrix<double, kSize, 6> d = Eigen::Matrix<double, kSize, 6>::Zero();
    d(4, 0) = d(5, 1) = d(6, 2) = 2.0;  // x^2, y^2, z^2
    d(7, 3) = d(8, 4) = d(9, 5) = 1.0;  // xy, yz, zx
    return d;
  }
};

}  // namespace ispg
