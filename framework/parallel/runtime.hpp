#pragma once
// Process-wide initialisation of MPI and of Kokkos/Tpetra. Create exactly one Runtime at
// the top of main(); it finalises both when it goes out of scope.
#include <memory>

namespace ispg {

class Runtime {
 public:
  Runtime(int* argc, char*** argv);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ispg
