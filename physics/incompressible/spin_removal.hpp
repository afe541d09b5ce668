#pragma once
// Angular momentum conservation about the axes no wall exerts a torque about (the module's
// conserve_angular_momentum).
//
// Why: a drop on a free-slip plane has its angular momentum about the plane's normal
// conserved, since the wall's forces are normal to it; a rigid rotation about that normal
// is divergence free, strains nothing, and so nothing damps it. The discrete step does not
// conserve it: nothing in it makes the nodal sums of the forces torque-free (nor force-free:
// velocity_prediction.hpp, remove_net_force); which of its parts gives the torque was not
// isolated. Measured on tutorial 01 (11 per edge): the drops spin up at a nearly constant
// rate about the pad's normal, omega from 5e-4 to 2.1e-2 rad/ms between 8 and 14 ms at 120
// degrees, and the rotation carried 50% of the kinetic energy at 8 ms at 60 degrees and
// 64% at 14 ms at 120: at 60 degrees it was the floor the kinetic energy did not fall
// below, and at both angles the growth it showed after 9 ms. With the removal (the
// tutorial's case sets it) the kinetic energy at 8 ms is 5.2e-4 of its peak at 60 degrees
// (1.9e-3 without), and at 120 degrees it stays at 1.6e-3 to 1.9e-3 up to 12 ms (3.2e-3 at
// 12 ms without, and growing); what is left at 120 degrees is the layer curvature's
// agitation (layer_curvature.hpp; continued from 12 to 14 ms without that term, 4.3e-4).
// At 16 per edge the 120-degree cap ends at 5.1e-4 (4.0e-2 without). The shapes at 8 ms
// move by less than 0.1% (benchmarks/results/cap-11-per-edge-spin-removal-3a4dcb8.txt).
// The torque comes with the pad: the free cube of tests/verification/cube_to_sphere.yaml
// (11 per edge, no walls) ends with |omega| = 8e-9 and no measurable rotational energy.
// Off by default: no other case has been run with it.
//
// What it does: after each move, the rigid rotation about the centre of mass c that takes
// the angular momentum L = sum m (x - c) x v about c back to the value L0 at the start of
// the run is subtracted from the particle velocities, v -= omega x (x - c), with
// omega = (A I A)^+ A (L - L0), I the inertia tensor about c and A the projector onto the
// free axes (WallSet::free_slip_rotation_axes: all three for a body no wall touches, the
// normal of free-slip planes). The rotation is divergence free and tangential to the
// planes, so neither the incompressibility nor the wall condition changes.
#include "framework/core/types.hpp"

namespace ispg {

class Simulation;

/// sum m (x - c) x v about the centre of mass c of the owned particles (collective).
Vec3 angular_momentum(const Simulation& sim);

/// Removes from the particle (and smoothed) velocities the rigid rotation about the axes
/// `axes` (a projector) through the centre of mass that brings the angular momentum to
/// `target`; returns the rate removed, |omega| (collective).
double remove_spin(Simulation& sim, const Mat3& axes, const Vec3& target);

}  // namespace ispg
