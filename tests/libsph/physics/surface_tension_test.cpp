// The pairwise surface-tension force of Tartakovsky & Meakin (2005): its shape, its exact
// momentum conservation, the continuum σ ↔ s relation, the capillary Δt limit, and that the
// neighbour lists reach its range. (The Laplace, oscillation and sessile-drop calibrations of
// issue 3 build on these.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/physics/surface_tension.hpp"
#include "sph/scenario/builder.hpp"
#include "sph/simulation/simulation.hpp"
#include "sph/simulation/standard_cases.hpp"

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

// A periodic box of liquid with random velocities and the pair force on: no external
// force, so total momentum must stay at its initial value to round-off.
TEST(TartakovskyMeakin2005, ConservesMomentumToRoundOff) {
  CaseConfig c;
  c.numerics.dimension = Dimension::Two;
  c.numerics.spacing = 1.0 / 24;
  c.fluid.density = 1.0;
  c.fluid.viscosity = 1e-2;
  c.fluid.surfaceTension = 1.0;
  c.fluid.soundSpeed = std::sqrt(700.0 / (5.0 / 24));
  c.gravity = Vec3::Zero();
  scenario::FluidBlock box;
  box.max = Vec3(1, 1, 0);
  c.geometry.fluid.push_back(box);
  c.geometry.domain.max = Vec3(1, 1, 0);
  c.geometry.domain.periodic = {true, true, false};
  const physics::TaitEos eos(1.0, c.fluid.soundSpeed, 7.0);
  InitialState init{scenario::buildParticles(c.geometry, {Dimension::Two, c.numerics.spacing, 0.0}, eos, c.gravity)};
  std::mt19937 rng(5);
  std::normal_distribution<Real> n(0.0, 0.5);
  for (auto& v : init.particles.v()) v = Vec3(0.3 + n(rng), n(rng), 0.0);
  Simulation sim(c, std::move(init));
  EXPECT_GE(sim.neighbours().cutoff(), 5.0 * c.numerics.spacing);  // the lists reach H
  const auto before = sim.stats();
  Real scale = 0.0;
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) scale += sim.particles().m()[i] * sim.particles().v()[i].norm();
  for (int s = 0; s < 50; ++s) sim.step();
  const auto after = sim.stats();
  EXPECT_LT((after.momentum - before.momentum).norm(), 1e-12 * scale);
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
