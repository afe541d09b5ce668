# Tutorial 00: a Poisson problem on a particle cloud, solved by MLS collocation.
# The exact solution is known (a product of sines), so the run reports its own error.
case:
  name: particle_poisson
  description: lap u = f on a jittered particle cube, quadratic MLS basis, Dirichlet faces
scene:
  blocks:
    cube:
      shape: box
      min: [0, 0, 0]
      max: [1, 1, 1]
      spacing: 0.05        # 20 particles per edge, 8000 in all
      jitter: 0.1          # random displacement, 10% of the spacing
discretization:
  kernel: cubic_sphere
  dilation: 2.2            # the quadratic basis needs more neighbours than the linear one
modules:
  poisson:
    solution: sine
    wavenumber: 1.5
    basis: quadratic
solvers:
  poisson:
    solver: gmres
    preconditioner: ifpack2_ilut
    tolerance: 1.0e-10
time:
  max_steps: 1
  stop_at_steady_state: true
