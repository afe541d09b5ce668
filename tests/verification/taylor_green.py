"""verification.taylor_green: the decaying 2D Taylor-Green vortex in a periodic slab.

U = L = rho = 1, nu = 0.02 (Re = U L / nu = 50), end time 0.05 (a twentieth of the turnover
time L/U), four particle layers in z, periodic in x, y and z, no walls, no gravity. The module
taylor_green_reference sets the exact state at t = 0 and reports the relative L2 errors of
the particle velocities and of the pressure (its free constant removed) against the exact
field at the particles' positions.

Space study: spacings L/16, L/24, L/32 at dt = 0.00125. Time study: dt = 0.01, 0.005, 0.0025
at L/32. Errors are tabulated at t = 0.02 (a step of every run lands there) and at the end
time; a run that stops early (blow-up) is recorded with the time it reached.

Time orders. At L/32 the space error (4.2e-3 in velocity at dt 0.00125) is as large as the
time error, so the ratio of total errors flattens towards 0 as dt shrinks. The time study
therefore takes the order from successive differences, log((e1 - e2) / (e2 - e3)) / log 2,
which cancels the part of the error that does not depend on dt (same particles, same
spacing); the plain ratios are recorded too.

Why the end time is short: the Lagrangian lattice is stretched by exp(k U t) at the
vortex's saddle points, and once the stretch reaches the dilation (1.5) a particle has no
neighbour left along the stretching axis in its MLS support. Measured: every run, at any
spacing and step, loses its moment-matrix conditioning at t = ln(1.5) / (2 pi) = 0.065 and
then blows up (0.07-0.075). The test stays inside that window; particle rearrangement
(remeshing or shifting that corrects stretching) is what longer runs need.

Limits. The scheme is backward Euler with the incremental pressure p* = p^n (paper Eq. 6-9,
q = r = 1): velocity and pressure errors O(dt) in time (Guermond, Minev, Shen 2006), and
the linear MLS basis with the quadratic Laplacian is at least first order in space. The
checks ask for no more than that, with a margin: every run reaches the end time, the
velocity errors fall with observed orders >= 0.8 in space and in time, the pressure errors
with orders >= 0.5, and the Voronoi volume drift (verification_lib.voronoi_volume_drift) is
<= 0.1%. (In the periodic box, which the fluid fills, the Voronoi cells tile the box, so that
check holds by construction as long as every cell stays within two spacings: it guards
against lost or doubled periodic images, not against compression.)
"""
import csv
import math
import os

from verification_lib import Checks, arguments, finish, metric, observed_orders, run, run_record, voronoi_volume_drift

LAYERS_Z = 4          # particle layers across the slab (its period in z is LAYERS_Z spacings)
END_TIME = 0.05
EARLY_TIME = 0.02     # the errors are also taken here
CELLS = [16, 24, 32]  # spacings L/16, L/24, L/32
SPACE_DT = 0.00125
TIME_CELLS = 32
TIME_DTS = [0.01, 0.005, 0.0025]


def overrides(cells, dt):
    h = 1.0 / cells
    top = LAYERS_Z * h
    return {
        "scene.blocks.slab.spacing": repr(h),
        "scene.blocks.slab.max": "[1.0, 1.0, %r]" % top,
        "scene.domain.max": "[1.0, 1.0, %r]" % top,
        "time.dt": repr(dt),
        "time.end_time": repr(END_TIME),
    }


def history_at(history, t):
    """The history row closest to time t."""
    return min(history, key=lambda row: abs(row["time"] - t))


def one_run(args, label, cells, dt):
    """One run; a run that fails (blow-up, degenerate shape functions) is recorded, not fatal."""
    record = {"cells": cells, "spacing": 1.0 / cells, "dt": dt, "particles": cells * cells * LAYERS_Z}
    try:
        summary, history = run(args, label, overrides(cells, dt))
        record.update(run_record(summary))
        record["divergence_rms"] = metric(summary, "divergence_rms")
    except SystemExit as failure:
        print(failure)
        with open(os.path.join(args.out, label, "history.csv")) as f:
            history = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        record.update(status="failed", steps=int(history[-1]["step"]), wall_seconds=float("nan"),
                      seconds_per_particle_step=float("nan"))
    record["voronoi_volume_drift"] = voronoi_volume_drift(history)
    last = history[-1]
    record["time_reached"] = last["time"]
    early = history_at(history, EARLY_TIME)
    for name in ("velocity_error_l2", "pressure_error_l2", "pressure_error_l2_at_solve", "kinetic_energy_ratio"):
        record[name] = last[name]
        record[name + "_early"] = early[name]
    record["time_early"] = early["time"]
    return record


args = arguments(__doc__)
record = {"case": {"U": 1.0, "L": 1.0, "nu": 0.02, "Re": 50.0, "end_time": END_TIME, "early_time": EARLY_TIME,
                   "layers_z": LAYERS_Z}, "space": [], "time": []}
for n in CELLS:
    record["space"].append(one_run(args, "n%d_dt%g" % (n, SPACE_DT), n, SPACE_DT))
for dt in TIME_DTS:
    record["time"].append(one_run(args, "n%d_dt%g" % (TIME_CELLS, dt), TIME_CELLS, dt))

def difference_orders(errors, ratio=2.0):
    """Orders from successive differences of errors at steps dt, dt/ratio, dt/ratio^2."""
    d = [errors[i] - errors[i + 1] for i in range(len(errors) - 1)]
    if len(d) < 2 or d[0] <= 0 or d[1] <= 0:
        return [float("nan")]
    return [math.log(d[0] / d[1]) / math.log(ratio)]


for study, sizes in (("space", [1.0 / n for n in CELLS]), ("time", TIME_DTS)):
    runs = record[study]
    for when in ("", "_early"):
        for field in ("velocity", "pressure"):
            errors = [r["%s_error_l2%s" % (field, when)] for r in runs]
            key = "%s_%s_orders%s" % (study, field, when)
            if study == "time":
                record[key + "_of_total_error"] = observed_orders(sizes, errors)
                record[key] = difference_orders(errors)
            else:
                record[key] = observed_orders(sizes, errors)

checks = Checks()
for r in record["space"] + record["time"]:
    tag = "(L/%d, dt %g)" % (r["cells"], r["dt"])
    checks.at_least("time reached / end time " + tag, r["time_reached"] / END_TIME, 1.0 - 1e-9)
    checks.at_most("Voronoi volume drift " + tag, abs(r["voronoi_volume_drift"]), 1e-3)
for study in ("space", "time"):
    for field, least in (("velocity", 0.8), ("pressure", 0.5)):
        for i, order in enumerate(record["%s_%s_orders" % (study, field)]):
            runs_text = "runs 1-3, from differences" if study == "time" else "runs %d-%d" % (i + 1, i + 2)
            checks.at_least("%s order of the %s error, %s" % (study, field, runs_text),
                            order if order == order else -1.0, least)
finish(args, "taylor_green", record, checks)
