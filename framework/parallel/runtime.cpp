#include "framework/parallel/runtime.hpp"

#include <Tpetra_Core.hpp>

namespace ispg {

// Tpetra's ScopeGuard initialises MPI (unless already initialised) and Kokkos, and
// finalises them in the right order.
struct Runtime::Impl {
  Impl(int* argc, char*** argv) : guard(argc, argv) {}
  Tpetra::ScopeGuard guard;
};

Runtime::Runtime(int* argc, char*** argv) : impl_(std::make_unique<Impl>(argc, argv)) {}
Runtime::~Runtime() = default;

}  // namespace ispg
