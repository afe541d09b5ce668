#!/usr/bin/env bash
# Runs the foundation benchmarks (neighbour search, shape-function cost, solver iterations
# at 1 and 2 ranks) and records their output with the commit and the machine in
# benchmarks/results/foundation-<commit>.txt. Build first (scripts/bootstrap.sh or ninja).
#   benchmarks/run_foundation_benchmarks.sh [build_dir=build]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh" "${1:-}"
out="$root/benchmarks/results/foundation-$commit.txt"
{
  print_header "ISPG foundation benchmarks"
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
