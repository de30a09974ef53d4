// Coarse drop impacts against published numbers and a saved answer (issue 4; validation.md §3–4).
#include <gtest/gtest.h>

#include "sph/core/error.hpp"
#include "sph/diagnostics/outcome_series.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"
#include "saved_answer.hpp"
#include "single_thread.hpp"

namespace {

using sph::Dimension;
using sph::ImpactSpec;
using sph::Real;

struct ImpactRun {
  sph::ImpactCase impact;
  sph::diagnostics::ImpactOutcomeAccumulator outcome;
};

ImpactRun runCase(const ImpactSpec& spec) {
  sph::ImpactCase c = sph::buildImpactCase(spec);
  sph::diagnostics::ImpactOutcomeAccumulator acc(c.geometry, c.settings);
  (void)sph::runImpact(c, acc);
  return ImpactRun{std::move(c), std::move(acc)};
}

/// The 2-D dry-wall case of the saved answer: water, D = 2 mm, U = 2 m/s, θ = 90°, D/Δx = 20.
ImpactSpec dryWall2D() {
  ImpactSpec s;
  s.name = "dry-wall-2d";
  s.dimension = Dimension::Two;
  s.diameter = 2.0e-3;
  s.speed = 2.0;
  s.resolution = 20;
  s.endTimeStar = 1.0;
  s.outputIntervalStar = 0.1;
  return s;
}

// β(t*) and H_apex(t*) of the coarse 2-D dry-wall impact against the saved answer
// (tests/apps/data/dry_wall_2d_answer.csv, written by this test with SPH_WRITE_ANSWERS=1;
// tolerances in saved_answer.hpp: β moves by > 0.1 by t* = 1 under another physics term or
// wall treatment).
TEST(DryWallImpact2D, SpreadAndApexHistoryMatchTheSavedAnswer) {
  const ImpactRun run = runCase(dryWall2D());
  sph::testing::expectSavedAnswer(
      run.outcome, Dimension::Two, run.impact.spacing, SPH_IMPACT_TEST_DATA "/dry_wall_2d_answer.csv",
      "2-D dry-wall impact: water, D = 2 mm, U = 2 m/s, theta = 90 deg, D/dx = 20 (tests/apps/impact_physics_test.cpp)",
      1.0);
  // And the physics it encodes: the drop spreads (β grows past 2 by t* = 1) and flattens.
  const auto beta = sph::testing::seriesColumn(run.outcome, Dimension::Two, "beta");
  const auto apex = sph::testing::seriesColumn(run.outcome, Dimension::Two, "H_apex");
  EXPECT_GT(beta.back(), 2.0);
  EXPECT_LT(apex.back(), 0.6 * run.impact.effectiveDiameter);
}

// Wet wall, above the splash threshold of Cossali et al. (1997): water, D = 2 mm, U = 3 m/s
// on h_f = 0.2 mm (δ = 0.1), K = 2668 > K_c = 2306. A crown must form: H_c,max > 0.1 D0
// (outcomes.md, "Regimes"), rising above the film, with a base wider than the drop. At
// D/Δx = 50 the film is 5 layers, the least the pair force's range H = 5 Δx allows.
TEST(WetWallImpact2D, AboveTheCossaliThresholdACrownForms) {
  ImpactSpec s = dryWall2D();
  s.name = "wet-wall-2d";
  s.speed = 3.0;
  s.resolution = 50;
  s.filmThickness = 2.0e-4;
  s.endTimeStar = 1.0;
  const ImpactRun run = runCase(s);
  ASSERT_GT(run.impact.groups.k, sph::cossaliSplashThreshold(run.impact.groups.delta));
  const sph::diagnostics::ImpactSummary sum = run.outcome.summary();
  EXPECT_TRUE(sum.crownFormed);
  EXPECT_GT(sum.crownHeightMax, 0.1 * run.impact.effectiveDiameter);
  EXPECT_NE(sum.regime, sph::diagnostics::Regime::Deposition);
  const auto& last = run.outcome.series().back();
  ASSERT_TRUE(last.crown.has_value());
  ASSERT_TRUE(last.crown->baseDiameter.has_value());
  EXPECT_GT(*last.crown->baseDiameter, run.impact.effectiveDiameter);
  // The domain rule keeps the crown away from the periodic sides: its base stays more than
  // one D0 inside the half-width.
  EXPECT_LT(0.5 * *last.crown->baseDiameter, run.impact.halfWidth - run.impact.effectiveDiameter);
}

}  // namespace
