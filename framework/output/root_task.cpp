#include "framework/output/root_task.hpp"

#include <exception>
#include <string>

#include "framework/parallel/collective_error.hpp"

namespace ispg {

void run_on_root(const Communicator& comm, const std::function<void()>& task) {
  std::string failure;
  if (comm.is_root()) {
    try {
      task();
    } catch (const std::exception& e) {
      failure = e.what();
      if (failure.empty()) failure = "unknown failure";
    }
  }
  throw_if_any_rank(failure, comm);
}

}  // namespace ispg
