#include "framework/parallel/collective_error.hpp"

#include <mpi.h>

#include <climits>

#include "framework/core/error.hpp"
#include "framework/parallel/communicator.hpp"

namespace ispg {

void throw_if_any_rank(const std::string& message, const Communicator& comm) {
  const int failing = comm.min(message.empty() ? INT_MAX : comm.rank());
  if (failing == INT_MAX) return;
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, failing, comm.raw());
  std::string text = comm.rank() == failing ? message : std::string(static_cast<std::size_t>(length), ' ');
  MPI_Bcast(text.data(), length, MPI_CHAR, failing, comm.raw());
  throw Error("rank " + std::to_string(failing) + ": " + text);
}

}  // namespace ispg
