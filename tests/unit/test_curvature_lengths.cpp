// The surface tension's radii and layer weight at a spacing (curvature_lengths.hpp): with no
// reference they are counted in the particles' own spacing; with a reference spacing they keep
// their lengths at any spacing, and the layer weight goes with h / reference only when
// layer_curvature_scaling asks for it; with radius_scaling: square_root they shrink as sqrt(h).
// Tutorial 01 sets a reference and the weight's scaling at 11 per edge; the module refuses either
// scaling without a reference.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "physics/surface_tension/curvature_lengths.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

TEST(CurvatureLengths, WithoutAReferenceTheRadiiAreInTheParticlesOwnSpacing) {
  const CurvatureLengths own{};
  for (const double h : {1.0 / 11, 1.0 / 16, 1.0 / 21}) {
    EXPECT_DOUBLE_EQ(own.length(8.0, h), 8.0 * h);
    EXPECT_DOUBLE_EQ(own.length(5.0, h), 5.0 * h);
    EXPECT_DOUBLE_EQ(own.layer_weight(0.02, h), 0.02);
  }
}

TEST(CurvatureLengths, WithAReferenceTheRadiiKeepTheirLengthsAtAFinerSpacing) {
  const double reference = 1.0 / 11;
  const CurvatureLengths fixed{reference, false};
  const CurvatureLengths scaled{reference, true};
  for (const double per_edge : {11.0, 16.0, 21.0}) {
    const double h = 1.0 / per_edge;
    // Support 8 and averaging 5 spacings of 11 per edge: 8 / 11 and 5 / 11 of a millimetre.
    EXPECT_NEAR(fixed.length(8.0, h), 8.0 / 11, 1e-15);
    EXPECT_NEAR(fixed.length(5.0, h), 5.0 / 11, 1e-15);
    EXPECT_NEAR(scaled.length(8.0, h), 8.0 / 11, 1e-15);
    // In the particles' own spacings the support grows as the lattice refines: 11.6 at 16.
    EXPECT_NEAR(fixed.length(8.0, h) / h, 8.0 * per_edge / 11, 1e-12);
    EXPECT_DOUBLE_EQ(fixed.layer_weight(0.02, h), 0.02);
    EXPECT_NEAR(scaled.layer_weight(0.02, h), 0.02 * 11 / per_edge, 1e-15);
  }
}

TEST(CurvatureLengths, WithSquareRootScalingTheRadiiShrinkAsTheRootOfTheSpacing) {
  const double reference = 1.0 / 11;
  const CurvatureLengths root{reference, false, true};
  // At the reference spacing the lengths are the reference's.
  EXPECT_NEAR(root.length(8.0, reference), 8.0 * reference, 1e-15);
  for (const double per_edge : {16.0, 21.0, 44.0}) {
    const double h = 1.0 / per_edge;
    // The support is 8 sqrt(h / reference) reference spacings long: 8 / 11 sqrt(11 / 21) mm at 21.
    EXPECT_NEAR(root.length(8.0, h), 8.0 / 11 * std::sqrt(11 / per_edge), 1e-15);
    // It shrinks, but counts more of the particles' own spacings: 8 sqrt(reference / h).
    EXPECT_LT(root.length(8.0, h), 8.0 * reference);
    EXPECT_NEAR(root.length(8.0, h) / h, 8.0 * std::sqrt(per_edge / 11), 1e-12);
    EXPECT_DOUBLE_EQ(root.layer_weight(0.02, h), 0.02);
  }
  // Four times finer: half the length, twice the spacings.
  EXPECT_NEAR(root.length(8.0, reference / 4), 4.0 * reference, 1e-15);
}

// The InputError's message when tutorial 01 is set up with these overrides ("" if none).
std::string setup_error(const std::vector<std::string>& overrides) {
  Communicator comm;
  try {
    Simulation sim(case_input("tutorials/01_solder_cube_to_cap/case.yaml", overrides), comm, module_registry());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CurvatureLengths, SquareRootScalingNeedsAReference) {
  const std::string message = setup_error({"modules.surface_tension.reference_spacing=0",
                                           "modules.surface_tension.layer_curvature_scaling=constant",
                                           "modules.surface_tension.radius_scaling=square_root"});
  EXPECT_NE(message.find("radius_scaling"), std::string::npos) << message;
  EXPECT_NE(message.find("reference_spacing"), std::string::npos) << message;
}

TEST(CurvatureLengths, TheScalingNeedsAReference) {
  const auto input =
      case_input("tutorials/01_solder_cube_to_cap/case.yaml", {"modules.surface_tension.reference_spacing=0"});
  ASSERT_EQ(input.sublist("modules").sublist("surface_tension").get<std::string>("layer_curvature_scaling"), "spacing");
  const std::string message = setup_error({"modules.surface_tension.reference_spacing=0"});
  EXPECT_NE(message.find("layer_curvature_scaling"), std::string::npos) << message;
  EXPECT_NE(message.find("reference_spacing"), std::string::npos) << message;
}

}  // namespace
}  // namespace ispg
