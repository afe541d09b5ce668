"""verification.strain_box: a liquid cube without surface tension in a linear straining flow
u = diag(1, -0.5, -0.5) x (benchmarks/cube_strain.yaml, to t = 0.4) keeps the volume inside
its outer particles: the flow is divergence-free, and the outer particles are a material
surface (tests/verification/surface_particle_volume.py says how that volume is measured).

The reference is the volume of the box of the outer particles' centres at the start,
((n - 1) h)^3, from the formula; the measure must read it at the first snapshot (to 1e-12),
and the last snapshot within 0.1% of it, with no folded quadrilateral in the outer grid.
Checked with the free-surface particles' continuity rows on ghost nodes
(free_surface_rows: ghost_nodes, physics/incompressible/surface_ghost_nodes.hpp) at 8 and 10
per edge; the paper's Dirichlet rows at 10 per edge are run for the record (they lose about
2.4%, README).
"""
import glob
import os

import h5py
import numpy as np

from surface_particle_volume import enclosed_volume, face_grid_folds, face_grids
from verification_lib import Checks, arguments, finish, run, run_record

EDGE = 1.0
LIMIT = 1e-3


def positions(path):
    with h5py.File(path, "r") as f:
        order = np.argsort(f["fields/global_id"][:])
        return f["fields/position"][:][order], float(f.attrs["time"])


def drift(out, n):
    """The first snapshot's volume against the formula, the last one's drift, its time and
    the outer grid's folds."""
    files = sorted(glob.glob(os.path.join(out, "particles", "step_*.h5")))
    first, _ = positions(files[0])
    last, time = positions(files[-1])
    faces = face_grids(first)
    reference = ((n - 1) * EDGE / n) ** 3
    return (enclosed_volume(first, faces) / reference - 1, enclosed_volume(last, faces) / reference - 1, time,
            face_grid_folds(last, faces))


args = arguments(__doc__)
record = {"runs": []}
checks = Checks()
for rows, n, checked in (("ghost_nodes", 8, True), ("ghost_nodes", 10, True), ("dirichlet", 10, False)):
    label = "%s_n%d" % (rows, n)
    summary, _ = run(args, label, {"scene.blocks.cube.spacing": repr(EDGE / n),
                                   "modules.incompressible.free_surface_rows": rows})
    start, end, time, folds = drift(os.path.join(args.out, label), n)
    entry = run_record(summary)
    entry.update({"label": label, "rows": rows, "per_edge": n, "start_error": start, "outer_particle_volume_drift": end,
                  "time": time, "folds": folds})
    record["runs"].append(entry)
    print("%-16s start %+.2e  drift at t = %.3f: %+.4f%%  folds %d" % (label, start, time, 100 * end, folds))
    if checked:
        checks.at_most("%s: measure at the start against ((n-1) h)^3" % label, abs(start), 1e-12)
        checks.at_most("%s: |volume drift| at t = 0.4" % label, abs(end), LIMIT)
        checks.at_most("%s: folded quadrilaterals" % label, folds, 0)
        checks.at_least("%s: time reached" % label, time, 0.4 - 1e-9)
finish(args, "strain_box", record, checks)
