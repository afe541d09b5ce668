#!/usr/bin/env python3
"""The time steps of runs against the explicit capillary limit sqrt(rho h^3 / (2 pi gamma)).

Usage: capillary_step_ratio.py [--rho R] [--gamma G] DIR:h [DIR:h ...]
DIR is an `ispg run` output folder (its history.csv has the column dt), h the particle
spacing (a number or a fraction such as 1/11). Prints the steps and the median, smallest and
largest dt over the limit (the first step is the case's starting dt).
"""
import argparse
import csv
import math
import statistics
from fractions import Fraction

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--rho", type=float, default=1.0, help="density (default 1)")
parser.add_argument("--gamma", type=float, default=1.0, help="surface tension (default 1)")
parser.add_argument("runs", nargs="+", help="DIR:h")
args = parser.parse_args()
for item in args.runs:
    folder, spacing = item.rsplit(":", 1)
    h = float(Fraction(spacing))
    with open(folder + "/history.csv") as f:
        dts = [float(r["dt"]) for r in csv.DictReader(f) if r["dt"] not in ("", "nan") and float(r["dt"]) > 0]
    limit = math.sqrt(args.rho * h ** 3 / (2 * math.pi * args.gamma))
    print("%-50s h %.4f steps %4d limit %.5f  dt/limit median %.3f min %.3f max %.3f" %
          (folder, h, len(dts), limit, statistics.median(dts) / limit, min(dts) / limit, max(dts) / limit))
