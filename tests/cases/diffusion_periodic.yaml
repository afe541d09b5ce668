# A periodic temperature mode decaying by diffusion: the framework's small transient case
# (restart reproduces the uninterrupted run; periodic halo; preconditioner reuse).
case:
  name: diffusion_periodic
  description: dT/dt = kappa lap T in a periodic cube, backward Euler, exact decay exp(-3 kappa k^2 t)
scene:
  blocks:
    cube: {shape: box, min: [0, 0, 0], max: [1, 1, 1], spacing: 0.0833333333333333333, jitter: 0.1}
  domain: {periodic: [x, y, z], min: [0, 0, 0], max: [1, 1, 1]}
discretization: {kernel: cubic_sphere, dilation: 2.2}
modules:
  diffusion: {diffusivity: 0.01, mode: 1, basis: quadratic}
time: {end_time: 0.5, dt: 0.05, step_control: fixed}
output: {interval: 0.25, checkpoint_every: 5}
