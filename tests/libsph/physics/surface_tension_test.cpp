// The pairwise surface-tension force of Tartakovsky & Meakin (2005): its shape, the
// continuum σ ↔ s relation and the capillary Δt limit (its exact momentum conservation is
// in conservation_test.cpp). (The Laplace, oscillation and sessile-drop calibrations of
// issue 3 build on these.)
#include <gtest/gtest.h>

#include <cmath>

#include "sph/physics/surface_tension.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {
namespace {

TEST(TartakovskyMeakin2005, IsRepulsiveInsideAThirdOfTheRangeAndAttractiveBeyondUpToTheRange) {
  const physics::TartakovskyMeakin2005Force f(2.0, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(f.pairForce(0.0), 2.0);
  EXPECT_GT(f.pairForce(0.99), 0.0);
  EXPECT_NEAR(f.pairForce(1.0), 0.0, 1e-15);  // zero at H/3
  EXPECT_LT(f.pairForce(1.01), 0.0);
  EXPECT_NEAR(f.pairForce(2.0), -2.0, 1e-14);  // strongest attraction at 2H/3
  EXPECT_NEAR(f.pairForce(3.0), 0.0, 1e-14);   // continuous at H
  EXPECT_EQ(f.pairForce(3.0001), 0.0);
}

TEST(TartakovskyMeakin2005, ContinuumStrengthInvertsTheKirkwoodBuffRelation) {
  const Real dx = 0.1, H = 0.5, sigma = 0.07;
  const Real s2 = physics::continuumPairStrength(sigma, dx, H, Dimension::Two);
  EXPECT_NEAR(0.047568 * s2 * std::pow(dx, -4) * std::pow(H, 4), sigma, 1e-15);
  const Real s3 = physics::continuumPairStrength(sigma, dx, H, Dimension::Three);
  EXPECT_NEAR(0.042357 * s3 * std::pow(dx, -6) * std::pow(H, 5), sigma, 1e-15);
}

TEST(TimeStep, CapillaryLimitFollowsBrackbill) {
  integrator::TimeStepParameters p;
  p.h = 0.01;
  p.c0 = 1e-9;  // a slow sound speed makes the acoustic limit irrelevant here
  p.rho0 = 1000.0;
  p.sigma = 0.07;
  const auto limits = integrator::timeStepLimits(ParticleSet{}, p);
  EXPECT_NEAR(limits.capillary, 0.25 * std::sqrt(1000.0 * 1e-6 / (2 * kPi * 0.07)), 1e-15);
  EXPECT_STREQ(limits.binding(), "capillary");
}

}  // namespace
}  // namespace sph
