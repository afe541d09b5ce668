# Verification: the decaying 2D Taylor-Green vortex (validation.md Sec. 5) in a slab periodic
# in x, y and z: one wavelength L = 1 in x and y, a few particle layers in z, no walls, no
# gravity. U = rho = 1, nu = 0.02 (Re = U L / nu = 50). The exact solution is set at t = 0
# by the taylor_green_reference module, which reports the velocity and pressure errors.
# The driver (taylor_green.py) overrides the spacing (with the slab thickness and domain
# height, which stay four spacings) and the time step.
case:
  name: taylor_green
  description: Decaying Taylor-Green vortex in a periodic slab, errors against the exact solution
scene:
  blocks:
    slab:
      shape: box
      min: [0, 0, 0]
      max: [1.0, 1.0, 0.125]   # four layers of the spacing
      spacing: 0.03125         # 32 cells over the wavelength
      placement: cells
  domain: {periodic: [x, y, z], min: [0, 0, 0], max: [1.0, 1.0, 0.125]}
material:
  density: 1.0
  viscosity: 0.02
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
time:
  end_time: 0.05             # a twentieth of the turnover time L / U
  dt: 0.00125
  step_control: fixed
modules:
  incompressible:
    voronoi_volume_metric: true   # the volume drift the driver checks
  taylor_green_reference:
    amplitude: 1.0
output:
  interval: 0.0
