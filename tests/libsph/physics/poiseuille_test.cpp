// 2-D Poiseuille flow against the analytic transient series of Morris, Fox & Zhu (1997)
// (validation.md §2: L2 error ≤ 2 % at steady state).
#include <gtest/gtest.h>

#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace sph {
namespace {

// Error of the profile of a channel L/Δx particles across at times t1 < t2.
std::pair<Real, Real> profileErrors(int layers, Real t1, Real t2) {
  Simulation sim(cases::poiseuille2D(layers));
  sim.advanceTo(t1);
  const Real early = checks::poiseuilleProfileError(sim);
  sim.advanceTo(t2);
  return {early, checks::poiseuilleProfileError(sim)};
}

TEST(Poiseuille2D, StartUpAndSteadyProfilesMatchTheSeriesAndConvergeWithResolution) {
  // Steady after ~5 L²/(π² ν) = 0.5 s; the start-up is compared at 0.05 s.
  const auto [coarseEarly, coarseSteady] = profileErrors(20, 0.05, 1.0);
  const auto [fineEarly, fineSteady] = profileErrors(40, 0.05, 1.0);
  std::printf("[ poiseuille ] L2 error at t = 0.05 s / 1 s: L/dx = 20: %.4f / %.4f, L/dx = 40: %.4f / %.4f\n",
              coarseEarly, coarseSteady, fineEarly, fineSteady);
  EXPECT_LT(fineSteady, 0.02);
  EXPECT_LT(coarseSteady, 0.02);
  EXPECT_LT(fineEarly, 0.02);
  EXPECT_LT(fineSteady, coarseSteady);
}

TEST(Poiseuille2D, AnalyticSeriesStartsAtRestAndEndsParabolic) {
  const Real F = 1e-4, nu = 1e-6, L = 1e-3;
  EXPECT_NEAR(checks::poiseuilleVelocity(0.5e-3, 0.0, F, nu, L), 0.0, 1e-9);
  EXPECT_NEAR(checks::poiseuilleVelocity(0.5e-3, 100.0, F, nu, L), F * L * L / (8 * nu), 1e-12);
}

}  // namespace
}  // namespace sph
