"""verification.cap_<angle>: the solder cube of tutorial 01 settles on a pad at a static
contact angle; its final shape against the spherical cap of its volume.

Limits (issue 5), at 11 particles per edge: height and width within 1% of the cap's (the
cap computed here from V = (pi/3) R^3 (2 + cos t)(1 - cos t)^2, h = R (1 - cos t), width the
base diameter 2 R sin t up to 90 degrees, else 2R); the contact angle of the final shape
(tan(theta/2) = h / r_b, module cap_shape_reference) within 2 degrees of the imposed one;
the volume within 0.1%: the particles' volumes are constant, so their sum cannot drift, and
the volume checked is the space they fill, the Voronoi volume (metric voronoi_volume, the
cells cut at the pad), averaged over the last eighth of the run, against the particles'
(the volume inside the cap's level set, cap_level_set_volume_error, is recorded: on lattice
caps that measure itself reads -1.8% to +0.7%, so it cannot judge 0.1%); the drop at rest:
the kinetic energy averaged over the last eighth of the run below 1e-3 of its largest value.
Other resolutions: --per-edge (benchmarks/run_cap_sweep.sh runs 11, 16 and 21).
"""
import math
import sys

from verification_lib import Checks, finish, metric, run, run_record
import argparse


def last_eighth_mean(history, key):
    """The mean of a history.csv column over the last eighth of the run."""
    t_end = history[-1]["time"]
    tail = [row[key] for row in history if row["time"] >= 7 / 8 * t_end]
    return sum(tail) / len(tail)


def spherical_cap(volume, theta_deg):
    t = math.radians(theta_deg)
    c = math.cos(t)
    radius = (3 * volume / (math.pi * (2 + c) * (1 - c) ** 2)) ** (1 / 3)
    return {"height": radius * (1 - c), "width": 2 * radius * math.sin(t) if theta_deg <= 90 else 2 * radius,
            "radius": radius}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ispg", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--case", required=True, help="tutorials/01_solder_cube_to_cap/case.yaml")
    parser.add_argument("--angle", type=float, required=True, help="contact angle, degrees")
    parser.add_argument("--per-edge", type=int, default=11)
    args = parser.parse_args()

    n = args.per_edge
    label = "theta%g_n%d" % (args.angle, n)
    summary, history = run(args, label, {
        "modules.walls.surfaces.pad.contact_angle": args.angle,
        "scene.blocks.solder.spacing": repr(1.0 / n),
        "modules.incompressible.voronoi_volume_metric": "true",
    })
    volume = summary["volume"]["initial"]
    cap = spherical_cap(volume, args.angle)
    height, width = metric(summary, "cap_height"), metric(summary, "cap_width")
    theta = metric(summary, "cap_contact_angle")
    ke = [row["kinetic_energy"] for row in history]
    # At rest: the kinetic energy of the last eighth of the run (the last 1 ms of tutorial
    # 01's 8), averaged. Its last value alone swings by a factor of two or three from step
    # to step there (60 degrees, 11 per edge: 5.3e-4 to 1.30e-3 of the peak over 7-8 ms,
    # mean 9.3e-4), so two builds that differ only in round-off ended at 5.2e-4 and 1.15e-3.
    ke_tail = last_eighth_mean(history, "kinetic_energy")
    # The Voronoi volume over the same eighth, averaged: from step to step it moves by up to
    # 0.2% at 11 per edge as particles enter and leave the free surface, where a particle's own
    # volume counts instead of its cell (60 degrees with volume_setpoint_gain 0.02: 0.9982 to
    # 1.0023 over 5.9-7.9 ms, 450 to 462 surface particles).
    voronoi_mean = last_eighth_mean(history, "voronoi_volume")
    record = run_record(summary)
    record.update(angle=args.angle, per_edge=n, height=height, width=width, contact_angle=theta,
                  cap_height=cap["height"], cap_width=cap["width"],
                  height_error=height / cap["height"] - 1, width_error=width / cap["width"] - 1,
                  level_set_volume_error=metric(summary, "cap_level_set_volume_error"),
                  interior_density=metric(summary, "interior_density"),
                  voronoi_volume_error=metric(summary, "voronoi_volume") / volume - 1,
                  voronoi_volume_error_last_eighth=voronoi_mean / volume - 1,
                  kinetic_energy_end=ke[-1], kinetic_energy_max=max(ke), kinetic_energy_last_eighth=ke_tail,
                  simulated_time=summary["simulated_time"])
    print("theta %g, %d per edge: height %.5f (cap %.5f, %+.2f%%), width %.5f (cap %.5f, %+.2f%%), angle %.2f, "
          "level-set volume %+.2f%%, Voronoi volume %+.3f%% (last eighth %+.3f%%), interior density %.3f, "
          "KE end/max %.2e, KE of the last eighth/max %.2e" % (
              args.angle, n, height, cap["height"], 100 * record["height_error"], width, cap["width"],
              100 * record["width_error"], theta, 100 * record["level_set_volume_error"],
              100 * record["voronoi_volume_error"], 100 * record["voronoi_volume_error_last_eighth"],
              record["interior_density"], ke[-1] / max(ke), ke_tail / max(ke)))
    checks = Checks()
    tag = "(%g degrees, %d per edge)" % (args.angle, n)
    checks.at_most("run completed " + tag, 0 if summary["status"] == "completed" else 1, 0)
    checks.at_most("|height error| " + tag, abs(record["height_error"]), 0.01)
    checks.at_most("|width error| " + tag, abs(record["width_error"]), 0.01)
    checks.at_most("|contact angle - imposed| (degrees) " + tag, abs(theta - args.angle), 2.0)
    # The particles' volumes are constant, so their sum cannot drift: the space they fill is
    # what is checked (the level-set volume and the interior density, relative_density.hpp,
    # are reported only). The Voronoi sum is exact on the starting lattice (a lattice's cells
    # are h^3 to 1e-9: tests/unit/test_voronoi_cell_volumes.cpp); with volume_setpoint_gain the run's density relaxation steers it, so this check
    # shows that the controller holds it, the heights and widths above what that does to the shape.
    checks.at_most("|Voronoi volume over the last eighth - particles' volume| / particles' " + tag,
                   abs(record["voronoi_volume_error_last_eighth"]), 0.001)
    checks.at_most("kinetic energy over the last eighth of the run / largest " + tag, ke_tail / max(ke), 1e-3)
    finish(args, "cap_%g" % args.angle, record, checks)


if __name__ == "__main__":
    sys.exit(main())
