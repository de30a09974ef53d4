// Coarse 3-D dry-wall impact against the β_max correlation of Laan et al. (2014)
// (validation.md §3). Its own program so that ctest -j runs it beside the others. It runs a
// quarter of the drop between mirror planes (impact_symmetry_test shows a quarter gives the
// whole impact; on this case both give β_max = 3.493): ~22 000 particles for t* = 3, a
// couple of minutes on one core instead of 65 000 and 6–9 minutes.
#include <gtest/gtest.h>

#include <cstdio>

#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"
#include "single_thread.hpp"

namespace {

using sph::Dimension;
using sph::ImpactSpec;
using sph::Real;

// Dry wall in 3-D against Laan et al. (2014): water, D = 2 mm, U = 2 m/s (We = 110,
// Re = 3990, β_Laan = 3.24), D/Δx = 16, θ = 90°: β_max within 15 %. Measured 3.493 at
// t* = 2.5 (+7.7 %). Needs the 3-D surface-tension calibration, which buildImpactCase
// checks (a missing one is a ConfigError, i.e. a failure, not a skip). Fragile: at this
// resolution β_max scatters with the wall ratio — 4.41 / 3.49 / 4.32 / 4.97 at λ = 0.44 /
// 0.482 (θ = 90° in the shipped table) / 0.50 / 0.523 (measured 2026-12-16) — so the pass
// holds for the shipped λ, not for its neighbourhood (docs/validation.md §2, Wetting (3-D)).
TEST(DryWallImpact3D, MaxSpreadWithinFifteenPercentOfLaan) {
  ImpactSpec s;
  s.dimension = Dimension::Three;
  s.diameter = 2.0e-3;
  s.speed = 2.0;
  s.resolution = 16;  // D/dx >= 2 x R/dx_min = 16 of the 3-D strength calibration
  s.endTimeStar = 3.0;
  s.outputIntervalStar = 0.1;
  s.mirrorSymmetry = true;
  const sph::ImpactCase c = sph::buildImpactCase(s);
  sph::diagnostics::ImpactOutcomeAccumulator outcome(c.geometry, c.settings);
  (void)sph::runImpact(c, outcome);
  const Real laan = sph::laanMaxSpread(c.groups.we, c.groups.re);
  const sph::diagnostics::ImpactSummary sum = outcome.summary();
  std::printf("beta_max = %.3f at t* = %.2f, Laan %.3f (%+.1f %%)\n", sum.betaMax, sum.betaMaxTimeStar, laan,
              100.0 * (sum.betaMax / laan - 1.0));
  EXPECT_NEAR(sum.betaMax, laan, 0.15 * laan) << "beta_max at t* = " << sum.betaMaxTimeStar;
}

}  // namespace
