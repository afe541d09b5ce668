# Verification: a liquid cube, no walls, no gravity, relaxes under surface tension to the
# sphere of its volume (issue limit: radius spread <= 2% of R at the end, volume drift <=
# 0.1%). Unit cube, gamma = rho = 1, mu = 0.5 (Ohnesorge number mu / sqrt(rho gamma L) =
# 0.5: the drop settles without oscillating; in the slow-viscous limit the l = 2 and l = 4
# modes decay over tau = (2 l^2 + 4 l + 3) mu R / (l (2 l + 1) gamma) = 0.59 and 0.44, so
# t = 3 is five to seven decay times).
# The settings that let it get there, measured at 10 per edge (`ispg run` of this file with
# --set overrides; the time reached, and the colour level-set radius spread):
#   defaults (strong viscous form, no shifting)                       blew up at t = 0.46
#   viscous_form weak_stress, shifting 2                              blew up at t = 1.33
#   weak_stress, shifting 10                                          t = 3, but slow: the
#       colour over 8 spacings spans 2.7-3.5 on the rounding cube, 12% spread (3 spacings) at t = 3
#   weak_stress, shifting 10, colour_support 5, averaging_radius 3    blew up at t = 1.03: by
#       t = 0.88 the cone test flagged 320 surface particles where 488 started, and 12-48
#       flags changed every step
#   the same with free_surface.filled_threshold 0.85                  t = 3, 1.75%
#   the same with discretization.min_reciprocal_condition 1e-2 (this file; the default
#       3e-3 leaves it at 1.74%): supports grow where a surface layer starts to detach  1.04%
#   At 11 per edge the last two settings make the difference between a blow-up at t = 0.21
#   (the default then was 1e-10: the face-centre columns' outer layers drifted off, their
#   shape functions degenerated and the divergence grew 55-fold in one step), a burst to
#   speed 0.8 at t = 1.05 (3e-3) and a smooth run (1e-2, spread 1.55% at t = 1.5).
# The volume (module sphere_shape_reference: the level-set volume against the particles',
# less the same measure's reading on the lattice ball) at t = 3, 8 / 10 / 11 / 12 per edge:
#   the settings above                                 -3.98 / -0.35 / +6.38 / +3.93%
#   + density_relaxation 0.05 (kernel density)         +2.75 / +1.31 / +1.02%, 12 burst
#   + shift_projection, density_relaxation 0.02 on density_measure voronoi (this file)
#                                                      +0.61 / +0.20 / +0.45 / +0.01%
#   (spread 2.20 / 1.75 / 1.47 / 1.86%). These are level-set readings, which cannot check
#   0.1% here (on a body of exactly the particles' volume they read +1.68 / +0.95 / +0.74 /
#   +0.59%); the volume inside the outer particles (tests/verification/surface_particle_volume.py,
#   which reads where the outer particles sit in their cells) ends -3.46 / -3.95 / -2.69 / -2.50%
#   with this file, -6.66% / +3.26% at 10 / 11 without its last two settings; the Voronoi
#   volume (the check's measure, cube_to_sphere.py) +0.07 / +0.08 / +0.29 / +0.06% (README);
#   + volume_constraint voronoi_cells (this file): Voronoi volume -0.04 / -0.02 / -0.02 / -0.02%,
#   spread 2.0 / 1.1 / 1.5 / 0.7% (voronoi_volume_correction.hpp). Without the last two of the
#   settings before it the particles clump in pairs (at 11
#   per edge 12% of them had a neighbour closer than 0.8 spacings by t = 0.5, 15% at t = 3)
#   and the interior swells (its Voronoi cells 7.5% larger than the particles' volume);
#   shift_pair_repulsion, which keeps the pairs apart, swung the volume from -3.5% to +18%
#   between resolutions and burst at 10 or 12 per edge (0.05 to 3 tried).
case:
  name: cube_to_sphere
  description: A liquid cube relaxing to a sphere under surface tension
  units: gamma = rho = 1, edge 1
scene:
  blocks:
    cube:
      shape: box
      min: [-0.5, -0.5, -0.5]
      max: [0.5, 0.5, 0.5]
      spacing: 0.1          # 10 particles per edge (the driver sets it per resolution)
      placement: cells
material:
  density: 1.0
  viscosity: 0.5
  surface_tension: 1.0
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
  min_reciprocal_condition: 1.0e-2
time:
  end_time: 3.0
  dt: 0.001
  step_control: adaptive    # the capillary limit sqrt(rho h^3 / (2 pi gamma))
  safety: 0.5
modules:
  incompressible:
    viscous_form: weak_stress
    shifting: 10
    shift_projection: true
    density_relaxation: 0.02
    density_measure: voronoi
    volume_constraint: voronoi_cells   # 1 sweep, step 0.5 (voronoi_volume_correction.hpp)
    free_surface:
      filled_threshold: 0.85
  surface_tension:
    estimator: colour
    colour_support: 5
    averaging_radius: 3
  static_drop_reference: {}
  sphere_shape_reference: {}
output:
  interval: 0.25
