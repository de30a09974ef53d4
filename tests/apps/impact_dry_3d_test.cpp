// The coarse 3-D dry-wall impact: water, D = 2 mm, U = 2 m/s (We = 110, Re = 3990), θ = 90°,
// D/Δx = 16, a quarter of the drop between mirror planes (impact_symmetry_test shows a
// quarter gives the whole impact), t* = 3. Its own program so that ctest -j runs it beside
// the others (~20 s a run on one core).
//
// What this resolution does not resolve is β_max (docs/validation.md §3, "Resolution of the
// lamella"). A disc of the drop's volume at spread β is (2/3)(D/Δx)/β² particles thick: one
// layer at Laan's β_max = 3.24. The lamella thins to one particle and tears after t* = 2.2
// (β falls to 1.5 by t* = 2.4 and 1.1 by 2.5), so β_max = 2.70 is where it tore, not where
// spreading stopped. The bench
// study (sph_dry_spread_study, docs/data/dry_spread_3d.csv) follows β_max to D/Δx = 48,
// where it approaches the correlations; that comparison lives there, not here.
//
// What the default suite checks on this case:
// - the history to t* = 2, before the tear, against the saved answer (a regression check:
//   any change to a physics term, the wall or the measures moves it);
// - that β_max follows the wall ratio as little as the physics says: λ = 0.482 → 0.523 moves
//   θ from ≈ 95° to 90°, which changes Pasandideh-Fard's β_max by 1.2 %; asserted < 3 %.
//   The contact-diameter rule of outcome format 1.0 (99th percentile of r) read the lattice
//   spokes and debris of the torn lamella and scattered by ±20 % here (4.41 / 3.49 / 4.32 /
//   4.97 at λ = 0.44 / 0.482 / 0.50 / 0.523).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"
#include "saved_answer.hpp"
#include "single_thread.hpp"

namespace {

using sph::Dimension;
using sph::Real;

struct ImpactRun {
  sph::ImpactCase impact;
  sph::diagnostics::ImpactOutcomeAccumulator outcome;
};

/// The case, with the wall ratio from the wetting table at θ = 90° or, when given, set directly.
ImpactRun dryWall3D(std::optional<Real> wallRatio = std::nullopt) {
  sph::ImpactSpec s;
  s.dimension = Dimension::Three;
  s.diameter = 2.0e-3;
  s.speed = 2.0;
  s.resolution = 16;  // D/dx >= 2 x R/dx_min = 16 of the 3-D strength calibration
  s.endTimeStar = 3.0;
  s.outputIntervalStar = 0.1;
  s.mirrorSymmetry = true;
  sph::ImpactCase c = sph::buildImpactCase(s);
  if (wallRatio) {
    for (auto& wall : c.config.geometry.walls) wall.wallRatioOverride = *wallRatio;
  }
  sph::diagnostics::ImpactOutcomeAccumulator acc(c.geometry, c.settings);
  (void)sph::runImpact(c, acc);
  return ImpactRun{std::move(c), std::move(acc)};
}

TEST(DryWallImpact3D, SpreadAndApexHistoryToTheTearMatchTheSavedAnswer) {
  const ImpactRun run = dryWall3D();
  sph::testing::expectSavedAnswer(run.outcome, Dimension::Three, run.impact.spacing,
                                  SPH_IMPACT_TEST_DATA "/dry_wall_3d_answer.csv",
                                  "3-D dry-wall impact: water, D = 2 mm, U = 2 m/s, theta = 90 deg, D/dx = 16, "
                                  "quarter domain (tests/apps/impact_dry_3d_test.cpp)",
                                  2.0);
  // The physics it encodes: the drop spreads past twice its diameter by t* = 2 and flattens
  // to a lamella a few spacings thick on the axis.
  const auto tStar = sph::testing::seriesColumn(run.outcome, Dimension::Three, "t_star");
  const auto beta = sph::testing::seriesColumn(run.outcome, Dimension::Three, "beta");
  const auto apex = sph::testing::seriesColumn(run.outcome, Dimension::Three, "H_apex");
  for (std::size_t k = 0; k < tStar.size(); ++k) {
    if (std::abs(tStar[k] - 2.0) > 1e-6) continue;
    EXPECT_GT(beta[k], 2.0);
    EXPECT_LT(apex[k], 0.25 * run.impact.effectiveDiameter);
  }
}

TEST(DryWallImpact3D, MaxSpreadFollowsTheWallRatioAsLittleAsPasandidehFard) {
  const ImpactRun shipped = dryWall3D(0.482), remeasured = dryWall3D(0.523);
  const Real a = shipped.outcome.summary().betaMax, b = remeasured.outcome.summary().betaMax;
  std::printf("beta_max = %.4f at lambda 0.482, %.4f at 0.523 (%+.2f %%); Laan %.3f\n", a, b,
              100.0 * (b / a - 1.0), sph::laanMaxSpread(shipped.impact.groups.we, shipped.impact.groups.re));
  EXPECT_NEAR(b / a, 1.0, 0.03);
}

}  // namespace
