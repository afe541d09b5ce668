#pragma once
// Module "sphere_shape_reference": how far a drop is from the sphere of its volume, for a
// body that relaxes to one (verification.cube_to_sphere), and the volume its surface
// encloses (the free drops' volume check). The measure is SphereShapeMeasure
// (sphere_shape_measure.hpp): the level set C = 1/2 of the particles' colour over
// `colour_support` spacings, found along `directions` rays from the centroid.
// Metrics (history.csv, measured every `every_steps` steps, and summary.json at the end):
//   surface_radius_spread   (max r - min r) / R, R the radius of a sphere of the volume
//   surface_radius_mean     mean r / R, r lengthened by the smoothing's shrinkage of the
//                           level set, to first order (cap_shape_measure.hpp)
//   surface_volume_error    volume inside the level set at half the colour's interior
//                           plateau (each ray so lengthened) over the particles' volume,
//                           minus 1. The particles' volumes are constant,
//                           so their sum cannot drift; this says whether they still fill it
// Why a level set and not the particles: the particle centres of a lattice ball stand a
// spacing apart in radius wherever the lattice's steps are. Why 4 spacings: measured with
// the same construction on a lattice ball of volume 1 at spacing 0.1 (12 per diameter),
// the spread reads 8.3%, 4.4%, 2.7% and 2.0% with supports of 2, 3, 4 and 5 spacings; on a
// lattice spheroid at 10 per diameter whose true spread is 7.26% (tests/verification/
// oscillating_drop.yaml's stretch), 9.8%, 8.4% and 7.3% at 3, 4 and 5. Four spacings
// keep the staircase below 3% without hiding a deformation of that size.
// One MPI rank only: the colour needs every particle within the support of each point.
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/modules/module.hpp"
#include "physics/verification/sampled_metrics.hpp"

namespace ispg {

class SphereShapeMeasure;

class SphereShapeReference : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  SphereShapeReference(const Teuchos::ParameterList& params, Simulation& sim);
  ~SphereShapeReference() override;

  std::vector<Stage> stages() const override { return {}; }
  void initialise(Simulation& sim) override;
  void run(Stage, Simulation&) override {}
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

 private:
  /// The shape's metrics now (what add_metrics repeats between measurements).
  void measure(const Simulation& sim, Metrics& metrics) const;

  /// Keeps the last radii to bracket the next crossings (a cache: the result does not
  /// depend on it beyond the root finder's tolerance).
  std::unique_ptr<SphereShapeMeasure> measure_;
  mutable SampledMetrics sampled_;  ///< every_steps
};

}  // namespace ispg
