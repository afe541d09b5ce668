#pragma once
// A thin value wrapper around an MPI communicator with the collectives the framework
// uses. Keeps <mpi.h> usage in one place and the call sites short.
#include <mpi.h>

#include <cstdint>
#include <vector>

namespace ispg {

class Communicator {
 public:
  explicit Communicator(MPI_Comm comm = MPI_COMM_WORLD);
  MPI_Comm raw() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  double sum(double v) const;
  double max(double v) const;
  double min(double v) const;
  long long sum(long long v) const;
  long long max(long long v) const;
  int sum(int v) const;
  int max(int v) const;
  int min(int v) const;
  /// Element-wise sums over ranks, in place.
  void sum_in_place(std::vector<double>& v) const;
  void sum_in_place(std::vector<long long>& v) const;
  /// Gathers one value from every rank, on every rank.
  std::vector<long long> all_gather(long long v) const;
  std::vector<double> all_gather(const std::vector<double>& v_same_size_on_all) const;
  void barrier() const;
  /// True on every rank if it is true on any rank.
  bool any(bool v) const;

 private:
  MPI_Comm comm_;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace ispg
