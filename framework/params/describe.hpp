#pragma once
// Prints a valid-parameter list as a commented YAML template: every key with its default,
// type, unit, range or choices and its sentence of documentation. `ispg describe` and
// `ispg --help` print from here, so the documentation is the declaration.
#include <Teuchos_ParameterList.hpp>

#include <ostream>

namespace ispg::params {

void describe(std::ostream& out, const Teuchos::ParameterList& valid, int indent = 0);

}  // namespace ispg::params
