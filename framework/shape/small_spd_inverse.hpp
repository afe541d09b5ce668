#pragma once
// Inverse of a small symmetric positive-definite matrix (the MLS moment matrix) through a
// Cholesky factorisation, with its exact 1-norm reciprocal condition number.
//
// Written out for compile-time sizes because Eigen's LLT routes multi-column solves of
// fixed-size matrices through its blocked general-size triangular solver, and its rcond()
// estimator needs several more solves; together they were a quarter of the shape-function
// time. With the inverse at hand, rcond_1 = 1 / (|M|_1 |M^-1|_1) is exact and each right-hand
// side is one small matrix product.
#include <Eigen/Core>
#include <cmath>

namespace ispg {

template <int N>
struct SmallSpdInverse {
  using Matrix = Eigen::Matrix<double, N, N>;

  /// Writes M^-1 and returns rcond_1(M); returns 0 (inverse unset) when a Cholesky pivot
  /// is not positive, i.e. M is singular or indefinite in floating point.
  static double invert(const Matrix& m, Matrix& inverse) {
    Matrix l = Matrix::Zero();  // Cholesky factor, lower
    for (int j = 0; j < N; ++j) {
      double d = m(j, j);
      for (int k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
      if (!(d > 0.0)) return 0.0;
      l(j, j) = std::sqrt(d);
      const double inv_pivot = 1.0 / l(j, j);
      for (int i = j + 1; i < N; ++i) {
        double s = m(i, j);
        for (int k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
        l(i, j) = s * inv_pivot;
      }
    }
    Matrix l_inv = Matrix::Zero();  // L^-1, lower
    for (int j = 0; j < N; ++j) {
      l_inv(j, j) = 1.0 / l(j, j);
      for (int i = j + 1; i < N; ++i) {
        double s = 0.0;
        for (int k = j; k < i; ++k) s -= l(i, k) * l_inv(k, j);
        l_inv(i, j) = s / l(i, i);
      }
    }
    inverse.noalias() = l_inv.transpose().lazyProduct(l_inv);  // M^-1 = L^-T L^-1
    const double norm = m.cwiseAbs().colwise().sum().maxCoeff();
    const double inverse_norm = inverse.cwiseAbs().colwise().sum().maxCoeff();
    return 1.0 / (norm * inverse_norm);
  }
};

}  // namespace ispg
