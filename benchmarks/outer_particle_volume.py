#!/usr/bin/env python3
"""The volume inside the outer particles, snapshot by snapshot, of runs that started from a
box lattice (tests/verification/surface_particle_volume.py says what it measures and why):
a diagnostic of where a drop's volume goes (verification.cube_to_sphere checks the Voronoi
volume, at the end).

For each output folder it prints, at every snapshot, the volume inside the surface through
the outer particles' centres over its value at the first snapshot, minus 1, and the grid
quadrilaterals that folded (the measure assumes none). Then two rates, in volumes per unit
time: the flux of the particles' smoothed velocity (the velocity they move with, the shift
aside) through that surface, d/ds V(x + s v) by a central difference, and the volume's own
change since the previous snapshot; the gap between them is what the shift and the other
position corrections move.

  python3 benchmarks/outer_particle_volume.py DIR [DIR ...]
  python3 benchmarks/outer_particle_volume.py --layers 3 DIR [DIR ...]

With --layers L it also prints, at every snapshot, the volume inside each of the first L
nested layers (layer 0 the outer particles, layer 1 the outer particles of the lattice
without them, ...), each over its own start: all are material surfaces, so an
incompressible flow keeps every one. Layers that change in opposite directions mean that
particles moved across them (the shift, or a divergence that alternates from layer to
layer), not that the drop's volume changed by as much. Each layer's line also gives the
velocity's flux through it and the sum of V div v over the particles inside it (the
snapshot's velocity_divergence, the velocity's own shape functions), both in volumes of that
layer per unit time: by Gauss they agree for a smooth flow, and they part where the
particles move in a pattern the discrete divergence does not see.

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
        return f["fields/position"][:][order], f["fields/smoothed_velocity"][:][order], float(f.attrs["time"])


def volume_divergence(path):
    """Per particle (global-id order), its volume times its velocity divergence."""
    with h5py.File(path, "r") as f:
        order = np.argsort(f["fields/global_id"][:])
        return (f["fields/volume"][:] * f["fields/velocity_divergence"][:])[order]


def velocity_flux(x, v, faces, eps=1e-4):
    """d/ds of the volume inside the outer particles moved to x + s v, at s = 0."""
    return (enclosed_volume(x + eps * v, faces) - enclosed_volume(x - eps * v, faces)) / (2 * eps)


def nested_layers(first, count):
    """Per layer l < count: the particle mask of the lattice without its l outer layers and
    the face grids of that lattice."""
    spacing = np.inf
    for axis in range(3):
        values = np.unique(np.round(first[:, axis], 9))
        spacing = min(spacing, np.min(np.diff(values)))
    low, high = first.min(axis=0), first.max(axis=0)
    layers = []
    for layer in range(count):
        inside = np.all((first >= low + (layer - 0.5) * spacing) & (first <= high - (layer - 0.5) * spacing), axis=1)
        if inside.sum() < 8:
            break
        layers.append((inside, face_grids(first[inside])))
    return layers


def main(arguments):
    layer_count = 0
    if arguments[:1] == ["--layers"]:
        layer_count, arguments = int(arguments[1]), arguments[2:]
    folders = arguments
    if not folders:
        raise SystemExit(__doc__)
    for folder in folders:
        files = sorted(glob.glob(os.path.join(folder, "particles", "step_*.h5")))
        if len(files) < 2:
            raise SystemExit("%s: fewer than two particle snapshots" % folder)
        first, _, before = snapshot(files[0])
        faces = face_grids(first)
        start = enclosed_volume(first, faces)
        previous = start
        layers = nested_layers(first, layer_count)
        layer_start = [enclosed_volume(first[inside], grid) for inside, grid in layers]
        print(folder)
        for path in files[1:]:
            x, v, time = snapshot(path)
            volume = enclosed_volume(x, faces)
            print("  t = %8.4f  volume inside the outer particles %+8.3f%%  folds %d  "
                  "velocity flux %+8.4f  change %+8.4f" %
                  (time, 100 * (volume / start - 1), face_grid_folds(x, faces),
                   velocity_flux(x, v, faces) / start, (volume - previous) / (time - before) / start))
            if layers:
                vdiv = volume_divergence(path)
                for l, (inside, grid) in enumerate(layers):
                    within = layers[l + 1][0] if l + 1 < len(layers) else None
                    print("      layer %d %+8.3f%%  velocity flux %+8.4f%s" % (
                        l, 100 * (enclosed_volume(x[inside], grid) / layer_start[l] - 1),
                        velocity_flux(x[inside], v[inside], grid) / layer_start[l],
                        "  sum V div v inside %+8.4f" % (vdiv[within].sum() / layer_start[l])
                        if within is not None else ""))
            previous, before = volume, time


if __name__ == "__main__":
    main(sys.argv[1:])
