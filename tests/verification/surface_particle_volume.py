"""The volume enclosed by the outer layer of particles of a body that started as a box
lattice (verification.cube_to_sphere): a material surface, so an incompressible flow keeps
the volume inside it.

Why this measure. A drop's volume needs a surface, and where a surface stands relative to
the outer particles is a convention: the level set of the particles' colour
(sphere_shape_reference) reads +0.59% to +1.68% (12 to 8 per edge) on a body whose volume
is exactly the particles' (the cube lattice carried by the exact flow of harmonic_flow;
cube_to_sphere.py measures it, README), where it reads +0.07% to +0.67% on lattice balls. The surface through the outer particles'
centres needs no such convention: its points are particles, which move with the flow (the
surface particles' shift is along the surface), and at the start it is the box of the
outer centres, whose volume is known exactly. On the exact flow map of a harmonic
potential this measure reads the exact volume to 1e-4 (test_surface_particle_volume.py).

How. The outer particles keep the box's face grids: each face's n1 x n2 particles
(edges and corners shared between faces) are interpolated by a tensor-product cubic
spline (not-a-knot) in their lattice indices, and
  V = 1/3 sum_faces int int x . (x_u x x_v) du dv
by Gauss-Legendre quadrature on every grid cell (the divergence theorem; neighbouring
faces share their edge rows, along which the tensor-product spline reduces to the edge's
own 1-D spline, so the surface is closed). This assumes the outer layer keeps its particles
and their order, which holds in the cube's runs (no particle leaves or joins the outer
layer, no quadrilateral folds: face_grid_folds says so).
numpy only.
"""
import numpy as np


def spline_matrices(n, points):
    """Not-a-knot cubic spline through nodes 0..n-1 (unit spacing): the matrices that map
    node values to the spline's values and first derivatives at `points` (n >= 4)."""
    A = np.zeros((n, n))
    B = np.zeros((n, n))
    A[0, :3] = (1, -2, 1)  # third derivative continuous at node 1
    A[-1, -3:] = (1, -2, 1)  # and at node n-2
    for i in range(1, n - 1):
        A[i, i - 1:i + 2] = (1, 4, 1)
        B[i, i - 1:i + 2] = (6, -12, 6)
    second = np.linalg.solve(A, B)  # node values -> second derivatives M
    points = np.asarray(points, float)
    cell = np.clip(np.floor(points).astype(int), 0, n - 2)
    tau = points - cell
    value = np.zeros((len(points), n))
    slope = np.zeros((len(points), n))
    rows = np.arange(len(points))
    value[rows, cell] += 1 - tau
    value[rows, cell + 1] += tau
    slope[rows, cell] -= 1
    slope[rows, cell + 1] += 1
    a = ((1 - tau) ** 3 - (1 - tau)) / 6
    b = (tau ** 3 - tau) / 6
    da = (1 - 3 * (1 - tau) ** 2) / 6
    db = (3 * tau ** 2 - 1) / 6
    value += a[:, None] * second[cell] + b[:, None] * second[cell + 1]
    slope += da[:, None] * second[cell] + db[:, None] * second[cell + 1]
    return value, slope


def face_grids(initial):
    """The six faces of a box lattice (positions (N, 3) at cell centres, any order): for
    each, an (n1, n2) array of particle indices whose (row, column) order makes
    x_u x x_v point out of the box."""
    x = np.asarray(initial, float)
    lo, hi = x.min(0), x.max(0)
    spacing = np.array([np.diff(np.unique(np.round(x[:, k], 12)))[0] for k in range(3)])
    counts = np.rint((hi - lo) / spacing).astype(int) + 1
    index = np.rint((x - lo) / spacing).astype(int)
    lookup = -np.ones(counts, int)
    lookup[index[:, 0], index[:, 1], index[:, 2]] = np.arange(len(x))
    if (lookup < 0).any() or counts.min() < 4:
        raise ValueError("not a full box lattice of at least 4 particles per edge")
    faces = []
    for axis in range(3):
        a, b = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, counts[axis] - 1):
            grid = np.moveaxis(lookup, (axis, a, b), (0, 1, 2))[side]
            faces.append(grid.T if side == 0 else grid)  # the low face reversed: normal outward
    return faces


def face_grid_folds(positions, faces):
    """Grid quadrilaterals whose two triangles do not both face away from the centroid: 0
    while the outer layer keeps its order."""
    x = np.asarray(positions, float)
    centre = x.mean(0)
    folds = 0
    for grid in faces:
        p = x[grid] - centre
        for a, b, c in ((p[:-1, :-1], p[1:, :-1], p[1:, 1:]), (p[:-1, :-1], p[1:, 1:], p[:-1, 1:])):
            normal = np.cross(b - a, c - a)
            folds += int((np.einsum("ijk,ijk->ij", normal, a + b + c) <= 0).sum())
    return folds


def enclosed_volume(positions, faces, order=6):
    """Volume inside the spline surface through the outer particles (see the module's
    docstring); `faces` from face_grids on the same particles' initial positions."""
    x = np.asarray(positions, float)
    nodes, weights = np.polynomial.legendre.leggauss(order)
    total = 0.0
    for grid in faces:
        p = x[grid]
        per_axis = []
        for n in grid.shape:
            u = (np.arange(n - 1)[:, None] + 0.5 * (nodes[None, :] + 1)).ravel()
            w = np.tile(0.5 * weights, n - 1)
            per_axis.append(spline_matrices(n, u) + (w,))
        (eu, du, wu), (ev, dv, wv) = per_axis
        point = np.einsum("ai,bj,ijk->abk", eu, ev, p)
        along_u = np.einsum("ai,bj,ijk->abk", du, ev, p)
        along_v = np.einsum("ai,bj,ijk->abk", eu, dv, p)
        flux = np.einsum("abk,abk->ab", point, np.cross(along_u, along_v))
        total += (wu[:, None] * wv[None, :] * flux).sum() / 3.0
    return total


def harmonic_flow(positions, duration, steps=400):
    """The flow map of u = grad phi, phi = x^4 + y^4 + z^4 - 3 (x^2 y^2 + y^2 z^2 + z^2 x^2)
    (harmonic, so div u = 0: the map keeps every volume), by classical Runge-Kutta. It
    carries a unit cube about the origin towards a ball (corners in, face centres out):
    a body of known volume whose particles are arranged as a relaxed cube's are."""
    def velocity(y):
        x2 = y ** 2
        return 4 * y ** 3 - 6 * y * (x2.sum(1, keepdims=True) - x2)
    y = np.array(positions, float)
    dt = duration / steps
    for _ in range(steps):
        k1 = velocity(y)
        k2 = velocity(y + 0.5 * dt * k1)
        k3 = velocity(y + 0.5 * dt * k2)
        k4 = velocity(y + dt * k3)
        y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y
