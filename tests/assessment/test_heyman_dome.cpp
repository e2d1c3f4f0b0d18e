// The independent truth of issue 15 (heyman_dome.hpp): Heyman's hemispherical dome by the
// convex-hull method, against the published t/R = 0.042 and the membrane theory's 51.8 degrees.
#include <catch2/catch.hpp>
#include <cmath>

#include "heyman_dome.hpp"

TEST_CASE("Heyman's dome oracle: the membrane hoops turn to tension at cos phi = (sqrt 5 - 1)/2") {
  const double expected = std::sin(std::acos((std::sqrt(5.0) - 1) / 2));  // r / R = 0.786
  CHECK(fixtures::membrane_hoop_tension_onset() == Approx(expected).margin(1e-4));
}

TEST_CASE("Heyman's dome oracle: t_min / R of the hemisphere ~ 0.042 (Heyman 1977)") {
  const double middle = fixtures::heyman_dome_min_thickness(fixtures::DomeWeight::middle_surface);
  const double column = fixtures::heyman_dome_min_thickness(fixtures::DomeWeight::column);
  INFO("t_min / R: " << middle << " (weight along the middle sphere), " << column
                     << " (column between the spheres)");
  // the published figure to its two digits (0.042; this method: 0.0435 / 0.0437)
  CHECK(middle == Approx(0.042).epsilon(0.05));
  CHECK(column == Approx(0.042).epsilon(0.05));
  // converged in the sampling
  CHECK(fixtures::heyman_dome_min_thickness(fixtures::DomeWeight::middle_surface, 5000) ==
        Approx(middle).epsilon(2e-3));
  // a thrust surface exists just above t_min, none just below (monotone in t)
  CHECK(fixtures::heyman_dome_feasible(1, 1.01 * middle));
  CHECK_FALSE(fixtures::heyman_dome_feasible(1, 0.99 * middle));
}
