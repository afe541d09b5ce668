# A free fluid ball (no walls, no gravity unless a test adds it): the momentum test's case.
case:
  name: free_ball
  description: Lattice ball of fluid with a non-uniform initial velocity, no walls
scene:
  blocks:
    ball:
      shape: sphere
      center: [0, 0, 0]
      radius: 0.5
      spacing: 0.1
      jitter: 0.1
material:
  density: 1.0
  viscosity: 0.0
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
time:
  max_steps: 10
  end_time: 100
  dt: 0.01
  step_control: fixed
modules:
  incompressible: {}
output:
  interval: 0
