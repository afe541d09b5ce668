#include "framework/parallel/communicator.hpp"

namespace ispg {

Communicator::Communicator(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

namespace {
template <class T>
T reduce(MPI_Comm comm, T v, MPI_Datatype type, MPI_Op op) {
  T out{};
  MPI_Allreduce(&v, &out, 1, type, op, comm);
  return out;
}
}  // namespace

double Communicator::sum(double v) const { return reduce(comm_, v, MPI_DOUBLE, MPI_SUM); }
double Communicator::max(double v) const { return reduce(comm_, v, MPI_DOUBLE, MPI_MAX); }
double Communicator::min(double v) const { return reduce(comm_, v, MPI_DOUBLE, MPI_MIN); }
long long Communicator::sum(long long v) const { return reduce(comm_, v, MPI_LONG_LONG, MPI_SUM); }
long long Communicator::max(long long v) const { return reduce(comm_, v, MPI_LONG_LONG, MPI_MAX); }
int Communicator::sum(int v) const { return reduce(comm_, v, MPI_INT, MPI_SUM); }
int Communicator::max(int v) const { return reduce(comm_, v, MPI_INT, MPI_MAX); }
int Communicator::min(int v) const { return reduce(comm_, v, MPI_INT, MPI_MIN); }

void Communicator::sum_in_place(std::vector<double>& v) const {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm_);
}
void Communicator::sum_in_place(std::vector<long long>& v) const {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_LONG_LONG, MPI_SUM, comm_);
}

std::vector<long long> Communicator::all_gather(long long v) const {
  std::vector<long long> out(size_);
  MPI_Allgather(&v, 1, MPI_LONG_LONG, out.data(), 1, MPI_LONG_LONG, comm_);
  return out;
}

std::vector<double> Communicator::all_gather(const std::vector<double>& v) const {
  std::vector<double> out(v.size() * size_);
  MPI_Allgather(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, out.data(),
                static_cast<int>(v.size()), MPI_DOUBLE, comm_);
  return out;
}

void Communicator::barrier() const { MPI_Barrier(comm_); }

bool Communicator::any(bool v) const { return max(v ? 1 : 0) == 1; }

}  // namespace ispg
