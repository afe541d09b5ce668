#include "framework/output/root_task.hpp"

#include <exception>
#include <string>

#include "framework/core/error.hpp"

namespace ispg {

void run_on_root(const Communicator& comm, const std::function<void()>& task) {
  std::string failure;
  if (comm.is_root()) {
    try {
      task();
    } catch (const std::exception& e) {
      failure = e.what();
      if (failure.empty()) failure = "unknown failure on rank 0";
    }
  }
  long long length = static_cast<long long>(failure.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, comm.raw());
  if (length == 0) return;
  failure.resize(static_cast<std::size_t>(length));
  MPI_Bcast(failure.data(), static_cast<int>(length), MPI_CHAR, 0, comm.raw());
  throw Error(failure);
}

}  // namespace ispg
