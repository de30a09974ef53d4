// The accumulator on frame sequences with known answers: β(t) of a growing then receding disc,
// a rebound, a wet-wall crown below and above the 0.1 D0 threshold, prompt and crown splash,
// the splashed mass fraction, energies, and bad settings.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/core/error.hpp"
#include "sph/diagnostics/impact_outcome.hpp"
#include "synthetic_clouds.hpp"

namespace sph::diagnostics {
namespace {

using testing::Cloud;
constexpr Real kDx = 1.0e-4;
constexpr Real kD0 = 20 * kDx;
constexpr Real kU = 2.0;  // t* = t U / D0 = 1000 t

ImpactGeometry geometry(Real hf = 0.0) {
  ImpactGeometry g;
  g.dx = kDx;
  g.d0 = kD0;
  g.impactSpeed = kU;
  g.filmThickness = hf;
  return g;
}

OutcomeSettings maxRule() {
  OutcomeSettings s;
  s.contactQuantile = 1.0;
  return s;
}

Real tOfStar(Real tStar) { return tStar * kD0 / kU; }

TEST(ImpactOutcome, SpreadingDiscGivesBetaOfTimeAndItsMaximumAndDeposition) {
  for (const Dimension dim : {Dimension::Two, Dimension::Three}) {
    ImpactOutcomeAccumulator acc(geometry(), maxRule());
    const std::vector<int> radiusInDx{5, 12, 18, 21, 19, 16};
    for (std::size_t k = 0; k < radiusInDx.size(); ++k) {
      Cloud c(dim, kDx);
      c.disc(Vec3::Zero(), radiusInDx[k] * kDx, 0.5 * kDx);
      c.disc(Vec3::Zero(), 4 * kDx, 1.5 * kDx);
      const FrameOutcome& f = acc.addFrame(tOfStar(0.5 * static_cast<Real>(k)), c.view());
      // 2-D: the maximum |x − x0| (exact); 3-D: the coverage front, within Δx on D_c.
      EXPECT_NEAR(f.beta, 2.0 * radiusInDx[k] * kDx / kD0, dim == Dimension::Two ? 1e-9 : kDx / kD0);
      EXPECT_NEAR(f.timeStar, 0.5 * static_cast<Real>(k), 1e-12);
      EXPECT_TRUE(f.mainTouchesWall);
    }
    const ImpactSummary s = acc.summary();
    EXPECT_EQ(s.frames, radiusInDx.size());
    EXPECT_NEAR(s.betaMax, 2.1, dim == Dimension::Two ? 1e-9 : kDx / kD0);
    EXPECT_NEAR(s.betaMaxTimeStar, 1.5, 1e-12);
    EXPECT_NEAR(s.betaMaxTime, tOfStar(1.5), 1e-15);
    EXPECT_TRUE(s.betaMaxReached);
    EXPECT_EQ(s.regime, Regime::Deposition);
    EXPECT_EQ(regimeName(s.regime), "deposition");
    EXPECT_EQ(s.dropletsCounted, 0u);
    EXPECT_FALSE(s.reboundTime);
  }
}

TEST(ImpactOutcome, BetaStillGrowingAtTheLastFrameIsFlaggedAsNotReached) {
  ImpactOutcomeAccumulator acc(geometry(), maxRule());
  for (int k = 1; k <= 3; ++k) {
    Cloud c(Dimension::Three, kDx);
    c.disc(Vec3::Zero(), 5.0 * k * kDx, 0.5 * kDx);
    acc.addFrame(tOfStar(0.1 * k), c.view());
  }
  EXPECT_FALSE(acc.summary().betaMaxReached);
}

TEST(ImpactOutcome, MainBodyLeavingTheWallAfterContactIsAReboundWithItsVerticalVelocity) {
  ImpactOutcomeAccumulator acc(geometry());
  const std::vector<Real> bottomInDx{6.0, 3.0, 0.5, 0.5, 4.0, 9.0};  // approach, contact, lift-off
  const std::vector<Real> vz{-2.0, -2.0, -0.5, 0.1, 0.3, 0.25};
  for (std::size_t k = 0; k < bottomInDx.size(); ++k) {
    Cloud c(Dimension::Three, kDx);
    c.blob(Vec3(0, 0, (bottomInDx[k] + 6.0) * kDx), 6 * kDx, Vec3(0, 0, vz[k]));
    acc.addFrame(static_cast<Real>(k) * 1e-4, c.view());
    // Before contact the drop is off the wall too; that is not a rebound.
    if (k < 2) {
      EXPECT_FALSE(acc.summary().reboundTime);
    }
  }
  const ImpactSummary s = acc.summary();
  EXPECT_TRUE(s.touchedWall);
  ASSERT_TRUE(s.reboundTime);
  EXPECT_DOUBLE_EQ(*s.reboundTime, 4e-4);
  EXPECT_NEAR(*s.reboundVelocity, 0.3, 1e-12);
  EXPECT_EQ(s.regime, Regime::Rebound);
  EXPECT_EQ(acc.series()[4].contactDiameter, 0.0);
  EXPECT_NEAR(s.massError, 0.0, 1e-14);  // the same blob in every frame
}

// A film of thickness hf with a cylindrical crown wall at radius R, top at hf + Hc.
Cloud crownFrame(Real hf, Real R, Real Hc) {
  Cloud c(Dimension::Three, kDx);
  c.film(35 * kDx, hf);
  c.shell(R, 0.0, hf + 0.5 * kDx, hf + Hc);
  return c;
}

TEST(ImpactOutcome, WetWallCrownAboveATenthOfD0IsACrownWithItsMaximumAndTime) {
  const Real hf = 2 * kDx;
  ImpactOutcomeAccumulator acc(geometry(hf));
  const std::vector<Real> heightInDx{1.5, 2.5, 4.5, 3.5};  // 0.1 D0 = 2 dx
  for (std::size_t k = 0; k < heightInDx.size(); ++k) {
    const FrameOutcome& f = acc.addFrame(tOfStar(0.2 + 0.3 * static_cast<Real>(k)),
                                         crownFrame(hf, (12.0 + 3.0 * static_cast<Real>(k)) * kDx,
                                                    heightInDx[k] * kDx).view());
    ASSERT_TRUE(f.crown);
    EXPECT_NEAR(f.crown->height, heightInDx[k] * kDx, 1e-12);
    EXPECT_NEAR(f.crown->topDiameter, 2.0 * (12.0 + 3.0 * static_cast<Real>(k)) * kDx, 1e-9 * kDx);
    EXPECT_TRUE(std::isnan(f.beta));  // no spread factor on a film: the main body is film + drop
  }
  const ImpactSummary s = acc.summary();
  EXPECT_TRUE(std::isnan(s.betaMax));
  EXPECT_FALSE(s.betaMaxReached);
  EXPECT_NEAR(s.crownHeightMax, 4.5 * kDx, 1e-12);
  EXPECT_NEAR(s.crownHeightMaxTimeStar, 0.8, 1e-12);
  EXPECT_TRUE(s.crownFormed);
  EXPECT_EQ(s.regime, Regime::Crown);
  EXPECT_EQ(regimeName(s.regime), "crown");
}

TEST(ImpactOutcome, ADryWallHasNoCrownOutcomes) {
  // The crown frame's shell on a dry wall: a rim, not a crown (outcomes.md defines the crown
  // above a film only), so the frame has no crown and the summary's crown fields are NaN.
  ImpactOutcomeAccumulator acc(geometry(0.0));
  const FrameOutcome& f = acc.addFrame(tOfStar(0.5), crownFrame(0.0, 12 * kDx, 4.5 * kDx).view());
  EXPECT_FALSE(f.crown);
  const ImpactSummary s = acc.summary();
  EXPECT_TRUE(std::isnan(s.crownHeightMax));
  EXPECT_TRUE(std::isnan(s.crownHeightMaxTimeStar));
  EXPECT_FALSE(s.crownFormed);
}

TEST(ImpactOutcome, WetWallCrownBelowATenthOfD0IsDeposition) {
  const Real hf = 2 * kDx;
  ImpactOutcomeAccumulator acc(geometry(hf));
  acc.addFrame(tOfStar(0.5), crownFrame(hf, 12 * kDx, 1.5 * kDx).view());
  const ImpactSummary s = acc.summary();
  EXPECT_NEAR(s.crownHeightMax, 1.5 * kDx, 1e-12);
  EXPECT_FALSE(s.crownFormed);
  EXPECT_EQ(s.regime, Regime::Deposition);
}

class SplashTiming : public ::testing::TestWithParam<std::pair<Real, SplashKind>> {};

TEST_P(SplashTiming, ADetachedDropletMakesASplashPromptOrCrownByItsTime) {
  const auto [detachStar, kind] = GetParam();
  const Real hf = 2 * kDx;
  ImpactOutcomeAccumulator acc(geometry(hf));
  const Real mp = testing::kRho * kDx * kDx * kDx;
  std::size_t dropParticles = 0;
  for (int k = 0; k < 5; ++k) {
    const Real tStar = 0.2 * k;
    Cloud c(Dimension::Three, kDx);
    if (k == 0) {  // before contact: the film, and the drop in the air (a detached body, not a droplet)
      c.film(35 * kDx, hf);
      dropParticles = c.blob(Vec3(0, 0, 20 * kDx), 4 * kDx, Vec3(0, 0, -kU));
    } else {  // the drop has become the crown wall (drop-origin liquid in the main body)
      c = crownFrame(hf, 14 * kDx, 6.5 * kDx);
    }
    if (tStar >= detachStar - 1e-12) {  // a droplet of 6 drop and 10 film particles
      for (int p = 0; p < 16; ++p) {
        c.add(Vec3(20 * kDx + p * kDx, 0, 20 * kDx), Vec3(1.0, 0, 1.0),
              p < 6 ? LiquidOrigin::Drop : LiquidOrigin::Film);
      }
    }
    const FrameOutcome& f = acc.addFrame(tOfStar(tStar), c.view());
    EXPECT_EQ(f.afterContact, k > 0);
    EXPECT_EQ(f.droplets.droplets.size(), tStar >= detachStar - 1e-12 ? 1u : 0u) << "frame " << k;
  }
  const ImpactSummary s = acc.summary();
  EXPECT_EQ(s.dropletsCounted, 1u);
  ASSERT_TRUE(s.firstDetachmentTime);
  EXPECT_NEAR(*s.firstDetachmentTime * kU / kD0, detachStar, 1e-9);
  ASSERT_TRUE(s.contactTime);
  EXPECT_NEAR(*s.contactTime * kU / kD0, 0.2, 1e-12);
  EXPECT_EQ(s.regime, Regime::Splash);
  EXPECT_EQ(regimeName(s.regime), "splash");
  EXPECT_EQ(s.splashKind, kind);
  ASSERT_EQ(s.finalDroplets.droplets.size(), 1u);
  EXPECT_NEAR(s.finalDroplets.splashedDropMass, 6 * mp, 1e-12 * mp);
  EXPECT_NEAR(s.finalDroplets.splashedFilmMass, 10 * mp, 1e-12 * mp);
  EXPECT_NEAR(s.dropMass, static_cast<Real>(dropParticles) * mp, 1e-12 * mp);
  EXPECT_NEAR(s.splashedMassFraction, 16 * mp / s.dropMass, 1e-12);
  EXPECT_NEAR(s.finalStatistics.meanNormalSpeed, 1.0, 1e-12);
  EXPECT_NEAR(s.finalStatistics.d10, std::cbrt(6.0 * 16 * kDx * kDx * kDx / kPi), 1e-12 * kDx);
}

INSTANTIATE_TEST_SUITE_P(PromptAndCrown, SplashTiming,
                         ::testing::Values(std::pair<Real, SplashKind>{0.2, SplashKind::Prompt},
                                           std::pair<Real, SplashKind>{0.6, SplashKind::Crown}));

// The state a case checkpoint saves (sph-batch): an accumulator restored from it after frame 2
// goes on exactly as the original over frames 3 and 4. The droplet detaches at frame 2, so the
// restored tracker must know its particles to count it once (a fresh tracker would count it again).
TEST(ImpactOutcome, AnAccumulatorRestoredFromItsStateContinuesExactlyAsTheOriginal) {
  const Real hf = 2 * kDx;
  auto frame = [&](int k) {
    Cloud c(Dimension::Three, kDx);
    if (k == 0) {
      c.film(35 * kDx, hf);
      c.blob(Vec3(0, 0, 20 * kDx), 4 * kDx, Vec3(0, 0, -kU));
    } else {
      c = crownFrame(hf, 14 * kDx, 6.5 * kDx);  // the same particles (ids) in every frame
    }
    if (k >= 2) {  // a droplet rising from frame 2 on
      for (int p = 0; p < 16; ++p) {
        c.add(Vec3(20 * kDx + p * kDx, 0, (20.0 + 2 * k) * kDx), Vec3(1.0, 0, 1.0),
              p < 6 ? LiquidOrigin::Drop : LiquidOrigin::Film);
      }
    }
    return c;
  };
  ImpactOutcomeAccumulator original(geometry(hf));
  for (int k = 0; k <= 2; ++k) original.addFrame(tOfStar(0.2 * k), frame(k).view());
  ImpactOutcomeAccumulator restored = ImpactOutcomeAccumulator::restore(geometry(hf), OutcomeSettings{}, original.state());
  for (int k = 3; k <= 4; ++k) {
    const FrameOutcome& a = original.addFrame(tOfStar(0.2 * k), frame(k).view());
    const FrameOutcome& b = restored.addFrame(tOfStar(0.2 * k), frame(k).view());
    EXPECT_EQ(a.dropletsCounted, b.dropletsCounted) << "frame " << k;
    EXPECT_EQ(a.crown->height, b.crown->height);
  }
  const ImpactSummary a = original.summary(), b = restored.summary();
  EXPECT_EQ(a.frames, 5u);
  EXPECT_EQ(b.frames, 5u);
  EXPECT_EQ(a.dropletsCounted, 1u);
  EXPECT_EQ(b.dropletsCounted, 1u);
  EXPECT_EQ(a.firstDetachmentTime, b.firstDetachmentTime);
  EXPECT_EQ(a.contactTime, b.contactTime);
  EXPECT_EQ(a.crownHeightMax, b.crownHeightMax);
  EXPECT_EQ(a.dropMass, b.dropMass);
  EXPECT_EQ(a.splashedMassFraction, b.splashedMassFraction);
  EXPECT_EQ(a.regime, b.regime);
  EXPECT_EQ(a.splashKind, b.splashKind);
  ASSERT_EQ(original.tracker().droplets().size(), restored.tracker().droplets().size());
  EXPECT_EQ(original.tracker().droplets()[0].lastSeenTime, restored.tracker().droplets()[0].lastSeenTime);
  // A state from other settings is refused, naming the setting.
  OutcomeSettings other;
  other.trackerOverlapFraction = 0.25;
  EXPECT_THROW(ImpactOutcomeAccumulator::restore(geometry(hf), other, original.state()), ConfigError);
}

TEST(Energies, AreTheKineticAndPotentialEnergiesOfTheLiquidOnly) {
  Cloud c(Dimension::Three, kDx);
  c.add(Vec3(0, 0, 0.002), Vec3(3, 0, 4));
  c.add(Vec3(0, 0, 0.001), Vec3(0, 1, 0));
  c.add(Vec3(0, 0, 0.010), Vec3(9, 9, 9), LiquidOrigin::Drop, ParticleKind::Wall);
  ImpactGeometry g = geometry();
  g.wallHeight = -0.001;
  OutcomeSettings s;
  s.gravity = 10.0;
  const Energies e = liquidEnergies(c.view(), g, s);
  const Real mp = c.particleMass();
  EXPECT_NEAR(e.kinetic, 0.5 * mp * 25.0 + 0.5 * mp * 1.0, 1e-12 * mp);
  EXPECT_NEAR(e.potential, mp * 10.0 * 0.003 + mp * 10.0 * 0.002, 1e-12 * mp);
  EXPECT_NEAR(e.liquidMass, 2 * mp, 1e-15 * mp);
}

TEST(ImpactOutcome, BadGeometrySettingsAndFrameOrderGiveConfigErrorsNamingTheField) {
  auto pathOf = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const ConfigError& e) {
      return e.path();
    }
    return "no error";
  };
  ImpactGeometry g = geometry();
  g.dx = 0.0;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(g); }), "/outcomes/geometry/dx");
  g = geometry(-1e-4);
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(g); }), "/outcomes/geometry/film_thickness");
  OutcomeSettings s;
  s.contactQuantile = 0.0;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(geometry(), s); }), "/outcomes/contact_quantile");
  s = OutcomeSettings{};
  s.contactCoverage = 1.5;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(geometry(), s); }), "/outcomes/contact_coverage");
  s = OutcomeSettings{};
  s.lamellaBinFactor = 0.0;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(geometry(), s); }), "/outcomes/lamella_bin_factor");
  s = OutcomeSettings{};
  s.lamellaLayerFactor = -1.0;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(geometry(), s); }), "/outcomes/lamella_layer_factor");
  s = OutcomeSettings{};
  s.lamellaSearchFrom = 1.0;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(geometry(), s); }), "/outcomes/lamella_search_from");
  s = OutcomeSettings{};
  s.minDropletParticles = 0;
  EXPECT_EQ(pathOf([&] { ImpactOutcomeAccumulator a(geometry(), s); }), "/outcomes/min_droplet_particles");
  ImpactOutcomeAccumulator acc(geometry());
  Cloud c(Dimension::Three, kDx);
  c.disc(Vec3::Zero(), 5 * kDx, 0.5 * kDx);
  acc.addFrame(1.0, c.view());
  EXPECT_EQ(pathOf([&] { acc.addFrame(0.5, c.view()); }), "/outcomes/time");
  EXPECT_EQ(acc.series().size(), 1u);  // the rejected frame left nothing behind
}

}  // namespace
}  // namespace sph::diagnostics
