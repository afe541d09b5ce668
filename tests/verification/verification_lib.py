"""Shared driver of the verification tests (tests/verification/<name>.py).

Each test runs `ispg run` on its case file at a few resolutions or time steps (--set
overrides), reads the summary.json and history.csv of every run, computes the errors'
observed orders, checks them against the issue's limits, and writes everything to
<out>/summary.json. Only the Python standard library is used.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

MPI_ENV = {
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
    "OMPI_MCA_rmaps_base_oversubscribe": "1",
}


def arguments(description, flags=()):
    """--ispg, --out and --case, and the boolean options `flags` ((name, help) pairs)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--ispg", required=True, help="the ispg executable")
    parser.add_argument("--out", required=True, help="output folder (build/verification/<name>)")
    parser.add_argument("--case", required=True, help="the case file")
    for name, text in flags:
        parser.add_argument(name, action="store_true", help=text)
    return parser.parse_args()


def voronoi_volume_drift(history):
    """The relative change of module incompressible's voronoi_volume (voronoi_volume_metric:
    the sum of the particles' Voronoi cell volumes, their own where a cell is unbounded) from
    the first row that has it to the last: whether the particles keep filling the space they
    started in (the sum of their constant volumes cannot drift). NaN without two rows."""
    values = voronoi_volumes(history)
    return values[-1] / values[0] - 1 if len(values) >= 2 else float("nan")


def voronoi_volumes(history):
    """The rows' voronoi_volume values, where a row has one (NaN before the first pressure step)."""
    return [row["voronoi_volume"] for row in history
            if "voronoi_volume" in row and math.isfinite(row["voronoi_volume"])]


def surface_volume_drift(history):
    """The change of sphere_shape_reference's surface_volume_error from the first row of a
    history to the last: how much the volume inside the drop's level set drifted, relative
    to the particles' volume (whose sum is constant by construction)."""
    return history[-1]["surface_volume_error"] - history[0]["surface_volume_error"]


def run(args, label, overrides):
    """Runs the case with --set overrides into <out>/<label>; returns (summary, history rows)."""
    out = os.path.join(args.out, label)
    cmd = [args.ispg, "run", args.case, "--output", out, "--progress", "log"]
    for key, value in overrides.items():
        cmd += ["--set", "%s=%s" % (key, value)]
    env = dict(os.environ, **MPI_ENV)
    started = time.time()
    done = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.stdout.write(done.stdout[-4000:])
        raise SystemExit("%s: ispg failed (exit %d): %s" % (label, done.returncode, " ".join(cmd)))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "history.csv")) as f:
        history = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    print("%-12s %7d particles %6d steps %8.1f s  (%s)" %
          (label, summary["particles"], summary["steps"], time.time() - started, " ".join(cmd[3:])))
    return summary, history


def metric(summary, name):
    return summary["metrics"][name]["value"]


def observed_orders(sizes, errors):
    """Orders log(e_i / e_{i+1}) / log(s_i / s_{i+1}) between successive runs."""
    orders = []
    for i in range(len(sizes) - 1):
        if errors[i] > 0 and errors[i + 1] > 0:
            orders.append(math.log(errors[i] / errors[i + 1]) / math.log(sizes[i] / sizes[i + 1]))
        else:
            orders.append(float("nan"))
    return orders


def run_record(summary):
    """What the closing notes tabulate for one run."""
    return {
        "particles": summary["particles"],
        "steps": summary["steps"],
        "wall_seconds": summary["wall_seconds"],
        "seconds_per_particle_step": summary["seconds_per_particle_step"],
        "volume_drift": summary["volume"]["relative_drift"],
        "status": summary["status"],
    }


class Checks:
    """Pass/fail criteria; all are evaluated, then reported together."""

    def __init__(self):
        self.results = []

    def at_most(self, name, value, limit):
        self.results.append({"check": name, "value": value, "limit": limit, "kind": "<=",
                             "passed": bool(value <= limit)})

    def at_least(self, name, value, limit):
        self.results.append({"check": name, "value": value, "limit": limit, "kind": ">=",
                             "passed": bool(value >= limit)})

    def passed(self):
        return all(r["passed"] for r in self.results)


def finish(args, name, record, checks):
    record["name"] = name
    record["checks"] = checks.results
    record["passed"] = checks.passed()
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(record, f, indent=1)
    for r in checks.results:
        print("%-4s %-55s %12.4g %s %g" % ("ok" if r["passed"] else "FAIL", r["check"], r["value"], r["kind"],
                                          r["limit"]))
    print("summary: %s" % os.path.join(args.out, "summary.json"))
    if not checks.passed():
        raise SystemExit(1)
