# Verification: Martin and Moyce's (1952) collapsing water column, width a and height n^2 a
# (n^2 = 2), against a wall on a dry floor, in units a = g = rho = 1. A thin slab: three
# particle layers, periodic in y, so the flow is the experiment's 2D channel flow. The floor
# and the left wall are free slip (the experiment's floor friction and the gate are left
# out); the floor runs 6 a to a far right wall the front does not reach before T = 3.1.
# Viscosity 1e-3 (Re = sqrt(g a) a rho / mu = 1000; water in the experiment is ~4e4, so the
# flow is inertial either way). The particles sit on cell centres, h/2 from the walls.
case:
  name: dam_break
  description: Collapse of a 1 x 2 water column on a free-slip floor (Martin and Moyce 1952)
  units: a = g = rho = 1
scene:
  blocks:
    column:
      shape: box
      min: [0, 0, 0]
      max: [1.0, 0.3, 2.0]   # y: three layers of the spacing (the driver sets it per resolution)
      spacing: 0.1           # 10 particles across a
      placement: cells
  domain:
    periodic: [y]
    min: [-1, 0, -1]
    max: [7, 0.3, 3]         # y period = the slab thickness
material:
  density: 1.0
  viscosity: 0.001
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
  # Supports grow where the linear moment matrix's rcond falls below 1e-2 (a lattice reads
  # 0.019-0.046), and a point still degenerate on the grown support (a toe one particle
  # thick) gets Shepard functions instead of stopping the run. Measured with the driver:
  # the runs reach T = 2.65, 3.02 and 2.48 at 10, 16 and 20 across a (3.1, 1.91 and 1.40 with
  # the old threshold 1e-10), and the front agrees between resolutions: +17.9%, +18.9% and
  # +19.4% at T = 1.19 (it was +10.8%, +18.1% and +20.1%: the coarse run was held back).
  min_reciprocal_condition: 1.0e-2
  shepard_fallback: true
time:
  end_time: 2.1920310216782974   # T = t sqrt(2 g / a) = 3.1
  dt: 0.001
  step_control: adaptive     # CFL from the flow module, sqrt(h / g) from gravity
  safety: 0.5
  max_dt: 0.02               # 0.2 h (the driver sets it per resolution); resolves the tables' times
modules:
  walls:
    surfaces:
      floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], boundary: free_slip}
      left: {type: plane, point: [0, 0, 0], normal: [1, 0, 0], boundary: free_slip}
      right: {type: plane, point: [6, 0, 0], normal: [-1, 0, 0], boundary: free_slip}
  gravity:
    acceleration: [0, 0, -1]
  # The non-incremental pressure (p* = 0), momentum-conserving velocity smoothing 0.5 and a
  # particle shift A = 5 that gives shifted particles the fields of their new points
  # (shift_correction), may move wall particles off the walls (shift_leaves_walls) and
  # pushes close pairs apart (shift_pair_repulsion 1). Whether a run reaches T = 3.1 turns
  # on round-off (the slab thickness written 0.3 or 0.30000000000000004 decided between
  # T = 1.08 and 3.1), so the settings were compared over 4 seeds of a 1e-3 h jitter
  # (benchmarks/dam_break_stability.py, 10 across a): A = 3 without the three options
  # reached T = 3.1 in 0 of 4 runs (bursts at T = 1.68-2.47: pairs in the left-wall layer
  # and the corner closed in to 0.3 h; a wall particle's shift was along the wall only and
  # the kernel's gradient vanishes for close pairs), shift_correction alone 0 of 4
  # (T = 2.21-2.38), all three 2 of 4 at A = 3 and 2 of 4 at A = 5 (README: the 16-across
  # runs).
  # The bursts came from the wall rows of the pressure equation (pressure_poisson.hpp):
  # with the paper's gradient form of Eq. 26 the rows of a wall layer are nearly
  # dependent, and a step whose matrix came close to singular (seed 8: smallest singular
  # value 1.3e-2 to 9.6e-5 in one step, its vector a checkerboard on the left-wall
  # particles) put p = -9 to +8 into a calm corner. With the difference form (the
  # module's default wall_rows) all runs reach T = 3.1: 8 of 8 seeds at 10 across a,
  # against 3 of 8 (benchmarks/results/dam-break-stability-10-across-180a84a46152-modified.txt),
  # and the driver's unjittered runs at 16 and 20 across. What did not change the odds with
  # the gradient form (T reached by seeds 1-4; b burst, s failed pressure solve; the case
  # then: 1.79b 3.1 3.1 2.00b, and 1.98b 3.1 3.1 2.00b with free_surface.sheet_on_wall):
  #    time.max_dt 0.01 (half)                        3.1 3.1 3.1 1.80s
  #    time.max_dt 0.005 (a quarter)                  3.1 2.72s 3.1 3.05s
  #    free_surface.filled_threshold 0.85             1.88s 2.86b 2.04b 2.18s
  #    free_surface.filled_threshold 0.9              1.74b 3.1 1.80b 2.89s
  #    walls contact_distance 1.0, entry 0.9          2.47b 3.1 1.77s 3.1
  #    walls contact_distance 0.6, entry 0.5          2.87b 3.1 2.16b 2.61s
  #    pressure floored at 0 off the free surface     1.78b 3.1 2.14s 2.08s  (tried, not kept)
  #    wall_rows mirror_continuity                    0 of 8 (T = 1.37-2.03)
  #    colliding close pairs (MPS-style, momentum-conserving, restitution 0.2, within
  #    0.6/0.7/0.8/0.9/1.0 spacings)                  4/2/5/4/3 of 8 against 3 of 8 (tried, not kept)
  incompressible:
    voronoi_volume_metric: true   # the volume drift the driver checks
    pressure_prediction: zero
    velocity_smoothing: 0.5
    shifting: 5
    shift_correction: true
    shift_leaves_walls: true
    shift_pair_repulsion: 1
  dam_break_reference:
    width: 1.0
    height_ratio: 2.0
    floor_length: 6.0
    # The floor layer under the column packs into staggered rows (16 across a, T = 0.84:
    # floor particles 2.3 spacings apart with the next row 0.8 spacings up between them),
    # and a walk that bridges one empty bin only read the front at 0.65 a for three steps.
    max_gap: 2
output:
  interval: 0.25
