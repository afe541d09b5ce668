// The contact angle read from the particles at a contact line (contact_line_angle.hpp) on
// lattice-cut spherical caps of volume 1 at 11 per edge, the lattice cut three ways along
// the wall. A single reading scatters with the lattice's staircase, so the test asserts the
// mean over the contact line against the cap's angle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "framework/core/constants.hpp"
#include "geometry/surface/contact_line_angle.hpp"
#include "tests/support/lattice_cap.hpp"

namespace ispg {
namespace {

// The mean angle (degrees) read over the cap's contact-line points (surface points in the
// first layer) and how many there were.
std::pair<double, int> mean_contact_line_angle(const LatticeCap& cap, double h) {
  std::vector<ContactLinePoint> line;
  for (int p = 0; p < cap.points.num_evaluated; ++p)
    if (cap.height[p] < 0.75 * h) line.push_back({p, Vec3(0, 0, 1), cap.height[p], 2 / cap.radius});
  ContactLineAngleSettings settings;
  settings.spacing = h;
  const std::vector<double> theta = contact_line_angles(cap.points.position, cap.points.outward_hint, line, settings);
  double sum = 0;
  int count = 0;
  for (double t : theta)
    if (std::isfinite(t)) {
      sum += t * 180 / kPi;
      ++count;
    }
  return {count > 0 ? sum / count : 0.0, count};
}

class ContactLineAngle : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(ContactLineAngle, ReadsTheCapsAngleOnAverage) {
  const double degrees = std::get<0>(GetParam());
  const double limit = std::get<1>(GetParam());
  const double h = 1.0 / 11;
  double sum = 0;
  const double shifts[3][2] = {{0.5, 0.5}, {0, 0}, {0.75, 0.6}};
  for (const auto& s : shifts) {
    const LatticeCap cap = lattice_cap(degrees * kPi / 180, h, s[0], s[1]);
    const auto [mean, count] = mean_contact_line_angle(cap, h);
    std::printf("cap at %.0f degrees, lattice shifted (%.2f, %.2f) h: %d contact-line points, mean angle %.2f\n",
                degrees, s[0], s[1], count, mean);
    ASSERT_GT(count, 10);
    EXPECT_NEAR(mean, degrees, 2 * limit);  // one cut: 112.8 to 124.7 at 120 degrees
    sum += mean;
  }
  EXPECT_NEAR(sum / 3, degrees, limit);
}

// Limits on the mean of the three cuts: the reading's bias grows with the angle, as the
// chords above a steep contact line run along the staircase of fewer layers (150 degrees
// reads about 9 degrees low, not tested here).
INSTANTIATE_TEST_SUITE_P(Angles, ContactLineAngle,
                         ::testing::Values(std::make_tuple(60.0, 2.0), std::make_tuple(90.0, 3.0),
                                           std::make_tuple(120.0, 4.0)));

}  // namespace
}  // namespace ispg
