#pragma once
// Polynomial bases of the moving-least-squares approximation.
#include <string>

namespace ispg {

/// Linear: p = [1, x, y, z] (the paper's choice, Sec. 3.1); Quadratic adds the six
/// second-degree monomials [x^2, y^2, z^2, xy, yz, zx].
enum class Basis { Linear, Quadratic };

/// "linear" or "quadratic"; throws ispg::Error naming the valid values otherwise.
Basis parse_basis(const std::string& name);
std::string basis_name(Basis basis);
/// Number of basis terms: 4 (linear) or 10 (quadratic) in 3D.
int basis_size(Basis basis);

}  // namespace ispg
