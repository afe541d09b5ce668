"""verification.dam_break: Martin and Moyce's (1952) collapsing water column, n^2 = 2.

Limits (issue 3): the surge front Z = x/a within 5% of their table for T = t sqrt(2g/a) <= 3;
the residual column height H = eta/(n^2 a) within 5% of their table for tau = t sqrt(g/a)
<= 2; the Voronoi volume drift (verification_lib.voronoi_volume_drift) <= 0.1%. Three resolutions (10, 16, 20 particles across a).
The module dam_break_reference measures Z and H every step (history.csv; its header says
how); this driver interpolates that history linearly at the tables' times.
"""
import contextlib
import io
import os
import re
import sys
import time

from verification_lib import Checks, arguments, finish, run, run_record, voronoi_volume_drift
from dam_break_common import FRONT_TABLE, HEIGHT_TABLE, MAX_DT_PER_SPACING, compare, read_history, resolution_overrides

FRONT_T_MAX = 3.0
HEIGHT_TAU_MAX = 2.0
LIMIT = 0.05
END_T = 3.1 - 1e-9  # the case's end_time is T = 3.1


def run_case(args, n):
    """One resolution. A run the solver stops (an ispg::Error, e.g. a singular MLS moment
    matrix) is kept: its history up to the failure is compared and the error recorded."""
    h = 1.0 / n
    label = "n%d" % n
    overrides = resolution_overrides(n)
    log = io.StringIO()
    started = time.time()
    try:
        with contextlib.redirect_stdout(log):
            summary, history = run(args, label, overrides)
        sys.stdout.write(log.getvalue())
        r = run_record(summary)
        r["error"] = ""
    except SystemExit as failure:
        history = read_history(os.path.join(args.out, label, "history.csv"))
        errors = [line for line in log.getvalue().splitlines() if "error" in line]
        steps = int(history[-1]["step"])
        counts = re.findall(r"(\d+) particles on", log.getvalue())
        particles = int(counts[-1]) if counts else 0
        wall = time.time() - started
        r = {"particles": particles, "steps": steps, "wall_seconds": wall,
             "seconds_per_particle_step": wall / max(1, particles * steps),
             "voronoi_volume_drift": voronoi_volume_drift(history),
             "status": "failed", "error": errors[-1] if errors else str(failure)}
        print("%-12s FAILED at t = %g (T = %g): %s" % (label, history[-1]["time"], history[-1]["time_front"],
                                                      r["error"]))
    front = compare(history, "time_front", "front_position", FRONT_TABLE, FRONT_T_MAX)
    height = compare(history, "time_column", "column_height", HEIGHT_TABLE, HEIGHT_TAU_MAX)
    r.update(particles_across=n, spacing=h, max_dt=MAX_DT_PER_SPACING * h,
             front=front, height=height,
             front_points=len(front), height_points=len(height),
             front_max_relative_error=max([abs(e["relative_error"]) for e in front], default=0.0),
             height_max_relative_error=max([abs(e["relative_error"]) for e in height], default=0.0),
             front_detached_max=max(row["front_detached"] for row in history),
             end_time_front=history[-1]["time_front"])
    print("  T      Z_sim   Z_ref   rel.err   |  tau    H_sim   H_ref   rel.err")
    for i in range(max(len(front), len(height))):
        f = ("%5.2f  %6.3f  %6.2f  %+7.3f" % (front[i]["time"], front[i]["simulated"], front[i]["reference"],
                                             front[i]["relative_error"])) if i < len(front) else " " * 29
        g = ("%5.2f  %6.3f  %6.2f  %+7.3f" % (height[i]["time"], height[i]["simulated"], height[i]["reference"],
                                             height[i]["relative_error"])) if i < len(height) else ""
        print("  " + f + "   |  " + g)
    return r


args = arguments(__doc__)
resolutions = [10, 16, 20]  # particles across a
record = {"runs": [], "units": "a = g = rho = 1", "limit_relative_error": LIMIT,
          "front_table_points": sum(1 for t, _ in FRONT_TABLE if t <= FRONT_T_MAX),
          "height_table_points": sum(1 for t, _ in HEIGHT_TABLE if t <= HEIGHT_TAU_MAX)}
for n in resolutions:
    record["runs"].append(run_case(args, n))

checks = Checks()
for r in record["runs"]:
    tag = "(%d across a)" % r["particles_across"]
    checks.at_least("run reached T = t sqrt(2g/a) " + tag, r["end_time_front"], END_T)
    checks.at_least("front table points compared, T <= 3 " + tag, r["front_points"], record["front_table_points"])
    checks.at_least("height table points compared, tau <= 2 " + tag, r["height_points"],
                    record["height_table_points"])
    # The errors over the points a failed run did reach (the coverage checks above fail it).
    if r["front_points"]:
        checks.at_most("front Z rel. error, T <= 3 " + tag, r["front_max_relative_error"], LIMIT)
    if r["height_points"]:
        checks.at_most("column H rel. error, tau <= 2 " + tag, r["height_max_relative_error"], LIMIT)
    checks.at_most("Voronoi volume drift " + tag, abs(r["voronoi_volume_drift"]), 1e-3)
finish(args, "dam_break", record, checks)
