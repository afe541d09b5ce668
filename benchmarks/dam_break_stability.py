#!/usr/bin/env python3
"""Stress test of the dam break's numerical stability: how often a run survives to T = 3.1.

A run of tests/verification/dam_break.yaml can stop long before its end (a burst, a failed
pressure solve), and whether it does is sensitive to perturbations at round-off level: the
slab thickness 3 h written as 0.3 or as 0.30000000000000004 decided between T = 1.08 and
T = 3.1 for the same settings. One run is therefore no evidence either way. This script
runs the case at one resolution with its particles jittered by `--jitter` spacings under
several seeds, for each named setting (`--variant name:key=value,key=value`), and records
the time each run reached, why it stopped, and the front error against Martin and Moyce at
the table's times it reached. Results go to benchmarks/results/dam-break-stability-<across>-across-<commit>.txt.

  python3 benchmarks/dam_break_stability.py --ispg build/bin/ispg --across 10 \\
      --variant base: --variant shift5:modules.incompressible.shifting=5
"""
import argparse
import os
import platform
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "tests", "verification", "dam_break.yaml")
sys.path.insert(0, os.path.join(ROOT, "tests", "verification"))
from dam_break_common import FRONT_TABLE, compare, read_history, resolution_overrides  # noqa: E402

END_T = 3.1


def run_one(ispg, out, across, jitter, seed, settings):
    cmd = [ispg, "run", CASE, "--output", out, "--progress", "none"]
    overrides = dict(resolution_overrides(across))
    overrides["scene.blocks.column.jitter"] = jitter
    overrides["scene.blocks.column.seed"] = seed
    for key, value in overrides.items():
        cmd += ["--set", "%s=%s" % (key, value)]
    for kv in settings:
        cmd += ["--set", kv]
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rows = read_history(os.path.join(out, "history.csv"))
    reason = "end" if done.returncode == 0 else (
        "burst" if "max_courant" in done.stdout else "pressure solve" if "Belos" in done.stdout else "error")
    errors = [e["relative_error"] for e in compare(rows, "time_front", "front_position", FRONT_TABLE, float("inf"))]
    return rows[-1]["time_front"], reason, errors


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ispg", required=True)
    parser.add_argument("--across", type=int, default=10, help="particles across the column width a")
    parser.add_argument("--jitter", type=float, default=1e-3, help="fraction of the spacing")
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--variant", action="append", default=[], help="name:key=value,key=value")
    args = parser.parse_args()
    variants = [(v.split(":", 1)[0], [kv for kv in v.split(":", 1)[1].split(",") if kv]) for v in args.variant]
    if not variants:
        variants = [("case", [])]
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"], stdout=subprocess.PIPE,
                            text=True).stdout.strip() or "unknown"
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                           stdout=subprocess.PIPE, text=True).stdout.strip()
    if dirty:
        commit += "-modified"
    os.makedirs(os.path.join(ROOT, "benchmarks", "results"), exist_ok=True)
    path = os.path.join(ROOT, "benchmarks", "results", "dam-break-stability-%d-across-%s.txt" % (args.across, commit))
    lines = ["ISPG dam-break stability stress test", "commit %s, machine %s, %d cores" %
             (commit, platform.node(), os.cpu_count()),
             "case tests/verification/dam_break.yaml, %d across a, jitter %g h, seeds 1-%d" %
             (args.across, args.jitter, args.seeds), "",
             "variant seed reached_T stop front_err_min front_err_max settings"]
    print("\n".join(lines))
    reached_by = {name: [] for name, _ in variants}
    with tempfile.TemporaryDirectory() as scratch:
        for name, settings in variants:
            for seed in range(1, args.seeds + 1):
                reached, reason, errors = run_one(args.ispg, os.path.join(scratch, "%s_%d" % (name, seed)),
                                                  args.across, args.jitter, seed, settings)
                reached_by[name].append(reached)
                line = "%s %d %.2f %s %+.3f %+.3f %s" % (name, seed, reached, reason.replace(" ", "_"),
                                                        min(errors, default=0), max(errors, default=0),
                                                        ",".join(settings) or "-")
                print(line, flush=True)
                lines.append(line)
    lines.append("")
    for name, reached in reached_by.items():
        lines.append("%s: %d of %d runs reached T = %.1f" % (name, sum(r >= END_T - 1e-6 for r in reached),
                                                              len(reached), END_T))
    print("\n".join(lines[-len(variants):]))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("written", path)


if __name__ == "__main__":
    main()
