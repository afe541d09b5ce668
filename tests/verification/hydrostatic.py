"""verification.hydrostatic: a fluid column at rest in a box under gravity.

Limits (issue 3): pressure error against rho g (H - z) <= 1% (relative L2) at 20 particles
over the height; max |v| < 1e-3 sqrt(g H); free-surface drift <= 1% of the spacing over
10 sqrt(H/g); particle-volume drift <= 0.1%. Three resolutions for the convergence table.
"""
from verification_lib import Checks, arguments, finish, metric, observed_orders, run, run_record

args = arguments(__doc__)
spacings = [0.1, 0.05, 1.0 / 30]  # 10, 20, 30 cells over H = 1
record = {"runs": []}
for h in spacings:
    summary, _ = run(args, "h%.4g" % h, {"scene.blocks.column.spacing": repr(h)})
    r = run_record(summary)
    r.update(spacing=h, layers_over_height=round(1.0 / h),
             pressure_error_l2=metric(summary, "pressure_error_l2"),
             speed_ratio_max=metric(summary, "speed_ratio_max"),
             surface_drift_max=metric(summary, "surface_drift_max"))
    record["runs"].append(r)
record["pressure_orders"] = observed_orders(spacings, [r["pressure_error_l2"] for r in record["runs"]])

checks = Checks()
at20 = record["runs"][1]
checks.at_most("pressure relative L2 error at 20 layers", at20["pressure_error_l2"], 0.01)
for r in record["runs"]:
    tag = "(%d layers)" % r["layers_over_height"]
    checks.at_most("max |v| / sqrt(gH) " + tag, r["speed_ratio_max"], 1e-3)
    checks.at_most("free-surface drift / spacing " + tag, r["surface_drift_max"], 0.01)
    checks.at_most("particle volume drift " + tag, abs(r["volume_drift"]), 1e-3)
finish(args, "hydrostatic", record, checks)
