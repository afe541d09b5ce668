"""How noisy the first layer of a drop on the plane z = 0 is against the layers above it.

For each particle snapshot or checkpoint given (particles/step_<n>.h5, checkpoints/
checkpoint_<n>.h5 of tutorial 01 or any drop on a pad), over the particles within 0.8 of the
first layer's largest distance from the drop's axis (away from the contact line): the
standard deviation of the pressure in the first layer (z below one spacing) and in the two
layers above it (one to three spacings), the 99th percentile of the speed in each, and the
largest speed of all. A wall layer whose pressure rows have a near-null checkerboard
(physics/incompressible/pressure_poisson.hpp) shows as a first layer noisier than the
layers above, and as its particles moving faster.

usage: /usr/bin/python3 benchmarks/wall_layer_noise.py --spacing H FILE [FILE ...]
"""
import argparse
import os

import h5py
import numpy as np


def layer_noise(path, spacing):
    with h5py.File(path, "r") as f:
        g = f["fields"] if "fields" in f else f
        x = g["position"][:]
        p = g["pressure"][:]
        speed = np.linalg.norm(g["velocity"][:], axis=1)
    r = np.hypot(x[:, 0], x[:, 1])
    z = x[:, 2]
    first = z < spacing
    inner = r < 0.8 * r[first].max()
    wall = first & inner
    above = (z >= spacing) & (z < 3 * spacing) & inner
    return {"wall_pressure_std": p[wall].std(), "above_pressure_std": p[above].std(),
            "wall_speed_p99": np.percentile(speed[wall], 99), "above_speed_p99": np.percentile(speed[above], 99),
            "max_speed": speed.max()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--spacing", type=float, required=True, help="the lattice spacing (1/11 at 11 per edge)")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    print("%-24s %14s %14s %10s %10s %10s" % ("file", "p std wall", "p std above", "v99 wall", "v99 above", "v max"))
    for path in args.files:
        n = layer_noise(path, args.spacing)
        print("%-24s %14.3e %14.3e %10.3f %10.3f %10.3f" % (
            os.path.basename(path), n["wall_pressure_std"], n["above_pressure_std"], n["wall_speed_p99"],
            n["above_speed_p99"], n["max_speed"]))


if __name__ == "__main__":
    main()
