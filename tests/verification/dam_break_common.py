"""What the dam-break verification driver and the stability benchmark share: the published
tables, the case's settings per resolution, and the comparison of a history with a table."""
import csv

# Martin, J. C. and Moyce, W. J. (1952), Phil. Trans. R. Soc. A 244, 312-324, column of
# width a = 2.25 in, n^2 = 2 (as transcribed in the project's validation.md, section 4).
FRONT_TABLE = [  # (T, Z)
    (0.41, 1.11), (0.84, 1.22), (1.19, 1.44), (1.43, 1.67), (1.63, 1.89), (1.83, 2.11),
    (1.98, 2.33), (2.20, 2.56), (2.32, 2.78), (2.51, 3.00), (2.65, 3.22), (2.83, 3.44),
    (2.98, 3.67), (3.11, 3.89), (3.33, 4.11)]
HEIGHT_TABLE = [  # (tau, H)
    (0.56, 0.94), (0.77, 0.89), (0.93, 0.83), (1.08, 0.78), (1.28, 0.72), (1.46, 0.67),
    (1.66, 0.61), (1.84, 0.56), (2.00, 0.50), (2.21, 0.44), (2.45, 0.39), (2.70, 0.33),
    (3.06, 0.28), (3.44, 0.22), (4.20, 0.17), (5.25, 0.11), (7.40, 0.06)]

LAYERS_ACROSS_SLAB = 3  # thin periodic direction y
MAX_DT_PER_SPACING = 0.2  # max_dt = 0.2 h sqrt(a/g): below the CFL step 0.5 h / 2 sqrt(g a) late in the run


def resolution_overrides(n):
    """The --set overrides of tests/verification/dam_break.yaml for n particles across a."""
    h = 1.0 / n
    thickness = LAYERS_ACROSS_SLAB * h
    return {
        "scene.blocks.column.spacing": h,
        "scene.blocks.column.max": "[1.0,%.17g,2.0]" % thickness,
        "scene.domain.max": "[7,%.17g,3]" % thickness,
        "time.max_dt": MAX_DT_PER_SPACING * h,
    }


def interpolate(history, time_column, value_column, when):
    """The history's value at scaled time `when` (linear between the rows around it)."""
    for before, after in zip(history, history[1:]):
        t0, t1 = before[time_column], after[time_column]
        if t0 <= when <= t1:
            w = (when - t0) / (t1 - t0) if t1 > t0 else 0.0
            return before[value_column] + w * (after[value_column] - before[value_column])
    raise SystemExit("history does not reach %s = %g (ends at %g)" % (time_column, when, history[-1][time_column]))


def compare(history, time_column, value_column, table, until):
    rows = []
    for when, ref in table:
        if when > until or when > history[-1][time_column]:
            continue  # beyond the limit, or beyond the end of a failed run
        sim = interpolate(history, time_column, value_column, when)
        rows.append({"time": when, "simulated": sim, "reference": ref, "relative_error": (sim - ref) / ref})
    return rows


def read_history(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
