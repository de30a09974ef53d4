// The time-series columns (names, units, NaN where a definition does not apply) and the
// crown radius law recovered exactly from crowns whose base follows it.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/diagnostics/outcome_series.hpp"
#include "synthetic_clouds.hpp"

namespace sph::diagnostics {
namespace {

using testing::Cloud;
constexpr Real kDx = 1.0e-4;
constexpr Real kD0 = 20 * kDx;

ImpactGeometry wetGeometry(Real hf) {
  ImpactGeometry g;
  g.dx = kDx;
  g.d0 = kD0;
  g.impactSpeed = 1.0;
  g.filmThickness = hf;
  return g;
}

TEST(SeriesColumns, HaveTheDocumentedNamesUnitsAndNaNWhereADefinitionDoesNotApply) {
  std::vector<FrameOutcome> series(2);
  series[0].time = 0.1;
  series[0].energies.liquidMass = 2.0;
  series[1].time = 0.2;
  series[1].beta = 1.5;
  series[1].apexHeight = 3e-4;
  series[1].crown = Crown{4e-4, 5e-3, std::nullopt, 10, std::nullopt};
  series[1].energies.liquidMass = 2.02;
  series[1].dropletsCounted = 3;
  series[1].droplets.deposited = 2;
  const auto cols = seriesColumns(series, Dimension::Three);
  ASSERT_EQ(cols.size(), 21u);
  EXPECT_EQ(cols[0].name, "t");
  EXPECT_EQ(cols[0].unit, "s");
  EXPECT_EQ(cols[2].name, "beta");
  EXPECT_EQ(cols[5].name, "H_c");
  EXPECT_EQ(cols[13].name, "N_deposited");
  EXPECT_DOUBLE_EQ(cols[13].values[1], 2.0);
  EXPECT_EQ(cols[17].name, "E_k");
  EXPECT_EQ(cols[17].unit, "J");
  EXPECT_EQ(seriesColumns(series, Dimension::Two)[17].unit, "J/m");
  for (const auto& c : cols) EXPECT_EQ(c.values.size(), 2u) << c.name;
  EXPECT_TRUE(std::isnan(cols[4].values[0]));   // no apex in frame 0
  EXPECT_DOUBLE_EQ(cols[4].values[1], 3e-4);
  EXPECT_TRUE(std::isnan(cols[5].values[0]));   // no crown in frame 0
  EXPECT_DOUBLE_EQ(cols[6].values[1], 5e-3);
  EXPECT_TRUE(std::isnan(cols[7].values[1]));   // crown without a base
  EXPECT_EQ(cols[8].name, "D_lamella");
  EXPECT_TRUE(std::isnan(cols[8].values[1]));   // nor a lamella's edge
  EXPECT_DOUBLE_EQ(cols[11].values[1], 3.0);
  EXPECT_NEAR(cols[20].values[1], 0.01, 1e-12);
}

TEST(SummaryFields, NameEveryNumberOfTheSummaryWithNaNForWhatDidNotHappen) {
  ImpactSummary s;
  s.frames = 7;
  s.betaMax = 2.5;
  s.reboundTime = 1e-3;
  s.finalStatistics.d32 = 4e-5;
  s.finalDroplets.deposited = 1;
  s.finalDroplets.depositedMass = 2e-6;
  const auto fields = summaryFields(s, Dimension::Three);
  ASSERT_EQ(fields.size(), 29u);
  auto find = [&](const std::string& name) {
    for (const auto& f : fields) {
      if (f.name == name) return f;
    }
    ADD_FAILURE() << "no field " << name;
    return SummaryField{};
  };
  EXPECT_DOUBLE_EQ(find("frames").value, 7.0);
  EXPECT_DOUBLE_EQ(find("N_deposited").value, 1.0);
  EXPECT_DOUBLE_EQ(find("m_deposited").value, 2e-6);
  EXPECT_EQ(find("m_deposited").unit, "kg");
  EXPECT_DOUBLE_EQ(find("beta_max").value, 2.5);
  EXPECT_DOUBLE_EQ(find("t_rebound").value, 1e-3);
  EXPECT_EQ(find("t_rebound").unit, "s");
  EXPECT_TRUE(std::isnan(find("v_rebound").value));
  EXPECT_TRUE(std::isnan(find("t_first_detachment").value));
  EXPECT_DOUBLE_EQ(find("d32").value, 4e-5);
  for (const char* name : {"t_star_max", "H_c_max", "t_star_H_max", "N_s", "v_n_mean", "v_t_mean"}) {
    EXPECT_EQ(find(name).name, name);  // the columns docs/impact_model.md reads
  }
  EXPECT_EQ(summaryFields(s, Dimension::Two)[18].name, "m_s");
  EXPECT_EQ(summaryFields(s, Dimension::Two)[18].unit, "kg/m");
  EXPECT_EQ(summaryFields(s, Dimension::Two)[17].unit, "kg/m");  // m_deposited
  EXPECT_EQ(regimeName(Regime::Rebound), "rebound");
  EXPECT_EQ(splashKindName(SplashKind::Prompt), "prompt");
}

TEST(CrownRadiusLaw, IsRecoveredExactlyFromCrownsWhoseBaseFollowsIt) {
  const Real hf = 2 * kDx, C = 1.1, t0 = 0.05;
  ImpactOutcomeAccumulator acc(wetGeometry(hf));
  for (const Real tStar : {0.4, 0.7, 1.0, 1.3}) {
    const Real R = kD0 * C * std::sqrt(tStar - t0);
    Cloud c(Dimension::Three, kDx);
    c.film(35 * kDx, hf);
    c.shell(R, 0.0, hf + 0.5 * kDx, hf + 5.5 * kDx);
    acc.addFrame(tStar * kD0 / 1.0, c.view());
  }
  const auto law = fitCrownRadiusLaw(acc.series(), acc.geometry());
  ASSERT_TRUE(law);
  EXPECT_EQ(law->frames, 4u);
  EXPECT_NEAR(law->coefficient, C, 1e-9);
  EXPECT_NEAR(law->t0Star, t0, 1e-9);
  EXPECT_FALSE(fitCrownRadiusLaw(acc.series(), acc.geometry(), 0.9));  // 2 frames left
}

}  // namespace
}  // namespace sph::diagnostics
