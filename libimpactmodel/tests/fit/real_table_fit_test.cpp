// Fitting a real SPH table: the 2-D rows of the solver's default batch (7 cases, committed
// under data/outcomes/default_impacts_2d/). Its data contradict the 3-D correlations
// (β_max ≈ 5, every case splashes), so the fit must fall back to the published correlations
// where that happens, say why (naming the coefficient, its value and the allowed range), and
// never throw.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "impactmodel/core/error.hpp"
#include "impactmodel/fit/fitter.hpp"
#include "impactmodel/io/model_file.hpp"
#include "impactmodel/io/outcome_table.hpp"
#include "impactmodel/model/registry.hpp"
#include "synthetic.hpp"

namespace impactmodel {
namespace {

const std::string kTable = std::string(IM_PROJECT_SOURCE_DIR) + "/data/outcomes/default_impacts_2d/outcomes.json";

fit::FitResult fitDefaultBatch() {
  fit::FitOptions o;
  o.folds = 7;
  return fit::fitDropwallModel({io::readOutcomeTable(kTable)}, o);
}

nlohmann::json submodelReport(const fit::FitResult& r, const std::string& sub) {
  return nlohmann::json::parse(r.spec.fitQualityJson)["submodels"][sub];
}

TEST(RealTableFit, TwoDimensionalDefaultBatchFitsAndBetaMaxFallsBackToLaanNamingTheViolation) {
  fit::FitResult r;
  ASSERT_NO_THROW(r = fitDefaultBatch());
  // Laan's Padé form cannot reach β_max Re^-1/5 ≥ 1 (the planar dry drop at 1 m/s): the
  // unconstrained fit wants A0 < 0.
  const auto j = submodelReport(r, "beta_max");
  EXPECT_FALSE(j["fitted"].get<bool>());
  EXPECT_LT(j["rejected_fit"]["A0"].get<double>(), 0);
  const std::string note = j["note"];
  EXPECT_NE(note.find("constraint violation: beta_max.A0 = -"), std::string::npos) << note;
  EXPECT_NE(note.find("outside its allowed range [0, inf]"), std::string::npos) << note;
  EXPECT_NE(note.find("Laan"), std::string::npos) << note;
  EXPECT_DOUBLE_EQ(r.spec.parameter("beta_max.A0").value, 1.24);  // Laan et al. 2014
  EXPECT_DOUBLE_EQ(r.spec.parameter("beta_max.A1").value, 0.0);
  EXPECT_NE(r.summary.find("beta_max: NOT FITTED"), std::string::npos) << r.summary;
}

TEST(RealTableFit, AllSplashLabelsKeepThePublishedThresholdsAndSayWhereTheDataLie) {
  const fit::FitResult r = fitDefaultBatch();
  const auto wet = submodelReport(r, "splash_threshold_wet");
  EXPECT_FALSE(wet["fitted"].get<bool>());
  EXPECT_NE(wet["note"].get<std::string>().find("this table splashes where the correlation does not"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(r.spec.parameter("splash_threshold_wet.a").value, 2100);  // Cossali et al. 1997
  EXPECT_DOUBLE_EQ(r.spec.parameter("splash_threshold_wet.b").value, 5880);
  EXPECT_DOUBLE_EQ(r.spec.parameter("splash_threshold_wet.c").value, 1.44);
  const auto dry = submodelReport(r, "splash_threshold_dry");
  EXPECT_FALSE(dry["fitted"].get<bool>());
  EXPECT_DOUBLE_EQ(r.spec.parameter("splash_threshold_dry.threshold").value, 57.7);  // Mundo et al. 1995
}

TEST(RealTableFit, CensoredTimesAndSplashRowsWithoutDropletsAreLeftOut) {
  const fit::FitResult r = fitDefaultBatch();
  // Every wet case's t*_Hmax is the end of its run (t* = 2): nothing left to fit.
  const auto th = submodelReport(r, "crown_height_time");
  EXPECT_FALSE(th["fitted"].get<bool>());
  EXPECT_NE(th["note"].get<std::string>().find("4 rows left out: t_star_H_max at the end of the run (censored)"),
            std::string::npos)
      << th["note"];
  // Two planar dry drops splashed (the tracker counted a droplet) but end with none in the
  // air (N_s = 0: what flew landed on the wall): their label and count disagree, so the
  // count's fit leaves them out.
  const auto n = submodelReport(r, "secondary_number");
  EXPECT_NE(n["note"].get<std::string>().find("2 rows labelled splash with N_s = 0"), std::string::npos) << n["note"];
}

TEST(RealTableFit, EveryCoefficientIsInsideItsRangeWithAFiniteStandardError) {
  const fit::FitResult r = fitDefaultBatch();
  for (const auto& [name, sub] : r.spec.submodels)
    for (const auto& c : sub.coefficients) {
      EXPECT_TRUE(std::isfinite(c.value) && std::isfinite(c.stdError)) << name << "." << c.name;
      EXPECT_GE(c.value, c.lower) << name << "." << c.name;
      EXPECT_LE(c.value, c.upper) << name << "." << c.name;
    }
  // The table is small (7 rows < 2 × 5 folds): held-out errors come from leave-one-out.
  const auto q = nlohmann::json::parse(r.spec.fitQualityJson);
  ASSERT_TRUE(q.contains("held_out"));
  EXPECT_EQ(q["held_out"]["method"], "leave-one-out cross-validation (7 folds)");
}

TEST(RealTableFit, ModelSaysItWasFittedOnTwoDimensionalRows) {
  const fit::FitResult r = fitDefaultBatch();
  EXPECT_NE(r.spec.description.find("2-D"), std::string::npos);
  const auto p = nlohmann::json::parse(r.spec.provenanceJson);
  EXPECT_EQ(p["fit"]["dimension"], 2);
}

TEST(RealTableFit, ThreeDimensionalRowsAreFittedAndTwoDimensionalOnesLeftOutWhenBothAreGiven) {
  // A 3-D table dropped in beside the 2-D one (here: the synthetic rows, which carry no
  // dimension column and so count as 3-D) takes over; the 2-D rows are counted, not fitted.
  io::OutcomeTable synthetic;
  synthetic.path = "synthetic";
  for (const auto& row : testing::syntheticRows(testing::syntheticTruth(), 11))
    if (row.caseId.find("-D15-") != std::string::npos) synthetic.rows.push_back(row);
  fit::FitOptions o;
  o.folds = 0;
  const fit::FitResult r = fit::fitDropwallModel({io::readOutcomeTable(kTable), synthetic}, o);
  const auto p = nlohmann::json::parse(r.spec.provenanceJson);
  EXPECT_EQ(p["fit"]["dimension"], 3);
  EXPECT_EQ(p["tables"][0]["rows_used"], 0);
  EXPECT_EQ(p["tables"][0]["rows_left_out_other_dimension"], 7);
  EXPECT_TRUE(submodelReport(r, "beta_max").value("fitted", true));
  EXPECT_NEAR(r.spec.parameter("beta_max.A0").value, 1.30, 0.05);  // the synthetic truth
  // Asking for the 2-D rows only fits those; asking for 3-D rows of a 2-D table is refused.
  o.dimension = 2;
  EXPECT_EQ(nlohmann::json::parse(fit::fitDropwallModel({io::readOutcomeTable(kTable), synthetic}, o).spec.provenanceJson)
                ["fit"]["dimension"],
            2);
  o.dimension = 3;
  EXPECT_THROW(fit::fitDropwallModel({io::readOutcomeTable(kTable)}, o), ConfigError);
}

TEST(RealTableFit, CommittedTwoDimensionalModelLoadsAndPassesItsCheckPoints) {
  const std::string path = std::string(IM_PROJECT_SOURCE_DIR) + "/data/models/dropwall_fit_2d_default_impacts.json";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const ModelSpec spec = io::readModelFile(path);
  EXPECT_EQ(spec.family, "dropwall-fit");
  EXPECT_GE(spec.checkPoints.size(), 10u);
  EXPECT_NO_THROW(verifyCheckPoints(*makeModel(spec)));
  EXPECT_NE(spec.description.find("2-D"), std::string::npos);
  // Its provenance names the committed table by hash: a refit of that table gives it again.
  const auto p = nlohmann::json::parse(spec.provenanceJson);
  EXPECT_EQ(p["tables"][0]["sha256"], io::readOutcomeTable(kTable).sha256);
}

// The model fitted on the validation campaign (bench/validation/campaign_model.py, run by
// bench/validation/run_campaign.sh): its check points, its held-out fifth, and that a refit of
// the table it names (a byte copy beside it) with the hold-out list it records gives it again
// (to 1e-6: another build may round the Levenberg–Marquardt steps differently).
// The level fitted moves up as the campaign runs, so the committed file is found by name:
// data/models/dropwall_fit_campaign_res<L>.json (exactly one).
std::string committedCampaignModel(const std::string& root) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(root + "/data/models")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("dropwall_fit_campaign_res", 0) == 0 && e.path().extension() == ".json") found.push_back(e.path().string());
  }
  EXPECT_EQ(found.size(), 1u) << "expected one data/models/dropwall_fit_campaign_res<L>.json";
  return found.empty() ? std::string() : found.front();
}

TEST(RealTableFit, CommittedCampaignModelPassesItsCheckPointsHoldsOutAFifthAndRefitsToItself) {
  const std::string root = IM_PROJECT_SOURCE_DIR;
  const std::string path = committedCampaignModel(root);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const ModelSpec spec = io::readModelFile(path);
  EXPECT_EQ(spec.family, "dropwall-fit");
  EXPECT_GE(spec.checkPoints.size(), 10u);
  EXPECT_NO_THROW(verifyCheckPoints(*makeModel(spec)));
  EXPECT_NE(spec.description.find("3-D"), std::string::npos);

  const auto prov = nlohmann::json::parse(spec.provenanceJson);
  const std::string table = root + "/" + prov["tables"][0]["path"].get<std::string>();
  ASSERT_TRUE(std::filesystem::exists(table)) << table;
  const io::OutcomeTable t = io::readOutcomeTable(table);
  EXPECT_EQ(prov["tables"][0]["sha256"], t.sha256);
  const auto holdOut = prov["fit"]["hold_out"].get<std::vector<std::string>>();
  EXPECT_GE(5 * holdOut.size(), t.rows.size()) << "fewer than a fifth of " << t.rows.size() << " rows held out";
  for (const auto& id : holdOut)
    EXPECT_TRUE(std::any_of(t.rows.begin(), t.rows.end(), [&](const auto& r) { return r.caseId == id; })) << id;
  // The held-out block counts exactly the held-out cases.
  const auto q = nlohmann::json::parse(spec.fitQualityJson);
  ASSERT_TRUE(q.contains("held_out"));
  EXPECT_EQ(q["held_out"]["method"], "hold-out list");
  int total = 0;
  for (const auto& row : q["held_out"]["regime_confusion"]["matrix"])
    for (const auto& x : row) total += x.get<int>();
  EXPECT_EQ(total, static_cast<int>(holdOut.size()));

  fit::FitOptions o;
  o.folds = 0;
  o.holdOut = holdOut;
  const fit::FitResult refit = fit::fitDropwallModel({t}, o);
  for (const auto& [name, sub] : spec.submodels)
    for (const auto& c : sub.coefficients)
      EXPECT_NEAR(refit.spec.sub(name).at(c.name), c.value, 1e-6 * std::max(1.0, std::abs(c.value)))
          << name << "." << c.name;
}

}  // namespace
}  // namespace impactmodel
