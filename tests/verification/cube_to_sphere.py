"""verification.cube_to_sphere: a liquid cube (no walls, no gravity) relaxes to a sphere.

Limits (issue 4): at the end, the spread of the surface radius about the centroid,
(max - min) / R with R the radius of a sphere of the drop's volume, at most 2%; the volume
drift at most 0.1%. The surface is the level set of the particles' colour (module
sphere_shape_reference, whose header says how and why); the test also records that spread
for a lattice ball of the same volume and spacing (the measure's floor on a cut lattice),
the kinetic energy at the end and the Laplace pressure of the sphere.
Four resolutions, 8, 10, 11 and 12 particles per edge (512 to 1728 particles; 11 is the
paper's solder cube); the spread limit applies from 10 up, the coarse run is for the table
(there the lattice ball itself reads 6%).

The volume. The particles' volumes are constant, so their sum cannot drift; what can is
the space they fill. The check, at every resolution, is the project's volume measure of the
other flows (hydrostatic, dam break, Taylor-Green, Poiseuille:
verification_lib.voronoi_volume_drift): the sum of the particles' Voronoi cells, the own
volume of every free-surface particle and of a particle whose cell is unbounded, at the
last step against the cube's volume edge^3. Exact at the start (the interior cells of the
lattice are its cells); it reads how the interior packs, not where a surface particle sits
in its cell. Also recorded:
its largest excursion during the run, and its reading on a body of exactly the particles'
volume arranged as a relaxed cube's particles are (the lattice carried by the exact flow of
a harmonic potential, through an ispg run of one step on the body written as a snapshot):
the measure's own error on a deformed, volume-keeping arrangement.

Recorded, not checked: the volume inside the surface through the outer particles' centres
(surface_particle_volume.py), a material surface of the continuum (exact on the harmonic
body). It ends 2.5-4% short because it reads where the outer particles sit in their cells:
as the cube's surface shrinks by 19% to the sphere's, a continuum's outer layer of
particle centres thickens to 0.62 spacings below the surface, while the discrete outer
layer keeps its particles (485 of 488 still on the surface at t = 3, 10 per edge) and ends
0.67 spacings below the radius of the particles' volume, 0.05 spacings deeper, which is
-2.6% of this measure; the layer below sits 0.05 spacings shallower than a continuum's
(benchmarks/results/cube-volume-measures-1c006ef.txt). Also the volume inside the colour's
level set against the particles' volume, on the run (at the end), on the lattice ball, and
on the harmonic body: the level set's own O(h) offset, which is why it cannot check 0.1%.
"""
import glob
import math
import os

import h5py
import numpy as np

from surface_particle_volume import enclosed_volume, face_grid_folds, face_grids, harmonic_flow
from verification_lib import Checks, arguments, finish, metric, run, run_record, voronoi_volumes

EDGE = 1.0
HARMONIC_FLOW_DURATION = 0.2  # the flow's time that rounds the unit cube most (outer radii spread 11%)


def snapshot(path):
    """Positions of a particle snapshot in global-id order, and its time."""
    with h5py.File(path, "r") as f:
        order = np.argsort(f["fields/global_id"][:])
        return f["fields/position"][:][order], float(f.attrs["time"])


def surface_particle_drift(out):
    """Volume inside the outer particles at the last snapshot over the first, minus 1, the
    last snapshot's time, and the folded quadrilaterals of the outer grid then."""
    files = sorted(glob.glob(os.path.join(out, "particles", "step_*.h5")))
    first, _ = snapshot(files[0])
    last, time = snapshot(files[-1])
    faces = face_grids(first)
    return enclosed_volume(last, faces) / enclosed_volume(first, faces) - 1, time, face_grid_folds(last, faces)


def harmonic_body(path, n):
    """Writes the cube lattice of n per edge carried by the harmonic flow (volume kept
    exactly) as a particle snapshot."""
    h = EDGE / n
    axis = (np.arange(n) + 0.5) * h - 0.5 * EDGE
    cube = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with h5py.File(path, "w") as f:
        f["fields/position"] = harmonic_flow(cube, HARMONIC_FLOW_DURATION)
        f["fields/volume"] = np.full(len(cube), h ** 3)


args = arguments(__doc__)
record = {"runs": []}
checks = Checks()
for n in (8, 10, 11, 12):
    h = EDGE / n
    summary, history = run(args, "n%d" % n, {"scene.blocks.cube.spacing": repr(h),
                                             "modules.incompressible.voronoi_volume_metric": "true"})
    r = run_record(summary)
    # The same measure on the lattice ball of the cube's volume (one step, at rest).
    radius = (3 * EDGE ** 3 / (4 * math.pi)) ** (1.0 / 3.0)
    ball, _ = run(args, "ball_n%d" % n, {
        "scene.blocks.cube.spacing": repr(h),
        "scene.blocks.cube.shape": "sphere", "scene.blocks.cube.center": "[0,0,0]",
        "scene.blocks.cube.radius": repr(radius), "time.end_time": repr(1e-9)})
    body = os.path.join(args.out, "harmonic_n%d" % n, "body.h5")
    harmonic_body(body, n)
    # Its outer layer is crowded (the flow does not rearrange it): the one step's MLS fits
    # there have reciprocal conditions down to 0.009, below the case's bound.
    harmonic, _ = run(args, "harmonic_n%d" % n, {
        "scene.blocks.cube.shape": "file", "scene.blocks.cube.file": body, "time.end_time": repr(1e-9),
        "discretization.min_reciprocal_condition": "1e-6", "modules.incompressible.voronoi_volume_metric": "true"})
    drift, drift_time, folds = surface_particle_drift(os.path.join(args.out, "n%d" % n))
    filled = voronoi_volumes(history)
    r.update(per_edge=n,
             voronoi_volume_drift=filled[-1] / EDGE ** 3 - 1,
             voronoi_volume_largest_excursion=max(abs(v / EDGE ** 3 - 1) for v in filled),
             harmonic_body_voronoi_volume_error=metric(harmonic, "voronoi_volume") / EDGE ** 3 - 1,
             surface_particle_volume_drift=drift, surface_particle_volume_time=drift_time,
             surface_particle_grid_folds=folds,
             harmonic_body_surface_volume_error=metric(harmonic, "surface_volume_error"),
             surface_radius_spread=metric(summary, "surface_radius_spread"),
             surface_radius_mean=metric(summary, "surface_radius_mean"),
             initial_surface_radius_spread=history[0]["surface_radius_spread"],
             lattice_ball_surface_radius_spread=metric(ball, "surface_radius_spread"),
             kinetic_energy_end=history[-1]["kinetic_energy"],
             max_speed_end=history[-1]["max_speed"],
             laplace_error=metric(summary, "laplace_error"),
             surface_volume_error=metric(summary, "surface_volume_error"),
             lattice_ball_surface_volume_error=metric(ball, "surface_volume_error"),
             end_time=history[-1]["time"])
    record["runs"].append(r)
    print("n%d: radius spread %.4f (start %.4f, lattice ball %.4f), mean radius / R %.4f, Laplace %+.3f%%, "
          "kinetic energy at the end %.3g; Voronoi volume drift %+.3f%% (largest %.3f%%, harmonic body %+.4f%%); "
          "volume inside the outer particles %+.3f%% (t = %.2f, %d folds); "
          "level-set volume against the particles' %+.3f%% (lattice ball %+.3f%%, exact-volume harmonic body %+.3f%%)" %
          (n, r["surface_radius_spread"], r["initial_surface_radius_spread"], r["lattice_ball_surface_radius_spread"],
           r["surface_radius_mean"], 100 * r["laplace_error"], r["kinetic_energy_end"],
           100 * r["voronoi_volume_drift"], 100 * r["voronoi_volume_largest_excursion"],
           100 * r["harmonic_body_voronoi_volume_error"],
           100 * r["surface_particle_volume_drift"], r["surface_particle_volume_time"], r["surface_particle_grid_folds"],
           100 * r["surface_volume_error"], 100 * r["lattice_ball_surface_volume_error"],
           100 * r["harmonic_body_surface_volume_error"]))
    tag = "(%d per edge)" % n
    checks.at_least("simulated time " + tag, r["end_time"], 3.0 - 1e-9)
    checks.at_most("|Voronoi volume drift| " + tag, abs(r["voronoi_volume_drift"]), 1e-3)
    if n >= 10:
        checks.at_most("surface radius spread / R at the end " + tag, r["surface_radius_spread"], 0.02)
finish(args, "cube_to_sphere", record, checks)
