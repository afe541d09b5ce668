#!/usr/bin/python3
"""Tutorial 01: runs the solder cube onto the pad at 60 and 120 degrees (or the angles
given), prints height and width against the spherical cap of the cube's volume and against
the paper's ISPG results, and writes a PNG of each final cross-section over the analytic cap.

    /usr/bin/python3 tutorials/01_solder_cube_to_cap/run_tutorial.py --ispg build/bin/ispg --out build/demo

Height is the top of the free surface above the pad, width the base diameter up to 90
degrees and the largest width above; both are read by the module cap_shape_reference from
the level set C = 1/2 of the particles' colour function (README: how). The contact angle of
the final shape is the one for which tan(theta/2) = h / r_b.

The paper's Tables 1 and 2 label their cases pi/6 and pi/3, but their analytical values are
those of a 1 mm^3 cap at 60 and 120 degrees; the ISPG values below are the paper's results
for those two tables.
"""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "case.yaml")
# The paper's ISPG results (Section 5.1, Tables 1 and 2), by the contact angle they belong to.
PAPER_ISPG = {60.0: {"height": 0.571, "width": 1.930}, 120.0: {"height": 0.957, "width": 1.290}}


def spherical_cap(volume, theta_deg):
    """Height, base radius, width (base diameter up to 90 degrees, else 2R) and radius of the
    cap of this volume at this contact angle: V = (pi/3) R^3 (2 + cos t)(1 - cos t)^2."""
    t = math.radians(theta_deg)
    c = math.cos(t)
    radius = (3 * volume / (math.pi * (2 + c) * (1 - c) ** 2)) ** (1 / 3)
    height = radius * (1 - c)
    base = radius * math.sin(t)
    width = 2 * base if theta_deg <= 90 else 2 * radius
    return {"height": height, "base_radius": base, "width": width, "radius": radius}


def run(ispg, out, angle, extra):
    folder = os.path.join(out, "theta_%g" % angle)
    command = [ispg, "run", CASE, "--output", folder, "--progress", "log",
               "--set", "modules.walls.surfaces.pad.contact_angle=%g" % angle] + extra
    print("running:", " ".join(command), flush=True)
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(out, "theta_%g.log" % angle), "w") as log:
        log.write(result.stdout)
    summary_file = os.path.join(folder, "summary.json")
    if not os.path.exists(summary_file):
        sys.exit("the run at %g degrees wrote no summary (log: %s)\n%s" % (angle, folder + ".log", result.stdout[-2000:]))
    with open(summary_file) as f:
        return folder, json.load(f)


def last_eighth(folder, key):
    """The values of a history.csv column over the last eighth of the run (finite ones: the
    Voronoi volume is NaN before its first measurement), and the column's largest value."""
    with open(os.path.join(folder, "history.csv")) as f:
        rows = [(float(r["time"]), float(r[key])) for r in csv.DictReader(f) if key in r]
    if not rows:
        return [], None
    end = rows[-1][0]
    return [v for t, v in rows if t >= 7 / 8 * end and math.isfinite(v)], max(v for _, v in rows)


def rest_ratio(folder):
    """The kinetic energy averaged over the last eighth of the run against its largest value
    (history.csv): how near the drop is to rest. Its last value alone swings by a factor of
    two or three from step to step."""
    tail, peak = last_eighth(folder, "kinetic_energy")
    return sum(tail) / len(tail) / peak


def voronoi_excess(folder, volume):
    """The space the particles fill (the metric voronoi_volume: their Voronoi cells, cut at the
    pad) averaged over the last eighth of the run, against their volume; None where the run did
    not measure it. Step to step it moves by up to 0.2% as particles enter and leave the free
    surface, where a particle's own volume counts instead of its cell."""
    tail, _ = last_eighth(folder, "voronoi_volume")
    return sum(tail) / len(tail) / volume - 1 if tail else None


def metric(summary, name):
    return summary["metrics"][name]["value"]


def plot(folder, angle, cap, png):
    """Final particles (distance from the drop's axis against height, both halves) over the
    analytic cap's profile."""
    import h5py
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    last = sorted(glob.glob(os.path.join(folder, "particles", "step_*.h5")))[-1]
    with h5py.File(last, "r") as f:
        x = f["fields/position"][:]
        # The particles' spacing from their volume, so that a run at another resolution
        # (--set scene.blocks.solder.spacing=...) gets a slab of its own spacing.
        spacing = float(np.cbrt(np.median(f["fields/volume"][:])))
    centre = x[:, :2].mean(axis=0)
    # The slab through the axis one spacing thick, as a cut would show it.
    slab = np.abs(x[:, 1] - centre[1]) < 0.5 * spacing
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.plot(x[slab, 0] - centre[0], x[slab, 2], "o", ms=4, color="tab:blue", label="particles (slab |y| < h/2)")
    R, t = cap["radius"], math.radians(angle)
    phi = np.linspace(-t, t, 200)
    ax.plot(R * np.sin(phi), R * np.cos(phi) - R * math.cos(t), "k-", lw=1.5, label="spherical cap, %g deg" % angle)
    ax.axhline(0, color="0.4", lw=3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title("1 mm^3 solder on a pad at %g degrees: final cross-section" % angle)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.28), ncol=2, fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ispg", required=True, help="the ispg executable")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--angles", type=float, nargs="+", default=[60.0, 120.0], help="contact angles (degrees)")
    parser.add_argument("--set", action="append", default=[], help="extra key=value overrides for every run")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    extra = [a for kv in args.set for a in ("--set", kv)]

    rows = []
    for angle in args.angles:
        folder, s = run(args.ispg, args.out, angle, extra)
        volume = s["volume"]["initial"]
        cap = spherical_cap(volume, angle)
        h, w, th = metric(s, "cap_height"), metric(s, "cap_width"), metric(s, "cap_contact_angle")
        png = os.path.join(args.out, "cross_section_%g.png" % angle)
        plot(folder, angle, cap, png)
        rows.append((angle, s, cap, h, w, th, png, folder))

    print()
    print("1 mm^3 solder cube (11 per edge) on a free-slip pad; references: the spherical cap of the cube's volume")
    print("%6s | %8s %8s %8s %14s | %8s %8s %8s %14s | %7s | %6s %6s %9s %9s %9s" % (
        "angle", "height", "cap", "error", "paper ISPG", "width", "cap", "error", "paper ISPG", "angle",
        "steps", "wall s", "KE rest", "Voronoi", "level set"))
    for angle, s, cap, h, w, th, png, folder in rows:
        paper = PAPER_ISPG.get(angle)
        ph = "%.3f (%+.2f%%)" % (paper["height"], 100 * (paper["height"] / cap["height"] - 1)) if paper else "-"
        pw = "%.3f (%+.2f%%)" % (paper["width"], 100 * (paper["width"] / cap["width"] - 1)) if paper else "-"
        excess = voronoi_excess(folder, s["volume"]["initial"])
        voronoi = "%+8.3f%%" % (100 * excess) if excess is not None else "%9s" % "-"
        level_set = metric(s, "cap_level_set_volume_error")
        print("%6g | %8.4f %8.4f %+7.2f%% %14s | %8.4f %8.4f %+7.2f%% %14s | %7.2f | %6d %6.0f %9.2e %s %+8.2f%%" % (
            angle, h, cap["height"], 100 * (h / cap["height"] - 1), ph, w, cap["width"], 100 * (w / cap["width"] - 1),
            pw, th, s["steps"], s["wall_seconds"], rest_ratio(folder), voronoi, 100 * level_set))
    print("KE rest: the kinetic energy over the last eighth of the run / its peak; Voronoi: the space the particles")
    print("fill (their Voronoi cells) over the last eighth against their volume (the particles' volumes are")
    print("constant); level set: the volume inside the measured surface against it (on lattice caps this")
    print("measure itself reads -1.8% at 60 degrees and +0.7% at 120)")
    for row in rows:
        print("cross-section:", row[6])


if __name__ == "__main__":
    main()
