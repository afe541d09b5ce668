#pragma once
// Manufactured solutions of the Poisson equation: a field u with a known Laplacian, so
// that the particle discretization's error can be measured against the exact solution.
#include <string>

#include "framework/core/types.hpp"

namespace ispg {

class ManufacturedSolution {
 public:
  /// "sine": u = sin(a x + 0.3) sin(a y + 0.5) sin(a z + 0.7) with a = pi * wavenumber / L
  ///   (L = the cloud's largest extent), lap u = -3 a^2 u; the phase shifts keep u non-zero
  ///   on the boundary, so the Dirichlet rows are exercised.
  /// "quadratic": u = 1 + x - 2y + z/2 + x^2 + 2y^2 - z^2/2 + xy - yz, lap u = 5; the
  ///   quadratic MLS basis reproduces it exactly (up to the solver tolerance).
  ManufacturedSolution(const std::string& kind, double wavenumber, double extent);
  double value(const Vec3& x) const;
  double laplacian(const Vec3& x) const;

 private:
  bool sine_;
  double a_;
};

}  // namespace ispg
