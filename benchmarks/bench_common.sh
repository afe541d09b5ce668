# Sourced by the benchmark scripts: where the tree and the build are, MPI as root, and the
# header (commit, date, machine, load) that every results file starts with.
#   source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh" [build_dir]
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
commit=$(git -C "$root" rev-parse --short=12 HEAD)
mkdir -p "$root/benchmarks/results"

# print_header TITLE
print_header() {
  echo "# $1"
  echo "commit: $commit$(git -C "$root" diff --quiet HEAD -- framework physics || echo ' (modified)')"
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
}
