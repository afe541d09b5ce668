#include "physics/poisson/manufactured_solution.hpp"

#include <cmath>

namespace ispg {

ManufacturedSolution::ManufacturedSolution(const std::string& kind, double wavenumber, double extent)
    : sine_(kind == "sine"), a_(M_PI * wavenumber / extent) {}

double ManufacturedSolution::value(const Vec3& p) const {
  const double x = p.x(), y = p.y(), z = p.z();
  if (sine_) return std::sin(a_ * x + 0.3) * std::sin(a_ * y + 0.5) * std::sin(a_ * z + 0.7);
  return 1 + x - 2 * y + 0.5 * z + x * x + 2 * y * y - 0.5 * z * z + x * y - y * z;
}

double ManufacturedSolution::laplacian(const Vec3& p) const {
  if (sine_) return -3 * a_ * a_ * value(p);
  return 5.0;
}

}  // namespace ispg
