# Tutorial 01: a 1 mm cube of molten solder melts onto a flat pad and settles into a
# spherical cap at the pad's static contact angle (the paper's Section 5.1).
#
# Units kg-mm-ms (force kN, pressure GPa): rho = 8.93e-6 kg/mm^3 and gamma = 4.985e-6 kN/mm
# as in the paper, 11 particles per edge (1331). The paper gives no viscosity; the
# equilibrium shape does not depend on it, only how the drop gets there. We take an
# Ohnesorge number mu / sqrt(rho gamma L) = 0.5, mu = 0.5 * 6.672e-6 = 3.336e-6 kg/(mm ms):
# the drop spreads without oscillating and is near rest after a few capillary times
# sqrt(rho L^3 / gamma) = 1.338 ms (molten solder itself, about 2e-6 kg/(mm ms), would ring
# for hundreds of milliseconds). The run covers 6 capillary times (8 ms), not the paper's
# 100 ms: over the last 1.4 ms the height changes by +0.19% (60 degrees) and -0.10% (120).
#
# The pad is a free-slip plane with a static contact angle (the paper's SBC 0 and SCA);
# wall_adhesion imposes it (Eq. 13) through the surface curvature; cap_shape_reference
# measures the final height, width and contact angle against the spherical cap of the
# cube's volume. Change the angle with --set modules.walls.surfaces.pad.contact_angle=120.
case:
  name: solder_cube_to_cap
  description: A 1 mm solder cube settling on a pad at a static contact angle
  units: kg-mm-ms
scene:
  blocks:
    solder:
      shape: box
      min: [-0.5, -0.5, 0.0]
      max: [0.5, 0.5, 1.0]
      spacing: 0.0909090909090909   # 11 particles per edge
      placement: cells              # the first layer half a spacing above the pad
material:
  density: 8.93e-6
  viscosity: 3.336e-6
  surface_tension: 4.985e-6
discretization:
  kernel: cubic_sphere
  dilation: [1.5, 1.5, 1.5]
  quadratic_dilation: [2.2, 2.2, 2.2]
  # Supports grow where a layer starts to detach (README: Ill-conditioned shape functions);
  # a particle still degenerate gets a reduced linear basis, then Shepard functions.
  min_reciprocal_condition: 1.0e-2
  reduced_basis_fallback: true
  shepard_fallback: true
time:
  end_time: 8.0            # ms: six capillary times
  dt: 1.0e-3
  step_control: adaptive   # the capillary limit sqrt(rho h^3 / (2 pi gamma)), times safety
  safety: 0.5
modules:
  walls:
    surfaces:
      pad: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], boundary: free_slip, contact_angle: 60}
    # A wall particle loses any velocity towards the pad, so one that comes down into the
    # first layer stays where it entered it (0.6 spacings): the layer floated at 0.58 h and,
    # with the layer curvature below, the 60-degree drop spread to 58.4 degrees. This moves
    # the first layer 10% of its excess over h/2 towards the pad per step (walls_module.hpp:
    # first layer).
    layer_settling: 0.1
    # The spreading drop's first layer thins out: its particles move apart along the pad and
    # the second layer's come down into the gaps only as far as the flow takes them (at 60
    # degrees 2.2% of the drop's volume was in the first layer's gaps). This brings a
    # second-layer particle above a gap down into the layer, 10% of its excess per step
    # (walls_module.hpp: gaps of the first layer, which has what it did at 11 and 16 per edge).
    layer_gap_filling: 0.1
  incompressible:
    viscous_form: weak_stress
    # The pad exerts no torque about its normal, so the drop's angular momentum about it stays
    # zero; the step's DNI sums do not keep it so, and without this the drops spun up steadily
    # (omega 0.02 rad/ms at 12-14 ms; the spin carried half the kinetic energy at 8 ms at 60
    # degrees and made it grow after 9 ms: spin_removal.hpp).
    conserve_angular_momentum: true
    shifting: 10
    # The particles of a spreading drop drift apart (Eq. 24 keeps the velocity's divergence
    # at zero, not the spacing): without this the 60-degree drop ends with the surface
    # enclosing 7.5% more than the particles' volume. 0.05 removes 5% of the density error
    # per step (README, Wall adhesion: the runs at 0, 0.02 and 0.05).
    density_relaxation: 0.05
    # The relaxation reaches the interior rows only; the layer under the free surface and the
    # first layer on the pad spread apart, and the particles came to fill 0.65-1.86% more
    # space (their Voronoi cells) than their volume at 8 ms. This moves the interior's target
    # density until the drop as a whole fills its particles' volume (over the last millisecond
    # within 0.11% at 11 per edge, 0.02% at 16), and with it the caps' angle and width errors
    # fall from 11 to 16 per edge at 60, 90 and 120 degrees, the heights at 60 and 90
    # (incompressible_module.cpp, target_divergence; benchmarks/results/cap-volume-setpoint-6732f1e.txt).
    volume_setpoint_gain: 0.02
    # The paper's gradient form of the pad's pressure rows (Eq. 26). The difference form,
    # the module's default (pressure_poisson.hpp), measured at 60 degrees: height, width,
    # angle, level-set volume +0.51%, +2.52%, 59.03, +1.61% (offset 1 spacing), +0.22%,
    # +1.92%, 59.17, +1.28% (0.75), +1.00%, +1.49%, 59.76, +1.11% (0.5), against +0.51%,
    # +0.71%, 59.90, +0.49% with this form; at 120 degrees +1.71%, +0.68%, 120.95 against
    # +1.74%, +0.61%, 120.97.
    wall_rows: neumann
    free_surface:
      filled_threshold: 0.85
  surface_tension:
    estimator: colour
    colour_support: 8
    averaging_radius: 5
    # The curvature above is smoothed over eight spacings and does not see a particle-scale
    # bump: without this term nine particles at the apex of the 120-degree cap rose 0.4
    # spacings out of the sphere by 8 ms (height +1.75%), and at 60 degrees the particles at
    # the contact line stood 9.5 degrees steeper than the cap (benchmarks/results/
    # cap-11-per-edge-layer-curvature-and-settling-f3526f3.txt).
    layer_curvature: 0.02
    # The radii above are counted in spacings of 11 per edge, so at 16 and 21 per edge they
    # keep their lengths, and the layer term's weight goes with the spacing (0.02 * 11 / 16 at
    # 16 per edge; physics/surface_tension/curvature_lengths.hpp). At 11 per edge neither
    # changes anything; what they did at 16: benchmarks/results/cap-16-per-edge-reference-spacing-aa03667.txt.
    reference_spacing: 0.0909090909090909
    layer_curvature_scaling: spacing
  wall_adhesion:
    continuation: sphere   # the liquid behind the pad continues the cap's sphere (wall_images.hpp)
  cap_shape_reference: {wall: pad}
output:
  interval: 0.5
