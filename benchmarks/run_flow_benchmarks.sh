#!/usr/bin/env bash
# Cost of the incompressible flow step: the hydrostatic column (tests/verification/
# hydrostatic.yaml) for 10 steps at three resolutions, at 1 and 2 ranks, and where the
# time goes (the solvers' share from summary.json). Recorded with the commit and the
# machine in benchmarks/results/flow-<commit>.txt. Build first.
#   benchmarks/run_flow_benchmarks.sh [build_dir=build]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh" "${1:-}"
out="$root/benchmarks/results/flow-$commit.txt"
scratch=$(mktemp -d)
{
  print_header "ISPG flow-step benchmark"
  echo
  echo "ranks layers particles steps wall_s s_per_particle_step prediction_s projection_s pressure_s"
  for ranks in 1 2; do
    for h in 0.1 0.05 0.0333333333333333; do
      dir="$scratch/r${ranks}_h$h"
      mpiexec -n "$ranks" "$build/bin/ispg" run "$root/tests/verification/hydrostatic.yaml" --output "$dir" \
        --set scene.blocks.column.spacing=$h --set time.max_steps=10 --progress none > /dev/null
      /usr/bin/python3 - "$dir/summary.json" "$ranks" "$h" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
s = {k.split(":")[0]: v["seconds"] for k, v in d["solvers"].items()}
print(sys.argv[2], round(1 / float(sys.argv[3])), d["particles"], d["steps"], "%.2f" % d["wall_seconds"],
      "%.3g" % d["seconds_per_particle_step"], "%.2f" % s.get("prediction", 0), "%.2f" % s.get("projection", 0),
      "%.2f" % s.get("pressure", 0))
PY
    done
  done
} 2>&1 | tee "$out"
rm -rf "$scratch"
echo "recorded in $out"
