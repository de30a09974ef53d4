// Mirror symmetry (ImpactSpec::mirrorSymmetry): a quarter (3-D) or half (2-D, 3-D oblique)
// of an impact plus its mirror images gives the outcomes of the whole-domain run (issue 6).
//
// The two runs are the same discrete flow: the whole-domain lattice is symmetric, and a ghost
// sees exactly the neighbourhood its source's image has in the full run. They differ only in
// the order of floating-point sums (a ghost's neighbours are listed in another order than the
// full run's), which measured 1e-15 (3-D) to 1e-9 (2-D, t* = 2) relative in β_max and H_c,max.
// Tolerance: 1e-6 of each column's largest magnitude, per frame — five orders of magnitude
// above that round-off and far below any physical difference (one particle more or less in
// the contact line moves β by Δx/D0 = 0.05–0.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sph/diagnostics/outcome_series.hpp"
#include "sph/simulation/impact_case.hpp"
#include "single_thread.hpp"

namespace {

using sph::Dimension;
using sph::ImpactSpec;
using sph::Real;

std::vector<sph::diagnostics::FrameOutcome> run(ImpactSpec spec, bool mirror) {
  spec.mirrorSymmetry = mirror;
  const sph::ImpactCase c = sph::buildImpactCase(spec);
  sph::diagnostics::ImpactOutcomeAccumulator acc(c.geometry, c.settings);
  (void)sph::runImpact(c, acc);
  return acc.series();
}

void expectSameSeries(const ImpactSpec& spec) {
  const auto full = sph::diagnostics::seriesColumns(run(spec, false), spec.dimension);
  const auto half = sph::diagnostics::seriesColumns(run(spec, true), spec.dimension);
  ASSERT_EQ(full.size(), half.size());
  for (std::size_t c = 0; c < full.size(); ++c) {
    const auto& a = full[c].values;
    const auto& b = half[c].values;
    ASSERT_EQ(a.size(), b.size()) << full[c].name;
    Real scale = 0.0;
    for (const Real v : a) {
      if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
    }
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (std::isnan(a[k])) {
        EXPECT_TRUE(std::isnan(b[k])) << full[c].name << " frame " << k;
        continue;
      }
      EXPECT_NEAR(b[k], a[k], 1e-6 * scale) << full[c].name << " frame " << k;
    }
  }
}

ImpactSpec water2D() {
  ImpactSpec s;
  s.dimension = Dimension::Two;
  s.diameter = 2.0e-3;
  s.speed = 2.0;
  s.resolution = 20;
  s.endTimeStar = 1.0;
  s.outputIntervalStar = 0.1;
  return s;
}

// 3-D without surface tension, so D/Δx = 10 is allowed (the pair force's calibration needs 16).
ImpactSpec inviscidTension3D() {
  ImpactSpec s;
  s.dimension = Dimension::Three;
  s.diameter = 2.0e-3;
  s.speed = 2.0;
  s.liquid.surfaceTension = 0.0;
  s.resolution = 10;
  s.endTimeStar = 1.0;
  s.outputIntervalStar = 0.1;
  return s;
}

TEST(MirrorSymmetry, HalfOfA2DDryImpactGivesTheWholeImpact) { expectSameSeries(water2D()); }

TEST(MirrorSymmetry, HalfOfA2DWetImpactGivesTheWholeImpact) {
  ImpactSpec s = water2D();
  s.speed = 3.0;
  s.filmThickness = 5.0e-4;  // 5 layers: the least the pair force's range allows
  expectSameSeries(s);
}

TEST(MirrorSymmetry, QuarterOfA3DImpactGivesTheWholeImpact) { expectSameSeries(inviscidTension3D()); }

TEST(MirrorSymmetry, HalfOfAn3DObliqueImpactGivesTheWholeImpact) {
  ImpactSpec s = inviscidTension3D();
  s.impactAngle = 30.0 * sph::kPi / 180.0;
  s.endTimeStar = 0.6;
  expectSameSeries(s);
}

}  // namespace
