#pragma once
// Errors found by one rank inside a collective operation. Throwing on that rank alone
// would leave the others waiting forever in the next collective call, so every rank
// takes part in the check and all of them throw the same message.
#include <string>

namespace ispg {

class Communicator;

/// Collective: when `message` is non-empty on any rank, throws ispg::Error on every
/// rank with the message of the lowest such rank, prefixed by "rank r: ".
void throw_if_any_rank(const std::string& message, const Communicator& comm);

}  // namespace ispg
