"""verification.hydrostatic: a fluid column at rest in a box under gravity.

Limits (issue 3): pressure error against rho g (H - z) <= 1% (relative L2) at 20 particles
over the height; max |v| < 1e-3 sqrt(g H); free-surface drift <= 1% of the spacing over
10 sqrt(H/g); the Voronoi volume drift (verification_lib.voronoi_volume_drift) <= 0.1%.
Three resolutions for the convergence table.
"""
from verification_lib import Checks, arguments, finish, metric, observed_orders, run, run_record, voronoi_volume_drift

args = arguments(__doc__)
spacings = [0.1, 0.05, 1.0 / 30]  # 10, 20, 30 cells over H = 1
record = {"runs": []}
for h in spacings:
    summary, history = run(args, "h%.4g" % h, {"scene.blocks.column.spacing": repr(h)})
    r = run_record(summary)
    r["voronoi_volume_drift"] = voronoi_volume_drift(history)
    r.update(spacing=h, layers_over_height=round(1.0 / h),
             pressure_error_l2=metric(summary, "pressure_error_l2"),
             speed_ratio_max=metric(summary, "speed_ratio_max"),
             surface_drift_max=metric(summary, "surface_drift_max"),
             surface_particles=metric(summary, "surface_particles"),
             top_layer_particles=(round(0.5 / h) + 1) * (round(0.2 / h) + 1),
             min_wall_distance=metric(summary, "min_wall_distance"))
    record["runs"].append(r)
record["pressure_orders"] = observed_orders(spacings, [r["pressure_error_l2"] for r in record["runs"]])

checks = Checks()
at20 = record["runs"][1]
checks.at_most("pressure relative L2 error at 20 layers", at20["pressure_error_l2"], 0.01)
for r in record["runs"]:
    tag = "(%d layers)" % r["layers_over_height"]
    checks.at_most("max |v| / sqrt(gH) " + tag, r["speed_ratio_max"], 1e-3)
    checks.at_most("free-surface drift / spacing " + tag, r["surface_drift_max"], 0.01)
    checks.at_most("Voronoi volume drift " + tag, abs(r["voronoi_volume_drift"]), 1e-3)
    # The free-surface particles are exactly the top node layer (corners and edges included).
    checks.at_most("free-surface particles - top layer " + tag,
                   abs(r["surface_particles"] - r["top_layer_particles"]), 0)
    checks.at_least("min distance to a wall / spacing (no crossing) " + tag, r["min_wall_distance"], -1e-9)
finish(args, "hydrostatic", record, checks)
