"""verification.oscillating_drop: a free drop in its l = 2 mode against Rayleigh and Lamb.

Limits (issue 4), at 20 particles per diameter: the period within 3% of Rayleigh's
2 pi / omega, omega^2 = 8 gamma / (rho R^3); the amplitude's decay time within 10% of Lamb's
R^2 / (5 nu); volume drift <= 0.1%, of the volume inside the drop's colour level set (module
sphere_shape_reference; the particles' volumes are constant, so their sum cannot drift). 14 per diameter is run for the table (at 10
the case's colour support of 10 spacings spans the whole drop, and its relaxation burst).

The drop starts relaxed: the round lattice drop first settles under surface tension (a run
at a high viscosity, RELAXATION), and the case starts from its last snapshot, stretched by
the case's block `stretch` (a `shape: file` block). From the raw lattice the staircase
surface's own relaxation runs through the first periods (the case file says what it changed).

The amplitude a(t) is the module oscillating_drop_reference's drop_deformation (from the
quadrupole moment of all particles, every step). Its extrema are located by a parabola
through the three samples around each; the half period is the slope of a least-squares
line through their times. The decay time that is checked comes from every sample: a
least-squares line through the logarithm of the mode's energy (a - a_eq)^2 + (da/dt / omega)^2
(slope -2 / tau). A second estimate, from a line through the logarithm of the half
peak-to-peak swings |a_k - a_k+1| / 2 against their midpoint times, is reported next to it. (On three periods the swings' estimate moved by 7% of Lamb's value
when the run was one turn longer; the amplitude is not a clean exponential.)

The exact linear mode of a viscous drop in vacuum (Lamb's result is its small-viscosity
limit) is computed here too and reported next to Lamb's, from the characteristic equation
of the 3x3 system in `exact_linear_mode`.
"""
import cmath
import csv
import glob
import math
import os

from verification_lib import Checks, arguments, finish, metric, run, run_record, surface_volume_drift

SURFACE_TENSION = 1.0
DENSITY = 1.0
VISCOSITY = 0.0070710678118654752  # the case file's
# The relaxation run: the lattice sphere (no stretch) under surface tension at mu = 0.1 (a
# viscous time R^2 / nu of 2.5) to t = 2, when its kinetic energy is about 1e-5 of the
# mode's at its first peak.
RELAXATION = {"scene.blocks.drop.stretch": "[1,1,1]", "material.viscosity": "0.1", "time.end_time": "2.0",
              "output.interval": "2.0"}


def extrema(times, values, min_separation):
    """(t, a) of the local extrema of a sampled signal, t = 0 included (the drop starts at
    rest), refined by a parabola through the three samples around each."""
    found = [(times[0], values[0])]
    for i in range(1, len(values) - 1):
        a0, a1, a2 = values[i - 1], values[i], values[i + 1]
        if not ((a1 > a0 and a1 >= a2) or (a1 < a0 and a1 <= a2)):
            continue
        t0, t1, t2 = times[i - 1], times[i], times[i + 1]
        # Parabola through the three points (unequal steps allowed).
        d1 = (a1 - a0) / (t1 - t0)
        d2 = (a2 - a1) / (t2 - t1)
        curvature = (d2 - d1) / (t2 - t0)  # half the second derivative
        if curvature == 0:
            continue
        tm = 0.5 * (t0 + t1) - d1 / (2 * curvature)
        am = a0 + d1 * (tm - t0) + curvature * (tm - t0) * (tm - t1)
        if tm - found[-1][0] < min_separation:
            continue  # a wiggle, not a turn of the oscillation
        found.append((tm, am))
    return found


def line_fit(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return slope, my - slope * mx


def spherical_bessel_j2(q):
    """j2(q), j2'(q), j2''(q) for complex q: j2' = j1 - 3 j2 / q, and j2'' from Bessel's
    equation q^2 j'' + 2 q j' + (q^2 - 6) j = 0."""
    j1 = cmath.sin(q) / q ** 2 - cmath.cos(q) / q
    j2 = (3 / q ** 3 - 1 / q) * cmath.sin(q) - 3 * cmath.cos(q) / q ** 2
    d1 = j1 - 3 * j2 / q
    d2 = -2 * d1 / q - (1 - 6 / q ** 2) * j2
    return j2, d1, d2


def exact_linear_mode(oh):
    """Complex rate s (a ~ exp(s t)) of the l = 2 mode of a viscous drop in vacuum, in units
    R = rho = gamma = 1, where nu = oh (the Ohnesorge number). Fields (l = 2, P = P2(cos theta)):
    potential part grad(A r^2 P) with pressure p = -s A r^2 P; rotational part
    curl curl(x B j2(k r) P), k^2 = -s / nu, which needs no pressure. With psi = B j2(k r):
      u_r = (2 A r + 6 psi / r) P,  u_theta = (A r + (r psi)' / r) dP/dtheta.
    At r = 1 (j = j2(k), j' and j'' its derivatives):
      shear stress:  sigma_r_theta / mu = 2 A + B (k^2 j'' + 4 j) = 0
      normal stress: sigma_rr = s A + 4 nu A + 12 nu B (k j' - j) = -gamma (l-1)(l+2) zeta = -4 zeta
      kinematics:    s zeta = u_r = 2 A + 6 B j.
    Without viscosity this gives s^2 = -8 (Rayleigh). det = 0 is solved by the secant method
    from Lamb's s = -5 nu + i sqrt(8)."""
    def det(s):
        k = cmath.sqrt(-s / oh)
        j, d1, d2 = spherical_bessel_j2(k)
        m = [[2 * oh, oh * (k * k * d2 + 4 * j), 0],
             [s + 4 * oh, 12 * oh * (k * d1 - j), 4],
             [-2, -6 * j, s]]
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    s0, s1 = complex(-5 * oh, math.sqrt(8)), complex(-5 * oh * 1.01, math.sqrt(8) * 0.999)
    f0, f1 = det(s0), det(s1)
    for _ in range(100):
        s2 = s1 - f1 * (s1 - s0) / (f1 - f0)
        s0, f0, s1, f1 = s1, f1, s2, det(s2)
        if abs(s1 - s0) < 1e-13 * abs(s1):
            break
    return s1


def read_history(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def analyse(history, period_guess):
    """Period and decay time from the turns of a(t); None where too few turns were reached."""
    times = [h["time"] for h in history]
    values = [h["drop_deformation"] for h in history]
    turns = extrema(times, values, 0.25 * period_guess)
    if len(turns) < 3:
        return {"turns": [{"time": t, "deformation": a} for t, a in turns], "period": None,
                "decay_time": None, "initial_deformation": values[0]}
    half_period, _ = line_fit(list(range(len(turns))), [t for t, _ in turns])
    mids = [0.5 * (turns[i][0] + turns[i + 1][0]) for i in range(len(turns) - 1)]
    swings = [0.5 * abs(turns[i][1] - turns[i + 1][1]) for i in range(len(turns) - 1)]
    slope, _ = line_fit(mids, [math.log(w) for w in swings])
    # The envelope: E = (a - a_eq)^2 + (da/dt / omega)^2 is the mode's energy, exp(-2 t / tau)
    # for a damped oscillation whatever its phase; every sample enters the fit. a_eq, the
    # centre the oscillation swings about (finite amplitude shifts it, by O(a^2)), is the
    # mean of the swings' midpoints; da/dt by central differences of the steps.
    omega = math.pi / half_period
    centre = sum(0.5 * (turns[i][1] + turns[i + 1][1]) for i in range(len(turns) - 1)) / (len(turns) - 1)
    ts, logs = [], []
    for i in range(1, len(values) - 1):
        rate = (values[i + 1] - values[i - 1]) / (times[i + 1] - times[i - 1])
        energy = (values[i] - centre) ** 2 + (rate / omega) ** 2
        if energy > 0:
            ts.append(times[i])
            logs.append(math.log(energy))
    energy_slope, _ = line_fit(ts, logs)
    return {"turns": [{"time": t, "deformation": a} for t, a in turns], "period": 2 * half_period,
            "decay_time": -2 / energy_slope if energy_slope < 0 else float("inf"),
            "decay_time_from_swings": -1 / slope if slope < 0 else float("inf"),
            "oscillation_centre": centre, "initial_deformation": values[0]}


def exact_linear(radius):
    """Ohnesorge number, period and decay time of the exact linear mode for a drop of this radius."""
    oh = VISCOSITY / math.sqrt(DENSITY * SURFACE_TENSION * radius)
    capillary_time = math.sqrt(DENSITY * radius ** 3 / SURFACE_TENSION)
    s = exact_linear_mode(oh)
    return oh, 2 * math.pi / s.imag * capillary_time, -1 / s.real * capillary_time


args = arguments(__doc__)
record = {"runs": []}
for n in (14, 20):
    label = "n%d" % n
    spacing = {"scene.blocks.drop.spacing": repr(1.0 / n)}
    try:
        # The relaxed start (module docstring): the round lattice drop settles under surface
        # tension at a high viscosity, then its last snapshot is stretched into the spheroid.
        run(args, label + "_relax", dict(spacing, **RELAXATION))
    except SystemExit as failure:  # no start for the case: nothing to analyse
        print("%s FAILED: %s" % (label, failure))
        record["runs"].append({"per_diameter": n, "status": "relaxation failed", "periods_simulated": 0})
        continue
    try:
        snapshots = sorted(glob.glob(os.path.join(args.out, label + "_relax", "particles", "step_*.h5")))
        summary, history = run(args, label, dict(spacing, **{"scene.blocks.drop.shape": "file",
                                                             "scene.blocks.drop.file": snapshots[-1]}))
        r = run_record(summary)
        rayleigh, lamb = metric(summary, "rayleigh_period"), metric(summary, "lamb_decay_time")
    except SystemExit as failure:  # a run the solver stopped: what it reached is analysed
        print("%s FAILED: %s" % (label, failure))
        history = read_history(os.path.join(args.out, label, "history.csv"))
        r = {"status": "failed", "steps": int(history[-1]["step"]),
             "volume_drift": history[-1]["total_volume"] / history[0]["total_volume"] - 1}
        rayleigh, lamb = history[-1]["rayleigh_period"], history[-1]["lamb_decay_time"]
    # The drop's radius is that of a sphere of its volume (the lattice's, not the nominal
    # 0.5), from Rayleigh's period of the run: omega^2 = 8 gamma / (rho R^3).
    radius = (8 * SURFACE_TENSION / (DENSITY * (2 * math.pi / rayleigh) ** 2)) ** (1 / 3)
    oh, exact_period, exact_decay = exact_linear(radius)
    r.update(per_diameter=n, radius=radius, ohnesorge=oh, rayleigh_period=rayleigh, lamb_decay_time=lamb,
             exact_linear_period=exact_period, exact_linear_decay_time=exact_decay,
             surface_volume_drift=surface_volume_drift(history), **analyse(history, rayleigh))
    measured = r["period"] is not None
    r["period_error"] = r["period"] / rayleigh - 1 if measured else None
    r["decay_time_error"] = r["decay_time"] / lamb - 1 if measured else None
    r["period_error_against_exact_linear"] = r["period"] / exact_period - 1 if measured else None
    r["decay_time_error_against_exact_linear"] = r["decay_time"] / exact_decay - 1 if measured else None
    r["periods_simulated"] = history[-1]["time"] / rayleigh
    record["runs"].append(r)
    if not measured:
        print("%s: fewer than three turns of a(t) before the run ended" % label)
        continue
    print("%s: volume drift inside the level set %+.4f%%" % (label, 100 * r["surface_volume_drift"]))
    print("%s: a0 %.4f, %d turns in %.2f periods; period %.5g (Rayleigh %.5g, %+.2f%%; exact linear %.5g, %+.2f%%), "
          "decay time %.4g (Lamb %.4g, %+.1f%%; exact linear %.4g, %+.1f%%; from the swings %.4g)" %
          (label, r["initial_deformation"], len(r["turns"]), r["periods_simulated"], r["period"], rayleigh,
           100 * r["period_error"], exact_period, 100 * r["period_error_against_exact_linear"],
           r["decay_time"], lamb, 100 * r["decay_time_error"], exact_decay,
           100 * r["decay_time_error_against_exact_linear"], r["decay_time_from_swings"]))

checks = Checks()
at20 = record["runs"][1]
checks.at_least("periods simulated (20 per diameter)", at20["periods_simulated"], 2.99)
if "initial_deformation" in at20:  # else the relaxation failed, and the check above with it
    checks.at_most("initial deformation a0 (<= 5% of R)", at20["initial_deformation"], 0.05)
if at20.get("period_error") is not None:  # else the check on the periods simulated fails
    checks.at_most("period |relative error| against Rayleigh (20 per diameter)", abs(at20["period_error"]), 0.03)
    checks.at_most("decay time |relative error| against Lamb (20 per diameter)", abs(at20["decay_time_error"]), 0.10)
# At 20 per diameter, as the other limits (at 14 the drift was +0.107%, reported).
if "surface_volume_drift" in at20:
    checks.at_most("|volume drift| inside the level set (20 per diameter)", abs(at20["surface_volume_drift"]), 1e-3)
finish(args, "oscillating_drop", record, checks)
