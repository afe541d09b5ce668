#include "framework/linalg/solve_report.hpp"

#include <sstream>

namespace ispg {

std::string SolveReport::to_string() const {
  std::ostringstream os;
  os.precision(3);
  os << solver << (converged ? " converged: " : " did NOT converge: ") << iterations
     << (iterations == 1 ? " iteration" : " iterations") << ", relative residual " << relative_residual
     << (converged ? " <= " : " > ") << "tolerance " << tolerance << "; setup " << setup_seconds << " s"
     << (preconditioner_reused ? " (reused)" : "") << ", total " << seconds << " s";
  return os.str();
}

}  // namespace ispg
