#pragma once
// File-system work done by rank 0 alone (create a directory, rename a file, write a small
// text file) inside a collective step. If rank 0 fails, every rank must throw, or the
// others would run on into the next collective call and hang; so the outcome is
// broadcast and every rank throws the same ispg::Error.
#include <functional>

#include "framework/parallel/communicator.hpp"

namespace ispg {

/// Runs `task` on rank 0 only; collective. An exception from `task` is rethrown on every
/// rank as ispg::Error with the same message, prefixed "rank 0: " (throw_if_any_rank).
void run_on_root(const Communicator& comm, const std::function<void()>& task);

}  // namespace ispg
