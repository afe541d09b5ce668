#!/usr/bin/env bash
# One command from a fresh clone: install what is missing, build into build/, then
#   bootstrap.sh demo   run the main demo case (tutorial 01: the solder cube at 60 and 120 degrees)
#   bootstrap.sh test   run the whole test suite (ctest, MPI tests at 1 and 2 ranks)
set -euo pipefail
mode=${1:-demo}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/install_dependencies.sh
# Open MPI refuses to run as root without these; oversubscription lets 2-rank tests run on 1 core.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
case "$mode" in
  demo)
    /usr/bin/python3 tutorials/01_solder_cube_to_cap/run_tutorial.py --ispg build/bin/ispg --out build/demo
    ;;
  test)
    # ctest runs two tests at a time: one thread each (framework/parallel/threads.hpp).
    OMP_NUM_THREADS=1 ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 900
    ;;
  *)
    echo "usage: scripts/bootstrap.sh [demo|test]" >&2
    exit 2
    ;;
esac
