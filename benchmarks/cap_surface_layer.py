"""Where a cap run's free-surface particles sit against the spherical cap of its volume.

For the last snapshot of an output folder of tutorial 01 (or any drop on the plane z = 0),
prints, in bands of polar angle about the cap's centre (on the drop's axis, at height
-R cos theta): the number of free-surface particles, their mean depth under the cap's sphere
in spacings (median), the surface tension's curvature at them (kappa R / 2, 1 on the exact
cap; mean), the Dirichlet pressure over 2 gamma / R (mean), their median nearest-neighbour
distance among themselves in spacings, and how many of them are detached (no other particle
within two spacings). A shape that is not the cap shows as depths that change with the
band; a curvature estimator that does not see it, as kappa R / 2 that does not.

usage: /usr/bin/python3 benchmarks/cap_surface_layer.py OUTPUT_DIR ANGLE [--per-edge 11] [--band 20]
       [--snapshot FILE] (a particle snapshot other than the folder's last)
"""
import argparse
import glob
import math
import os
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "verification"))
from cap import spherical_cap  # noqa: E402

FREE_SURFACE = 1  # framework/particles/particle_set.hpp: kFreeSurface


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output")
    parser.add_argument("angle", type=float, help="the pad's contact angle, degrees")
    parser.add_argument("--per-edge", type=int, default=11, help="particles per edge of the unit cube")
    parser.add_argument("--band", type=float, default=20.0, help="width of the polar-angle bands, degrees")
    parser.add_argument("--surface-tension", type=float, default=4.985e-6)
    parser.add_argument("--snapshot", help="a particle snapshot (particles/step_*.h5) instead of the folder's last")
    args = parser.parse_args()

    snapshots = [args.snapshot] if args.snapshot else sorted(
        glob.glob(os.path.join(args.output, "particles", "step_*.h5")))
    if not snapshots:
        sys.exit("no particles/step_*.h5 in " + args.output)
    fields = h5py.File(snapshots[-1], "r")["fields"]
    x, flags = fields["position"][:], fields["flags"][:]
    kappa, pressure, volume = fields["curvature"][:], fields["pressure"][:], fields["volume"][:]
    h = 1.0 / args.per_edge
    cap = spherical_cap(float(volume.sum()), args.angle)
    radius = cap["radius"]
    centre = np.array([x[:, 0].mean(), x[:, 1].mean(), -radius * math.cos(math.radians(args.angle))])
    surface = (flags & FREE_SURFACE) != 0
    r = np.linalg.norm(x - centre, axis=1)
    polar = np.degrees(np.arccos(np.clip((x[:, 2] - centre[2]) / r, -1.0, 1.0)))
    neighbour, _ = cKDTree(x[surface]).query(x[surface], k=2)
    nearest = np.full(len(x), np.nan)
    nearest[surface] = neighbour[:, 1] / h
    any_neighbour, _ = cKDTree(x).query(x, k=2)
    detached = any_neighbour[:, 1] > 2 * h
    laplace = 2 * args.surface_tension / radius
    print("%s (%s): %d particles, %d on the free surface; cap radius %.4f (%.2f spacings)" % (
        args.output, os.path.basename(snapshots[-1]), len(x), surface.sum(), radius, radius / h))
    print("polar band   count  depth/h  kappa R/2  p/(2 gamma/R)  nearest/h  detached")
    for lo in np.arange(0.0, 180.0, args.band):
        band = surface & (polar >= lo) & (polar < lo + args.band)
        if not band.any():
            continue
        print("%5.0f-%-5.0f  %5d  %7.3f  %9.4f  %13.4f  %9.3f  %8d" % (
            lo, lo + args.band, band.sum(), np.median(radius - r[band]) / h, (kappa[band] * radius / 2).mean(),
            (pressure[band] / laplace).mean(), np.median(nearest[band]), (band & detached).sum()))


if __name__ == "__main__":
    main()
