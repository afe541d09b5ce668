#include "framework/parallel/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ispg {

int threads_per_rank() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace ispg
