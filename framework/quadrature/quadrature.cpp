#include "framework/quadrature/quadrature.hpp"

namespace ispg {

Quadrature::~Quadrature() = default;

}  // namespace ispg
