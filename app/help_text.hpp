#pragma once
// `ispg --help`, `ispg --version` and `ispg describe`, printed from the same parameter
// declarations that validate the input.
#include <ostream>
#include <string>

namespace ispg {

void print_help(std::ostream& out);
void print_version(std::ostream& out);
/// Everything (empty topic), one module, or one framework section. Throws
/// InputError listing the valid topics for an unknown name.
void print_description(std::ostream& out, const std::string& topic);

}  // namespace ispg
