#!/usr/bin/env python3
"""Run time of two ispg builds on the same case, as ratios (the machine is noisy).

Runs the case for --steps steps with each binary in turn, --repeats times, alternating so
that both see the same load, and reports per binary the median wall seconds of the run and
of each module (summary.json), and their ratios (second / first). Whether the two runs
computed the same thing is reported too: the largest relative difference between their
history.csv columns at the last step. Results go to
benchmarks/results/compare-<case>-<commit>.txt.

  python3 benchmarks/compare_binaries.py --case tutorials/01_solder_cube_to_cap/case.yaml \\
      --before old/ispg --after build/bin/ispg --steps 100
"""
import argparse
import csv
import json
import os
import platform
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(binary, case, steps, out, settings):
    cmd = [binary, "run", case, "--output", out, "--progress", "none", "--set", "time.max_steps=%d" % steps]
    for kv in settings:
        cmd += ["--set", kv]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "history.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    seconds = {"run": summary["wall_seconds"]}
    seconds.update({m["name"]: m["seconds"] for m in summary["modules"]})
    return seconds, {k: float(v) for k, v in last.items()}, summary.get("git_commit", "?")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", required=True)
    parser.add_argument("--before", required=True, help="the reference binary")
    parser.add_argument("--after", required=True, help="the binary measured against it")
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--set", action="append", default=[], help="key=value for both runs")
    parser.add_argument("--before-commit", help="the commit the reference binary was built from, when the "
                        "commit it reports is not it (a build not reconfigured since)")
    parser.add_argument("--after-commit", help="the same for the measured binary")
    args = parser.parse_args()
    times = {"before": [], "after": []}
    last = {}
    commits = {}
    with tempfile.TemporaryDirectory() as scratch:
        for repeat in range(args.repeats):
            for label, binary in (("before", args.before), ("after", args.after)):
                seconds, last[label], commits[label] = run(binary, args.case, args.steps,
                                                           os.path.join(scratch, "%s%d" % (label, repeat)), args.set)
                times[label].append(seconds)
    if args.before_commit:
        commits["before"] = args.before_commit
    if args.after_commit:
        commits["after"] = args.after_commit
    keys = list(times["before"][0].keys())
    median = {label: {k: statistics.median(t[k] for t in times[label]) for k in keys} for label in times}
    differences = sorted((abs(last["after"][k] - v) / abs(v), k) for k, v in last["before"].items()
                         if k in last["after"] and v != 0)
    lines = ["ISPG: run time of two builds on one case (median of %d alternating runs)" % args.repeats,
             "case %s, %d steps%s" % (os.path.relpath(os.path.abspath(args.case), ROOT), args.steps,
                                      (", " + " ".join(args.set)) if args.set else ""),
             "machine %s, %d cores" % (platform.node(), os.cpu_count()),
             "before: %s (commit %s)" % (args.before, commits["before"]),
             "after:  %s (commit %s)" % (args.after, commits["after"]), "",
             "%-22s %10s %10s %8s" % ("seconds", "before", "after", "ratio")]
    for k in keys:
        b, a = median["before"][k], median["after"][k]
        lines.append("%-22s %10.2f %10.2f %8s" % (k, b, a, "%.3f" % (a / b) if b > 0 else "-"))
    lines += ["", "largest relative differences of the last history row: " +
              ", ".join("%s %.1e" % (k, d) for d, k in differences[::-1][:4])]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    name = os.path.splitext(os.path.basename(args.case))[0]
    if name == "case":
        name = os.path.basename(os.path.dirname(os.path.abspath(args.case)))
    path = os.path.join(ROOT, "benchmarks", "results", "compare-%s-%s.txt" % (name, commits["after"]))
    with open(path, "w") as f:
        f.write(text)
    print("written", path)


if __name__ == "__main__":
    main()
