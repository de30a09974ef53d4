// Capillarity with the calibrated pair force (issue 3, validation.md §1): the Laplace law of
// a static drop, Young's law of a sessile drop for the requested contact angle, and a square
// patch pulled into a circle. Coarse drops (2-D R = 10 Δx, 3-D R = 8 Δx) keep the suite
// short; the finer resolutions and the 3-D sessile drops are in docs/validation.md §2
// (bench/validation/).
#include <gtest/gtest.h>

#include <cmath>

#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace sph {
namespace {

// Laplace: Δp = σ/R in 2-D, measured as the interior mechanical (virial) pressure of a drop of
// R = 1, σ = 1 after 6 capillary times, averaged over one more (the residual breathing).
// Target 3 % (validation.md §1); the calibration's spread over R/Δx = 10–30 is 3.4 %.
TEST(Laplace2D, StaticDropPressureMatchesSigmaOverRWithinThreePercent) {
  const CaseConfig config = cases::staticDrop2D(10);
  Simulation sim(config, cases::staticDropInitialState(config));
  const Real sigmaEff = checks::timeAverage(sim, 6.0, 0.1, 10, [](const Simulation& s) {
    return checks::virialPressure(s, Vec3::Zero(), 0.5);  // × R = 1 m
  });
  EXPECT_NEAR(sigmaEff, 1.0, 0.03);
  EXPECT_LT(sim.stats().maxDensityError, 0.012);  // c0 keeps the cohesive compression ≈ 1 %
}

// Laplace in 3-D: Δp = 2σ/R for a drop of R = 8 Δx, the coarsest the 3-D strength
// calibration holds for (R/Δx = 8–10). The preset bulk pressure leaves a breathing mode that
// has died to ±1.5 % of σ by t = 3.5 capillary times (σ_eff(t) measured every 0.25: 0.87–0.89
// over 3.5–4.75), so the mean over [3.5, 4.5] stands for the settled value at a third of
// the laplace report's cost.
TEST(Laplace3D, StaticDropPressureMatchesTwoSigmaOverRWithinThreePercent) {
  const CaseConfig config = cases::staticDrop3D(8);
  Simulation sim(config, cases::staticDropInitialState(config));
  const Real sigmaEff = checks::timeAverage(sim, 3.5, 0.1, 10, [](const Simulation& s) {
    return checks::virialPressure(s, Vec3::Zero(), 0.5) / 2.0;  // × R / 2, R = 1 m
  });
  EXPECT_NEAR(sigmaEff, 1.0, 0.03);
  // c0 = √(800 σ/(ρ0 H)) puts the bulk at (7.1 σ/H + 2σ/R)/(ρ0 c0²) = 1.05 % compression;
  // the densest particle sits up to 0.4 points above the bulk while the breathing decays.
  EXPECT_LT(sim.stats().maxDensityError, 0.015);
}

// Young: a 2-D sessile drop (area of a semicircle of R = 1) laid down at 90° on a wall whose
// contact angle is θ relaxes to θ within ±5° (validation.md §1), read once it has stopped
// moving (checks::settleAndMeasure: at least 12 capillary times, then until the angle holds
// to 0.5° over two), as the calibration was. The wall ratio λ comes from the wetting
// calibration, which was measured from 60° and 120° starts: starting from 90° makes this a
// check of the calibration, not a replay of it.
class SessileDrop2D : public ::testing::TestWithParam<int> {};

TEST_P(SessileDrop2D, SettlesAtTheRequestedContactAngleWithinFiveDegrees) {
  const Real target = GetParam() * kPi / 180.0;
  const CaseConfig config = cases::sessileDrop2D(10, kPi / 2, std::nullopt, target);
  Simulation sim(config, cases::staticDropInitialState(config));
  const Real band = 2.0 * config.numerics.spacing;
  const checks::SettledAngle theta = checks::settleAndMeasure(
      sim, 12.0, [&](const Simulation& s) { return checks::sessileContactAngle2D(s, 0.0, band) * 180.0 / kPi; },
      [](int, const Simulation&) {});
  EXPECT_NEAR(theta.angle, GetParam(), 5.0) << "settled after " << theta.settleTime << " capillary times";
  EXPECT_LT(std::abs(theta.drift), checks::kSettleTolerance) << "still moving at " << theta.settleTime;
}

INSTANTIATE_TEST_SUITE_P(Angles, SessileDrop2D, ::testing::Values(30, 60, 90, 120, 150),
                         [](const ::testing::TestParamInfo<int>& angle) { return "theta" + std::to_string(angle.param); });

// A square patch of side √π (the area of a disc of R = 1) is pulled into a circle. The
// outline is a chain of lattice particles, which lie within Δx/2 of a circle, so "circular"
// means r_min/r_max ≥ 1 − 0.5 Δx/R; at rest the spurious currents stay below 1 % of the
// capillary velocity σ/μ (validation.md §1).
TEST(SquarePatch2D, RelaxesToACircleWithSpuriousCurrentsBelowOnePercentOfSigmaOverMu) {
  const CaseConfig config = cases::squarePatch2D(10);
  Simulation sim(config, cases::staticDropInitialState(config));
  const Real before = checks::outlineShape2D(sim).circularity();
  EXPECT_LT(before, 0.75);  // a square: 1/√2 up to the lattice
  sim.advanceTo(8.0);
  const Real dx = config.numerics.spacing;
  EXPECT_GT(checks::outlineShape2D(sim).circularity(), 1.0 - 0.5 * dx / 1.0);
  const Real capillaryVelocity = config.fluid.surfaceTension / config.fluid.viscosity;
  EXPECT_LT(sim.stats().maxSpeed, 0.01 * capillaryVelocity);
}

}  // namespace
}  // namespace sph
