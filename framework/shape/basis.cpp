#include "framework/shape/basis.hpp"

#include "framework/core/error.hpp"

namespace ispg {

Basis parse_basis(const std::string& name) {
  if (name == "linear") return Basis::Linear;
  if (name == "quadratic") return Basis::Quadratic;
  throw Error("unknown MLS basis '" + name + "'; valid bases are: linear, quadratic");
}

std::string basis_name(Basis basis) { return basis == Basis::Linear ? "linear" : "quadratic"; }

int basis_size(Basis basis) { return basis == Basis::Linear ? 4 : 10; }

}  // namespace ispg
