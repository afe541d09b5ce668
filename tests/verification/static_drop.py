"""verification.static_drop: a drop at rest (no gravity, no walls) against Laplace's law.

Limits (issue 4): the mean pressure within R/2 of the centre against 2 gamma / R within 1%
at 20 particles per diameter; the spurious currents, Ca = mu max|v| / gamma, reported after
several viscous times and decaying (the largest Ca of the last viscous time below that of
the first); the drop does not drift (centroid within 1e-3 R); volume drift <= 0.1%: the
particles' volumes are constant, so their sum cannot drift, and the check is on the volume
inside the drop's colour level set (module sphere_shape_reference), from the first step to
the last.
Two resolutions (10 and 20 per diameter) for the table; the limits apply at 20.
"""
from verification_lib import Checks, arguments, finish, metric, run, run_record, surface_volume_drift

VISCOUS_TIME = 0.25  # rho R^2 / mu of the case

args = arguments(__doc__)
record = {"runs": []}
for n in (10, 20):
    summary, history = run(args, "n%d" % n, {"scene.blocks.drop.spacing": repr(1.0 / n)})
    r = run_record(summary)
    first = [h["capillary_number"] for h in history if 0 < h["time"] <= VISCOUS_TIME]
    end = history[-1]["time"]
    last = [h["capillary_number"] for h in history if h["time"] >= end - VISCOUS_TIME]
    r.update(per_diameter=n,
             laplace_pressure=metric(summary, "laplace_pressure"),
             laplace_reference=metric(summary, "laplace_reference"),
             laplace_error=metric(summary, "laplace_error"),
             capillary_number_end=metric(summary, "capillary_number"),
             capillary_number_max=metric(summary, "capillary_number_max"),
             capillary_number_max_first_viscous_time=max(first),
             capillary_number_max_last_viscous_time=max(last),
             viscous_times=end / VISCOUS_TIME,
             centroid_drift=metric(summary, "centroid_drift"),
             mean_curvature=metric(summary, "mean_curvature"),
             surface_volume_error_start=history[0]["surface_volume_error"],
             surface_volume_drift=surface_volume_drift(history))
    record["runs"].append(r)
    print("n%d: Laplace %.5g against %.5g (%+.3f%%), Ca max %.3g, first viscous time %.3g, last %.3g, end %.3g; "
          "level-set volume against the particles' %+.4f%% at the start, drift %+.4f%%" %
          (n, r["laplace_pressure"], r["laplace_reference"], 100 * r["laplace_error"], r["capillary_number_max"],
           r["capillary_number_max_first_viscous_time"], r["capillary_number_max_last_viscous_time"],
           r["capillary_number_end"], 100 * r["surface_volume_error_start"], 100 * r["surface_volume_drift"]))

checks = Checks()
at20 = record["runs"][1]
# The limits are at 20 per diameter; the coarse run is for the table (there the
# estimator's support, 8 spacings, exceeds the drop's radius).
checks.at_most("Laplace pressure |relative error| at 20 per diameter", abs(at20["laplace_error"]), 0.01)
checks.at_most("Ca last viscous time / Ca first viscous time (20 per diameter)",
               at20["capillary_number_max_last_viscous_time"] / at20["capillary_number_max_first_viscous_time"], 1.0)
checks.at_most("|volume drift| inside the level set (20 per diameter)", abs(at20["surface_volume_drift"]), 1e-3)
for r in record["runs"]:
    tag = "(%d per diameter)" % r["per_diameter"]
    checks.at_least("viscous times simulated " + tag, r["viscous_times"], 2.99)
    checks.at_most("centroid drift / R " + tag, r["centroid_drift"], 1e-3)
finish(args, "static_drop", record, checks)
