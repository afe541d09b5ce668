#pragma once
// Errors found by one rank inside a collective operation. Throwing on that rank alone
// would leave the others waiting forever in the next collective call, so every rank
// takes part in the check and all of them throw the same message.
#include <string>

#include "framework/core/error.hpp"

namespace ispg {

class Communicator;

/// Collective: when `message` is non-empty on any rank, throws ispg::Error on every
/// rank with the message of the lowest such rank, prefixed by "rank r: ".
void throw_if_any_rank(const std::string& message, const Communicator& comm);

/// Collective: runs `work` on every rank; an ispg::Error it throws on any rank is thrown
/// on all of them (throw_if_any_rank). For rank-local work, such as shape functions, that
/// can fail on one rank only.
template <class Work>
void run_on_every_rank(Work&& work, const Communicator& comm) {
  std::string failure;
  try {
    work();
  } catch (const Error& e) {
    failure = e.what();
  }
  throw_if_any_rank(failure, comm);
}

}  // namespace ispg
