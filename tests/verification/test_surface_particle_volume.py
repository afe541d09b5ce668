"""unit.surface_particle_volume: the volume inside a box lattice's outer particles
(surface_particle_volume.py) against exact values.

- The not-a-knot spline reproduces cubic polynomials, values and slopes.
- The box of the outer centres of a 5 x 6 x 7 lattice with unequal spacings: the product
  of its edges, exactly (and the faces' orientation: a reversed face would cancel).
- Scaling the positions by s multiplies the volume by s^3 (what the measure must see of
  an expansion).
- The exact flow of a harmonic potential keeps every volume. Carried towards a ball (the
  outer layer's radii spread from 56% to 10-13% of their mean), the lattices of 8, 10, 11 and
  12 per edge must still read (1 - 1/n)^3, within 2e-4.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from surface_particle_volume import (enclosed_volume, face_grid_folds, face_grids,  # noqa: E402
                                     harmonic_flow, spline_matrices)

failures = []


def check(label, value, limit):
    ok = abs(value) <= limit
    print("%-70s %.3e (limit %.0e) %s" % (label, abs(value), limit, "ok" if ok else "FAILED"))
    if not ok:
        failures.append(label)


def box_lattice(counts, spacing):
    axes = [(np.arange(n) + 0.5) * s for n, s in zip(counts, spacing)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)


rng = np.random.default_rng(7)
points = rng.uniform(0, 6, 40)
value, slope = spline_matrices(7, points)
c = rng.normal(size=4)
nodes = np.arange(7.0)
cubic = lambda t: c[0] + c[1] * t + c[2] * t ** 2 + c[3] * t ** 3
check("spline through a cubic: value", np.abs(value @ cubic(nodes) - cubic(points)).max(), 1e-12)
check("spline through a cubic: slope",
      np.abs(slope @ cubic(nodes) - (c[1] + 2 * c[2] * points + 3 * c[3] * points ** 2)).max(), 1e-12)

counts, spacing = (5, 6, 7), (0.1, 0.2, 0.3)
box = box_lattice(counts, spacing)
box = box[rng.permutation(len(box))]  # any particle order
faces = face_grids(box)
exact = np.prod([(n - 1) * s for n, s in zip(counts, spacing)])
check("box of the outer centres, 5 x 6 x 7, relative", enclosed_volume(box, faces) / exact - 1, 1e-12)
check("the same box scaled by 1.01: volume / 1.01^3 - 1",
      enclosed_volume(1.01 * box, faces) / (1.01 ** 3 * exact) - 1, 1e-12)

for n in (8, 10, 11, 12):
    cube = box_lattice((n, n, n), (1.0 / n,) * 3) - 0.5
    faces = face_grids(cube)
    carried = harmonic_flow(cube, 0.2)
    outer = np.unique(np.concatenate([f.ravel() for f in faces]))
    radii = np.linalg.norm(carried[outer], axis=1)
    start = np.linalg.norm(cube[outer], axis=1)
    print("n = %d: outer radii spread %.2f -> %.2f of their mean, folded quadrilaterals %d" %
          (n, np.ptp(start) / start.mean(), np.ptp(radii) / radii.mean(), face_grid_folds(carried, faces)))
    if not np.ptp(radii) / radii.mean() < 0.15:
        failures.append("the flow rounds the cube (n = %d)" % n)
    check("harmonic flow, %d per edge: volume / (1 - 1/n)^3 - 1" % n,
          enclosed_volume(carried, faces) / (1 - 1.0 / n) ** 3 - 1, 2e-4)

if failures:
    raise SystemExit("FAILED: " + "; ".join(failures))
print("all passed")
