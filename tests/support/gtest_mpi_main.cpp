// GoogleTest main for every test executable: initialises MPI (and Kokkos through
// Tpetra where used) and lets only rank 0 print, so results at 2 ranks stay readable.
#include <gtest/gtest.h>
#include <mpi.h>

#include "framework/parallel/runtime.hpp"

int main(int argc, char** argv) {
  ispg::Runtime runtime(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  int any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return any_failed;
}
