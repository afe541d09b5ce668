# Verification: start-up of plane Poiseuille flow between two no-slip plates at z = 0 and
# z = L, driven by a body force F along x, fluid at rest at t = 0; periodic in x and y.
# Nondimensional: L = 1, rho = mu = 1 (nu = 1), F = 8, so the steady centre velocity
# F L^2 / (8 nu) is 1. At t = 0.2 the slowest transient mode (decay rate pi^2 nu / L^2)
# still holds 14% of the centre velocity, so the series part of the solution matters.
#
# The cell-centred lattice extends h/2 beyond each plate, so the first and last particle
# layers sit ON the plates (z = 0 and z = L): N = L / h gaps, N + 1 layers. The periodic
# extent in x and y is 3 spacings at every resolution (the flow does not vary along x, y;
# the halo supplies the periodic images), which the driver sets together with the spacing.
case:
  name: poiseuille
  description: Body-force-driven Poiseuille flow between no-slip plates, started from rest
scene:
  blocks:
    slab:
      shape: box
      min: [0, 0, -0.025]
      max: [0.15, 0.15, 1.025]
      spacing: 0.05          # 20 gaps over L = 1 (21 particle layers)
      placement: cells
  domain:
    periodic: [x, y]
    min: [0, 0, -1]
    max: [0.15, 0.15, 2]
material:
  density: 1.0
  viscosity: 1.0
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
time:
  end_time: 0.2
  dt: 0.001                # 0.4 h^2: the driver keeps dt / h^2 fixed (backward Euler in time)
  step_control: fixed
modules:
  walls:
    surfaces:
      bottom: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], boundary: no_slip}
      top: {type: plane, point: [0, 0, 1], normal: [0, 0, -1], boundary: no_slip}
  gravity:
    acceleration: [8, 0, 0]  # the driving force F per unit mass
  incompressible:
    voronoi_volume_metric: true   # the volume drift the driver checks
  poiseuille_reference:
    wall_normal: z
    lower_wall: 0.0
    gap: 1.0
output:
  interval: 0.1
