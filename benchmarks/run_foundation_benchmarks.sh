#!/usr/bin/env bash
# Runs the foundation benchmarks (neighbour search, shape-function cost, solver iterations
# at 1 and 2 ranks) and records their output with the commit and the machine in
# benchmarks/results/foundation-<commit>.txt. Build first (scripts/bootstrap.sh or ninja).
#   benchmarks/run_foundation_benchmarks.sh [build_dir=build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
commit=$(git -C "$root" rev-parse --short=12 HEAD)
mkdir -p "$root/benchmarks/results"
out="$root/benchmarks/results/foundation-$commit.txt"
{
  echo "# ISPG foundation benchmarks"
  echo "commit: $commit$(git -C "$root" diff --quiet HEAD -- framework physics || echo ' (modified)')"
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo "## bench_neighbour_search"
  "$build/bin/bench_neighbour_search"
  echo
  echo "## bench_shape_function_cost"
  "$build/bin/bench_shape_function_cost"
  echo
  echo "## bench_solver_iterations, 1 rank"
  mpiexec -n 1 "$build/bin/bench_solver_iterations"
  echo
  echo "## bench_solver_iterations, 2 ranks"
  mpiexec -n 2 "$build/bin/bench_solver_iterations"
} 2>&1 | tee "$out"
echo "recorded in $out"
