# Verification: a free drop oscillating in its l = 2 mode, against Rayleigh's period and
# Lamb's decay time. Units gamma = rho = 1, R = 0.5: omega^2 = 8 gamma / (rho R^3) = 64,
# period 2 pi / 8 = 0.785. The lattice sphere is stretched into a spheroid of the same
# volume, semi-axes R s along z and R / sqrt(s) across, s = 1.049: r = R (1 + a P2(cos theta))
# with a = (s^2 - 1/s) / 3 = 0.049 (just under the issue's largest, 5% of R; the l = 2
# frequency shifts by O(a^2), about -0.2% here). It starts at rest.
# Viscosity 0.00707: Ohnesorge number mu / sqrt(rho gamma R) = 0.01, Lamb's decay time
# R^2 / (5 nu) = 7.07 (nine periods). Lamb's rate is the small-viscosity limit; the exact
# linear mode of a viscous drop in vacuum decays about 5% more slowly at this Ohnesorge
# number (the driver computes it).
case:
  name: oscillating_drop
  description: l = 2 oscillation of a free drop against Rayleigh and Lamb
  units: gamma = rho = 1, R = 0.5
scene:
  blocks:
    drop:
      shape: sphere
      center: [0, 0, 0]
      radius: 0.5
      spacing: 0.05       # 20 particles per diameter (the driver sets it per resolution)
      stretch: [0.9763651194714483, 0.9763651194714483, 1.049]   # [1/sqrt(s), 1/sqrt(s), s]
material:
  density: 1.0
  viscosity: 0.0070710678118654752
  surface_tension: 1.0
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
time:
  end_time: 2.4            # three Rayleigh periods of the lattice drop (its volume radius is 0.5008), and a little
  dt: 0.001
  step_control: adaptive   # the capillary limit sqrt(rho h^3 / (2 pi gamma))
  safety: 1.0
modules:
  # Measured at 20 per diameter from the raw stretched lattice (no relaxation), colour support
  # 8, rotational_factor 1 (period against Rayleigh, decay time against Lamb from the mode's
  # energy, as the driver does; three periods unless the run stopped):
  #  - defaults (strong viscous form, no diffusion correction): period +8.2% after half a
  #    period; by t = 0.65 the largest speed had grown to 2.2 (ten times the mode's), a
  #    blow-up under way (the run was stopped there);
  #  - weak, no correction, surface_viscous_stress: period +7.0%, decay time +28%;
  #  - weak + diffusion_correction: period -2.0% after half a period; blew up at t = 0.84 (a
  #    surface particle pushed out by the pressure under it); with surface_viscous_stress at
  #    half the step, at t = 0.94;
  #  - weak + diffusion_correction + shifting 2: period -0.1%, decay time +74%; with
  #    surface_viscous_stress period -0.9%, decay time -4.0% (but weak removes half the
  #    physical dissipation and the surface stress 2/5 of it: right for the wrong reasons);
  #  - weak_stress + diffusion_correction + shifting 2: period -0.5%, decay time -34%;
  #  - weak_stress + diffusion_correction + shifting 1: period +0.10%, decay time -14.0%.
  # The decay time depends on the shift and on the window more than on the physics (shifting
  # S, decay time against Lamb fitted to t <= 1.0 / 1.7 / 2.4):
  #    S = 0     -22% / (blew up at t = 1.33; -0.4% to t = 1.3)
  #    S = 0.5   -34% / -7.5% / +48%
  #    S = 0.75  -37% / -25% / +4.1%
  #    S = 1     -38% / -28% / -13.6%
  # so the amplitude does not decay exponentially (fast at first, slowly later), and no S is
  # kept for passing: a 10% check on this measure would pass by chance. Carrying the shifted
  # particle's velocity and pressure along (v += grad v . dr) left S = 1 at -30% to t = 1.5.
  # With S = 1 (support 8, factor 1, raw lattice), other changes, decay time against Lamb over the whole run:
  #  - time step at 1 / 0.5 / 0.25 times the capillary limit (543 / 1078 / 2153 steps):
  #    -14.0% / -9.4% / -15.8%, period +0.10% / -0.10% / -0.14%: not a time-step error;
  #  - the round lattice set moving with the mode's potential flow (block velocity_gradient
  #    0.19 diag(-1, -1, 2), largest a 0.048) instead of the spheroid at rest: period +0.08%,
  #    decay +51% (the swings' centre drifts by 8% of the amplitude);
  #  - incompressible.density_relaxation 0.05: -21.7%.
  # A damped cosine with a drifting centre fitted to windows of the same run gives -26% on
  # t <= 1.6 and +24% on t >= 0.78 (half the step): the mode loses energy 1.3 times as fast
  # as Lamb's for two periods, then hardly at all, and the quadrupole tensor keeps the
  # lattice's symmetry throughout (x and y parts equal, no off-diagonal part), so the
  # energy does not go to the other l = 2 orientations.
  # This file (the driver starts it relaxed, oscillating_drop.py says how): weak_stress with
  # rotational_factor 2 and colour support 10. Decay time against Lamb from the driver's
  # energy fit on the windows t <= 1.0 / 1.7 / 2.4 / 3.2 / 4.0 / 4.8 of one run to t = 4.8
  # (20 per diameter; the exact linear mode's decay time is 5.4% above Lamb's):
  #    rotational_factor 1, support 10:  -23.2 / -20.0 / -18.2 / -17.4 / -15.9 / -14.6%, period +2.2..+3.0%
  #    rotational_factor 2, support 10:   -5.8 /  -3.3 /  -0.4 /  +4.4 /  +7.7 /  +9.8%, period +1.8..+2.9%
  #    rotational_factor 2, support 8:   -22.2 /  -3.9 /  -4.5 / +11.3 / +35.9 / +54.8% (the mode gains energy)
  #    rotational_factor 0 (no rotational term), support 10, to t = 2.4: -34.6 / -31.8 / -29.4%
  # and from the raw lattice (support 8) to t = 2.4: factor 1 -37.5 / -26.3 / -14.0%, factor 2
  # -27.3 / -9.9 / +46.9%, factor 0 -45.2 / -37.9 / -25.3%.
  incompressible:
    viscous_form: weak_stress   # traction-free free surface: the physical dissipation
    rotational_factor: 2        # the gradient part of div(2 mu e(v)) is 2 mu grad div v
    shifting: 1
  surface_tension:
    estimator: colour
    colour_support: 10
    diffusion_correction: true  # the l = 2 restoring curvature without the smoothing's loss
  oscillating_drop_reference: {axis: z}
  sphere_shape_reference: {}   # the volume inside the level set (the driver's volume drift)
output:
  interval: 0.0981747704246810   # eight outputs per period
