# A diagnostic of the free surface's volume (benchmarks/outer_particle_volume.py): the
# liquid cube of tests/verification/cube_to_sphere.yaml with the same flow settings, but
# without surface tension, set moving in a linear straining flow u = diag(1, -0.5, -0.5) x
# (divergence-free). Any incompressible flow keeps the volume inside the outer particles;
# what this one loses is the discretisation's. Measured at 10 per edge, t = 0.4 (README,
# cube section): -2.39%; without shift_projection +0.57%.
case:
  name: cube_strain
  description: A liquid cube in a straining flow, no surface tension
  units: rho = 1, edge 1
scene:
  blocks:
    cube:
      shape: box
      min: [-0.5, -0.5, -0.5]
      max: [0.5, 0.5, 0.5]
      spacing: 0.1
      placement: cells
      velocity_gradient: [1, 0, 0, 0, -0.5, 0, 0, 0, -0.5]
material:
  density: 1.0
  viscosity: 0.5
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
  min_reciprocal_condition: 1.0e-2
time:
  end_time: 0.4
  dt: 0.004
  step_control: fixed
modules:
  incompressible:
    viscous_form: weak_stress
    shifting: 10
    shift_projection: true
    density_relaxation: 0.02
    density_measure: voronoi
    free_surface:
      filled_threshold: 0.85
output:
  interval: 0.05
