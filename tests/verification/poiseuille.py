"""verification.poiseuille: start-up of body-force-driven plane Poiseuille flow.

Two no-slip plates at z = 0 and z = L = 1, periodic in x and y, body force F = 8 along x,
nu = 1, fluid at rest at t = 0; the streamwise velocity at t = 0.2 is compared with the
series solution (module poiseuille_reference, validation.md Sec. 5).

Resolutions: N = 10, 20, 40 gaps across the plates (N + 1 particle layers, the outer ones
on the plates). The velocity prediction is backward Euler in time (Eq. 16), so its time
error is O(dt); the step is scaled with the square of the spacing (dt = 0.4 h^2: the
diffusive scaling), which makes the time error O(h^2) as well and the observed order
that of the whole scheme. The periodic extent is 3 spacings in x and y at every resolution:
the flow does not vary along the plates, and 3 spacings is the narrowest period the halo
takes (it must be at least the halo cutoff, 2.2 h (1 + neighbour skin 0.15) = 2.53 h).

Limits (issue 3, item 3): relative L2 error of the streamwise particle velocity <= 1% at
20 gaps; observed orders between successive resolutions >= 1.5 (2 expected); the Voronoi
volume drift (verification_lib.voronoi_volume_drift) <= 0.1% at every resolution. Reported besides: the error of the smoothed
velocity v^h, the velocity across the flow, and the bulk-velocity error.
"""
from verification_lib import Checks, arguments, finish, metric, observed_orders, run, run_record, voronoi_volume_drift

args = arguments(__doc__)
gaps = [10, 20, 40]
dt_over_h2 = 0.4  # dt = 1e-3 at 20 gaps
record = {"runs": [], "dt_over_h2": dt_over_h2}
for n in gaps:
    h = 1.0 / n
    width = 3 * h
    overrides = {
        "scene.blocks.slab.spacing": h,
        # The lattice reaches h/2 beyond the plates, so the outer layers sit on them.
        "scene.blocks.slab.min": "[0, 0, %r]" % (-0.5 * h),
        "scene.blocks.slab.max": "[%r, %r, %r]" % (width, width, 1 + 0.5 * h),
        "scene.domain.max": "[%r, %r, 2]" % (width, width),
        "time.dt": dt_over_h2 * h * h,
    }
    summary, history = run(args, "n%d" % n, overrides)
    r = run_record(summary)
    r["voronoi_volume_drift"] = voronoi_volume_drift(history)
    bulk = summary["metrics"]["bulk_velocity"]
    r.update(gaps=n, spacing=h, dt=dt_over_h2 * h * h,
             velocity_error_l2=metric(summary, "velocity_error_l2"),
             smoothed_velocity_error_l2=metric(summary, "smoothed_velocity_error_l2"),
             cross_velocity_l2=metric(summary, "cross_velocity_l2"),
             min_wall_distance=metric(summary, "min_wall_distance"),
             bulk_velocity=bulk["value"], bulk_velocity_exact=bulk["reference"])
    record["runs"].append(r)
spacings = [1.0 / n for n in gaps]
record["velocity_orders"] = observed_orders(spacings, [r["velocity_error_l2"] for r in record["runs"]])
record["smoothed_velocity_orders"] = observed_orders(spacings,
                                                     [r["smoothed_velocity_error_l2"] for r in record["runs"]])

checks = Checks()
at20 = record["runs"][gaps.index(20)]
checks.at_most("velocity relative L2 error at 20 gaps", at20["velocity_error_l2"], 0.01)
for i, order in enumerate(record["velocity_orders"]):
    checks.at_least("observed order, %d -> %d gaps" % (gaps[i], gaps[i + 1]), order, 1.5)
for r in record["runs"]:
    checks.at_most("Voronoi volume drift (%d gaps)" % r["gaps"], abs(r["voronoi_volume_drift"]), 1e-3)
    checks.at_least("min distance to a wall / spacing, no crossing (%d gaps)" % r["gaps"], r["min_wall_distance"], -1e-9)
finish(args, "poiseuille", record, checks)
