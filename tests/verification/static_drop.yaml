# Verification: a drop at rest, no gravity, no walls, against Laplace's law. Units
# gamma = rho = 1, radius 0.5 (the drop is the lattice sphere of the block; its radius for
# the reference is that of a sphere of its volume), so the pressure jump is about 4.
# Viscosity 1: Ohnesorge number mu / sqrt(rho gamma R) = 1.4, viscous time rho R^2 / mu =
# 0.25; the run lasts three viscous times.
case:
  name: static_drop
  description: A drop at rest against Laplace's law
  units: gamma = rho = 1, R = 0.5
scene:
  blocks:
    drop:
      shape: sphere
      center: [0, 0, 0]
      radius: 0.5
      spacing: 0.05       # 20 particles per diameter (the driver sets it per resolution)
material:
  density: 1.0
  viscosity: 1.0
  surface_tension: 1.0
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
time:
  end_time: 0.75           # three viscous times
  dt: 0.001
  step_control: adaptive   # the capillary limit sqrt(rho h^3 / (2 pi gamma))
  # At mu = 1 the binding limit is the rotational correction's nu dt / h^2 <= 0.6. Safety 1
  # against 0.5 at 20 per diameter (501 against 1000 steps): Laplace error +0.561% against
  # +0.560%, Ca last / first viscous time 0.165 against 0.182; half the run time.
  safety: 1.0
modules:
  incompressible: {}
  surface_tension:
    estimator: colour
    colour_support: 8
  static_drop_reference: {}
  sphere_shape_reference: {}   # the volume inside the level set (the driver's volume drift)
output:
  interval: 0.25
