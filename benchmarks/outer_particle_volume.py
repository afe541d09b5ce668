#!/usr/bin/env python3
"""The volume inside the outer particles, snapshot by snapshot, of runs that started from a
box lattice (tests/verification/surface_particle_volume.py says what it measures and why):
a diagnostic of where a drop's volume goes, which the pending
verification.cube_to_sphere_volume checks only at the end.

For each output folder it prints, at every snapshot, the volume inside the surface through
the outer particles' centres over its value at the first snapshot, minus 1, and the grid
quadrilaterals that folded (the measure assumes none).

  python3 benchmarks/outer_particle_volume.py DIR [DIR ...]

The straining flow of the README's cube section (a box without surface tension,
benchmarks/cube_strain.yaml; 10 s a run):

  ispg run benchmarks/cube_strain.yaml --output DIR [--set modules.incompressible.shift_projection=false ...]
  python3 benchmarks/outer_particle_volume.py DIR
"""
import glob
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "verification"))
from surface_particle_volume import enclosed_volume, face_grid_folds, face_grids  # noqa: E402


def snapshot(path):
    with h5py.File(path, "r") as f:
        order = np.argsort(f["fields/global_id"][:])
        return f["fields/position"][:][order], float(f.attrs["time"])


def main(folders):
    if not folders:
        raise SystemExit(__doc__)
    for folder in folders:
        files = sorted(glob.glob(os.path.join(folder, "particles", "step_*.h5")))
        if len(files) < 2:
            raise SystemExit("%s: fewer than two particle snapshots" % folder)
        first, _ = snapshot(files[0])
        faces = face_grids(first)
        start = enclosed_volume(first, faces)
        print(folder)
        for path in files[1:]:
            x, time = snapshot(path)
            print("  t = %8.4f  volume inside the outer particles %+8.3f%%  folds %d" %
                  (time, 100 * (enclosed_volume(x, faces) / start - 1), face_grid_folds(x, faces)))


if __name__ == "__main__":
    main(sys.argv[1:])
