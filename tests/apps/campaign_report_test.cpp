// The validation campaign's report generator (bench/validation/campaign_report.py, issue 7)
// end to end: a tiny coarse slice through sph-batch and the report, and fixture tables built
// here (with libsph's own correlations) in which one case meets a target and one misses it,
// so the pass/fail the report prints is shown to be computed from the tables.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "impactmodel/correlations/correlations.hpp"
#include "sph/io/checkpoint.hpp"
#include "sph/io/snapshot_writer.hpp"
#include "sph/particles/particle_set.hpp"
#include "sph/simulation/impact_case.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kPython = SPH_PYTHON3;
const std::string kReport = SPH_CAMPAIGN_REPORT;

fs::path workDir(const std::string& name) {
  const fs::path d = fs::path(SPH_CAMPAIGN_WORK_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int run(const std::string& cmd, const fs::path& log) {
  const std::string line = cmd + " > \"" + log.string() + "\" 2>&1";
  const int rc = std::system(line.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The report on `tables` into `out`, the fitted model into out/models, with this build's
/// impact-fit and impact-eval; `options` are passed on (e.g. --sensitivity DIR).
int report(const std::vector<fs::path>& tables, const fs::path& out, const fs::path& log,
           const std::string& options = "") {
  std::string cmd = "\"" + kPython + "\" \"" + kReport + "\"";
  for (const auto& t : tables) cmd += " \"" + t.string() + "\"";
  cmd += " --impact-bin \"" + std::string(SPH_IMPACT_BIN) + "\" --models \"" + (out / "models").string() + "\"";
  return run(cmd + " -o \"" + out.string() + "\" " + options, log);
}

/// The verdict rows of OUT/data/campaign_targets.csv: target, tolerance, resolution, measured,
/// result, note (quoted cells may hold commas).
std::vector<std::vector<std::string>> targets(const fs::path& out) {
  std::ifstream in(out / "data" / "campaign_targets.csv");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else cell += c;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// The result of the first target row whose name starts with `prefix` at resolution `level`.
std::string resultOf(const std::vector<std::vector<std::string>>& t, const std::string& prefix,
                     const std::string& level, std::string* note = nullptr) {
  for (const auto& r : t) {
    if (r.size() >= 6 && r[0].rfind(prefix, 0) == 0 && r[2] == level) {
      if (note) *note = r[5];
      return r[4];
    }
  }
  return "<no row " + prefix + " at " + level + ">";
}

/// The markdown line of a case in a section's per-case table.
std::string caseLine(const std::string& md, const std::string& section, const std::string& caseName) {
  const auto from = md.find(section);
  if (from == std::string::npos) return "<no section " + section + ">";
  const auto at = md.find("| " + caseName + " |", from);
  if (at == std::string::npos) return "<no row " + caseName + ">";
  return md.substr(at, md.find('\n', at) - at);
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

/// One finished water drop on a dry wall, as sph-batch writes it (the columns the report reads).
json dryCase(const std::string& name, double u, double betaFactor, double earlyExponent) {
  const double rho = 998, mu = 1.0e-3, sigma = 0.0728, d0 = 2.0e-3;
  const double we = rho * u * u * d0 / sigma, re = rho * u * d0 / mu;
  const double laan = sph::laanMaxSpread(we, re);
  json ts{{"t_star", json::array()}, {"beta", json::array()}};
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.05 * k;
    // β = 2 t*^n early on, capped at its maximum (betaFactor × Laan).
    ts["t_star"].push_back(t);
    ts["beta"].push_back(std::min(2.0 * std::pow(t, earlyExponent), betaFactor * laan));
  }
  return json{{"case", name}, {"status", "ok"}, {"message", ""}, {"dimension", 3}, {"liquid", "water"},
              {"D", d0}, {"D0", d0}, {"U", u}, {"rho", rho}, {"mu", mu}, {"sigma", sigma}, {"theta_deg", 90.0},
              {"h_f", 0.0}, {"resolution", 16}, {"t_star_end", 3.0}, {"We", we}, {"Re", re},
              {"Oh", mu / std::sqrt(rho * sigma * d0)}, {"K", nullptr}, {"delta", 0.0}, {"beta_laan", laan},
              {"K_cossali", nullptr}, {"regime", "deposition"}, {"beta_max", betaFactor * laan},
              {"beta_max_reached", 1}, {"t_star_max", 2.0}, {"H_c_max", nullptr}, {"N_s_counted", 0},
              {"time_series", ts}};
}

/// One finished drop on a film of δ = 0.1 at Weber number `we` (K from Oh), crown base
/// radius R/D0 = C_YW (t* − 0.1)^½ exactly up to t* = 2.4; splash when K is above `kSplash`.
json wetCase(const std::string& name, const std::string& liquid, double rho, double mu, double sigma, double we,
             double kSplash) {
  const double d0 = 2.0e-3, delta = 0.1;
  const double oh = mu / std::sqrt(rho * sigma * d0);
  const double u = std::sqrt(we * sigma / (rho * d0));
  const double k = we * std::pow(oh, -0.4);
  const double c = sph::yarinWeissCoefficient(delta);
  json ts{{"t_star", json::array()}, {"beta", json::array()}, {"D_base", json::array()}};
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.1 * i;
    ts["t_star"].push_back(t);
    ts["beta"].push_back(8.0);
    // From t* = 2.5 a splashed droplet lies on the film far out and sets the "outermost r"
    // (as in the campaign's wet_U1.5 at D/dx = 16): the report must end the fit there.
    const double r = t >= 2.45 ? 7.0 * d0 : c * d0 * std::sqrt(t - 0.1);
    ts["D_base"].push_back(t > 0.1 ? json(2.0 * r) : json(nullptr));
  }
  const bool splash = k > kSplash;
  return json{{"case", name}, {"status", "ok"}, {"message", ""}, {"dimension", 3}, {"liquid", liquid},
              {"D", d0}, {"D0", d0}, {"U", u}, {"rho", rho}, {"mu", mu}, {"sigma", sigma}, {"theta_deg", 90.0},
              {"h_f", delta * d0}, {"sweep_film_thickness", delta * d0}, {"resolution", 16}, {"t_star_end", 3.0},
              {"We", we}, {"Re", rho * u * d0 / mu}, {"Oh", oh}, {"K", k}, {"delta", delta}, {"beta_laan", nullptr},
              {"K_cossali", sph::cossaliSplashThreshold(delta)}, {"regime", splash ? "splash" : "crown"},
              {"beta_max", 8.0}, {"beta_max_reached", 0}, {"H_c_max", 0.3 * d0 * u}, {"t_star_H_max", 0.5 * u},
              {"N_s_counted", splash ? std::round(k / 500.0) : 0.0}, {"time_series", ts}};
}

/// The level case a 3-D sensitivity study repeats (water at 3.5 m/s; its hash is the level's,
/// so the study's first row is the level's own record).
json studyLevelCase() {
  json c = wetCase("wet_water_U3.5", "water", 998, 1.0e-3, 0.0728, 300.0, 1.0e9);
  c["hash"] = "aaaa";
  c["c0"] = 35.0;
  c["steps"] = 6000;
  return c;
}

void writeTable(const fs::path& dir, const json& cases) {
  fs::create_directories(dir);
  std::ofstream(dir / "outcomes.json") << json{{"format", "sph-batch-outcomes"}, {"format_version", "1.1"},
                                               {"sph_version", "test"}, {"git_commit", "fixture"},
                                               {"cases", cases}}
                                              .dump(1);
}

TEST(CampaignReport, ATinyCoarseSliceRunsThroughSphBatchAndTheReport) {
  const fs::path d = workDir("slice");
  // Two short 2-D impacts without surface tension at D/dx = 10 (seconds): a dry and a wet wall.
  std::ofstream(d / "slice.json") << R"({"format_version": 1, "name": "campaign-slice",
    "base": {"dimension": 2, "symmetry": "mirror", "diameter": 2.0e-3, "resolution": 10,
             "liquid": {"name": "water-no-sigma", "density": 998, "viscosity": 1.0e-3, "surface_tension": 0},
             "end_time_star": 0.4, "output_interval_star": 0.05},
    "cases": [{"name": "dry_U2", "speed": 2.0},
              {"name": "wet_U2", "speed": 2.0, "film_thickness": 4.0e-4, "end_time_star": 0.3}]})";
  std::string batch = SPH_SANITIZER_ENV;  // sanitizer build: Open MPI's leaks suppressed
  batch += "\"";
  batch += SPH_BATCH_EXE;
  batch += "\" \"" + (d / "slice.json").string() + "\" -o \"" + (d / "res10").string() + "\" --threads 1";
  ASSERT_EQ(run(batch, d / "batch.txt"), 0) << slurp(d / "batch.txt");
  // The level asked for and two more that have no table: they must read "not run".
  ASSERT_EQ(report({d / "res10", d / "res24", d / "res32"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  ASSERT_FALSE(md.empty()) << slurp(d / "report.txt");
  for (const char* img : {"campaign_beta_max.png", "campaign_beta_t.png", "campaign_theta.png",
                          "campaign_convergence.png", "campaign_crown_radius.png", "campaign_splash_onset.png",
                          "campaign_crown_height.png", "campaign_secondary.png", "campaign_regime_map.png"}) {
    EXPECT_TRUE(fs::exists(d / "docs" / "img" / img)) << img;
    EXPECT_GT(fs::file_size(d / "docs" / "img" / img), 1000u) << img;
    EXPECT_TRUE(contains(md, std::string("img/") + img)) << img;
  }
  // The page names the commit that made the records (from the rows: table format 1.3).
  const json slice = json::parse(slurp(d / "res10" / "outcomes.json"));
  const std::string commit = slice["cases"][0]["git_commit"].get<std::string>();
  EXPECT_TRUE(contains(md, "records made by commit " + commit + " (2 cases)")) << commit;
  const auto t = targets(d / "docs");
  // The 2-D slice ran at D/dx = 10: its early-time exponent is measured (some result, never "not run").
  const std::string early = resultOf(t, "early-time exponent", "10");
  EXPECT_TRUE(early == "pass" || early == "FAIL") << early;
  EXPECT_TRUE(contains(caseLine(md, "## 2.", "dry_U2"), "| 10 |")) << md;
  // Levels without tables.
  EXPECT_EQ(resultOf(t, "β_max vs Laan", "24"), "not run");
  EXPECT_EQ(resultOf(t, "crown radius exponent", "32"), "not run");
  EXPECT_EQ(resultOf(t, "β_max change", "24/32"), "not run");
  // Section 9: the slice has no surface tension, so nothing to fit; the map of the reference
  // models is still drawn and the page says why there is no fit.
  EXPECT_TRUE(contains(md, "## 9. The impact model fitted on the campaign")) << md;
  EXPECT_TRUE(contains(md, "The fit did not run: no level has a usable row")) << md;
  EXPECT_EQ(resultOf(t, "impact model fitted on the campaign", "–"), "not run");
}

TEST(CampaignReport, PassAndFailAreComputedFromTheTables) {
  const fs::path d = workDir("fixture");
  // Water at U = 2 m/s: β_max 5 % above Laan and β = 2 t*^½ (meets both targets); at 3 m/s
  // 20 % above Laan and β ∝ t*^0.8 (misses both). A pending case and a refused one.
  json dry = json::array({dryCase("dry_U2", 2.0, 1.05, 0.5), dryCase("dry_U3", 3.0, 1.20, 0.8)});
  json pending = dryCase("dry_U4", 4.0, 1.0, 0.5);
  pending["status"] = "pending";
  pending["beta_max"] = nullptr;
  pending["time_series"] = json::object();
  json refused = dryCase("dry_theta150", 2.0, 1.0, 0.5);
  refused["status"] = "invalid";
  refused["theta_deg"] = 150.0;
  refused["message"] = "contact angle 150 deg is outside the calibrated range";
  refused["beta_max"] = nullptr;
  dry.push_back(pending);
  dry.push_back(refused);
  // Films of δ = 0.1: water splashing above K = 2400 (bracket 2156–2480 around K_c = 2313:
  // pass), 50 % glycerol above K = 4000 (bracket 3723–4255, onset 72 % above K_c: FAIL).
  for (double we : {150.0, 200.0, 230.0, 300.0, 400.0}) {
    dry.push_back(wetCase("wet_water_We" + std::to_string(int(we)), "water", 998, 1.0e-3, 0.0728, we, 2400));
  }
  for (double we : {400.0, 600.0, 700.0, 800.0, 1000.0}) {
    dry.push_back(wetCase("wet_g50_We" + std::to_string(int(we)), "glycerol-50", 1126, 6.0e-3, 0.068, we, 4000));
  }
  // Wet cases without an outcome: at D/dx = 16 one refused over a film of its own (too thin for
  // the resolution), at D/dx = 24 one not run (that level's only case).
  json thin = wetCase("wet_water_thin", "water", 998, 1.0e-3, 0.0728, 250.0, 2400);
  thin["status"] = "invalid";
  thin["message"] = "/film_thickness: must hold at least 5 particle layers (the pair force's range)";
  thin["h_f"] = thin["sweep_film_thickness"] = 0.1e-3;
  thin["delta"] = 0.05;
  thin["K_cossali"] = sph::cossaliSplashThreshold(0.05);
  json pendingWet = wetCase("wet_water_pending", "water", 998, 1.0e-3, 0.0728, 250.0, 2400);
  pendingWet["status"] = "pending";
  pendingWet["resolution"] = 24;
  for (json* c : {&thin, &pendingWet}) {
    (*c)["regime"] = (*c)["beta_max"] = (*c)["H_c_max"] = (*c)["t_star_H_max"] = nullptr;
    (*c)["time_series"] = json::object();
  }
  dry.push_back(thin);
  writeTable(d / "res16", dry);
  writeTable(d / "res24", json::array({pendingWet}));
  ASSERT_EQ(report({d / "res16", d / "res24"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const auto t = targets(d / "docs");

  // The crown-radius table has a row for each wet case that ran; the others are counted per
  // level below it, each failure with its message.
  const std::string crown = md.substr(md.find("## 5."), md.find("## 6.") - md.find("## 5."));
  EXPECT_TRUE(contains(crown, "| wet_water_We200 |")) << crown;
  EXPECT_FALSE(contains(crown, "| wet_water_thin |")) << crown;
  EXPECT_FALSE(contains(crown, "| wet_water_pending |")) << crown;
  EXPECT_TRUE(contains(crown, "- D/Δx = 16: 1 failed (invalid): /film_thickness: must hold at least 5 particle "
                              "layers …"))
      << crown;
  EXPECT_TRUE(contains(crown, "- D/Δx = 24: 1 not run (wet_water_pending)")) << crown;

  // Per case: the pass and the miss, with the miss's size.
  EXPECT_TRUE(contains(caseLine(md, "## 1.", "dry_U2"), "| +5.0 % |")) << md;
  EXPECT_TRUE(contains(caseLine(md, "## 1.", "dry_U2"), "| pass |")) << caseLine(md, "## 1.", "dry_U2");
  EXPECT_TRUE(contains(caseLine(md, "## 1.", "dry_U3"), "FAIL (misses ±10 % by 10.0 points)"))
      << caseLine(md, "## 1.", "dry_U3");
  EXPECT_TRUE(contains(caseLine(md, "## 1.", "dry_U4"), "not run")) << caseLine(md, "## 1.", "dry_U4");
  EXPECT_TRUE(contains(caseLine(md, "## 2.", "dry_U2"), "| 0.500 |")) << caseLine(md, "## 2.", "dry_U2");
  EXPECT_TRUE(contains(caseLine(md, "## 2.", "dry_U2"), "| pass |"));
  EXPECT_TRUE(contains(caseLine(md, "## 2.", "dry_U3"), "FAIL (misses by 0.25)")) << caseLine(md, "## 2.", "dry_U3");

  // Per level: one failing case fails the target, and names it.
  std::string note;
  EXPECT_EQ(resultOf(t, "β_max vs Laan", "16", &note), "FAIL");
  EXPECT_TRUE(contains(note, "dry_U3: +20.0 %")) << note;
  EXPECT_EQ(resultOf(t, "early-time exponent", "16"), "FAIL");
  EXPECT_EQ(resultOf(t, "β_max vs Laan", "24"), "not run");
  EXPECT_EQ(resultOf(t, "β_max vs Laan", "32"), "not run");
  // The refused case is a failed row of its own, with the solver's message.
  EXPECT_TRUE(contains(resultOf(t, "case accepted by the solver: dry_theta150", "16"), "failed (invalid): contact angle"));

  // Wet wall: the crown radius follows Yarin–Weiss exactly; the onsets pass and fail.
  EXPECT_EQ(resultOf(t, "crown radius exponent", "16"), "pass");
  // The series was built with libsph's Yarin–Weiss prefactor: the report's own formula gives it back.
  EXPECT_TRUE(contains(caseLine(md, "## 5.", "wet_water_We200"), "| +0.0 % |")) << caseLine(md, "## 5.", "wet_water_We200");
  EXPECT_TRUE(contains(caseLine(md, "## 5.", "wet_water_We200"), "R jumps at 2.50")) << caseLine(md, "## 5.", "wet_water_We200");
  EXPECT_EQ(resultOf(t, "crown radius prefactor", "16"), "pass");
  EXPECT_EQ(resultOf(t, "splash onset K vs Cossali K_c (water, h_f/D = 0.1", "16", &note), "pass") << note;
  EXPECT_EQ(resultOf(t, "splash onset K vs Cossali K_c (glycerol-50", "16", &note), "FAIL") << note;
  EXPECT_TRUE(contains(note, "misses ±15 % by")) << note;
  EXPECT_EQ(resultOf(t, "H_c,max and t*_Hmax rise with U (water, h_f/D = 0.1", "16"), "pass");
  EXPECT_EQ(resultOf(t, "secondary droplets grow with K above K_c (water, h_f/D = 0.1", "16", &note), "pass") << note;
  // Nothing that did not run reads as a pass anywhere.
  int passes = 0, rows = 0;
  for (const auto& r : t) {
    if (r.size() >= 6 && r[2] != "16" && r[2] != "resolution") {
      EXPECT_NE(r[4], "pass") << r[0] << " at " << r[2];
    }
    if (r.size() >= 6 && r[0] != "target") {
      ++rows;
      passes += r[4] == "pass";
    }
  }

  // "At a glance": each target's result per level, the same verdicts as the targets table,
  // a level without a table reading "not run"; the refused case is not a target of its own there.
  EXPECT_TRUE(contains(caseLine(md, "## At a glance", "β_max vs Laan (water, θ = 90°, We 25–450)"),
                       "| ±10 % | FAIL | not run | not run |"))
      << caseLine(md, "## At a glance", "β_max vs Laan (water, θ = 90°, We 25–450)");
  EXPECT_TRUE(contains(caseLine(md, "## At a glance", "crown radius exponent vs Yarin–Weiss ½"),
                       "| ±0.05 | **pass** | not run | not run |"))
      << caseLine(md, "## At a glance", "crown radius exponent vs Yarin–Weiss ½");
  const auto glanceAt = md.find("## At a glance"), targetsAt = md.find("## Targets");
  ASSERT_TRUE(glanceAt != std::string::npos && targetsAt != std::string::npos && glanceAt < targetsAt) << md;
  const std::string glance = md.substr(glanceAt, targetsAt - glanceAt);
  EXPECT_FALSE(contains(glance, "case accepted by the solver")) << glance;
  EXPECT_GT(passes, 0);
  EXPECT_TRUE(contains(glance, std::to_string(passes) + " of " + std::to_string(rows) + " target rows pass."))
      << glance << " (the targets table has " << passes << " passes in " << rows << " rows)";
}

TEST(CampaignReport, ConvergenceJudgesTheTwoFinestLevelsAndLeavesLowerBoundsUndetermined) {
  const fs::path d = workDir("convergence");
  // D/dx = 40 and 48: U = 1 m/s the same β_max at both (converged), U = 2 m/s 6 % apart (a
  // miss), U = 3 m/s within 1 % but still spreading at t*_end at D/dx = 40 (β there is a
  // lower bound, so the change says nothing about β_max).
  const auto level = [&](int resolution, double factorU2, int reachedU3) {
    json cs = json::array({dryCase("dry_U1", 1.0, 1.0, 0.5), dryCase("dry_U2", 2.0, factorU2, 0.5),
                           dryCase("dry_U3", 3.0, resolution == 40 ? 1.0 : 1.01, 0.5)});
    cs[2]["beta_max_reached"] = reachedU3;
    for (auto& c : cs) c["resolution"] = resolution;
    writeTable(d / ("res" + std::to_string(resolution)), cs);
  };
  level(40, 1.0, 0);
  level(48, 1.06, 1);
  ASSERT_EQ(report({d / "res40", d / "res48"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const auto t = targets(d / "docs");
  EXPECT_TRUE(contains(caseLine(md, "## 4.", "dry_U1"), "| +0.0 % | pass |")) << caseLine(md, "## 4.", "dry_U1");
  EXPECT_TRUE(contains(caseLine(md, "## 4.", "dry_U2"), "| +6.0 % | FAIL (misses 3 % by 3.0 points) |"))
      << caseLine(md, "## 4.", "dry_U2");
  const std::string u3 = caseLine(md, "## 4.", "dry_U3");
  EXPECT_TRUE(contains(u3, "| ≥ ")) << u3;  // the lower bound is marked
  EXPECT_TRUE(contains(u3, "| +1.0 % | undetermined (β still growing at t*_end at D/Δx = 40")) << u3;
  // The fixture's records have no wall_guard_corrections column: made before the guard.
  EXPECT_TRUE(contains(caseLine(md, "## 4.", "dry_U1"), " † |")) << caseLine(md, "## 4.", "dry_U1");
  EXPECT_TRUE(contains(md, "†: run before the wall guard existed"));
  std::string note;
  EXPECT_EQ(resultOf(t, "β_max change D/Δx 40→48", "40/48", &note), "FAIL");
  EXPECT_TRUE(contains(note, "dry_U2: +6.0 %")) << note;
  EXPECT_FALSE(contains(note, "dry_U3")) << note;
}

TEST(CampaignReport, ConvergenceSaysWhenTheSpreadingEndedWithTheSheetTearing) {
  const fs::path d = workDir("sheet_tear");
  // β rises linearly to its maximum at t* = 1.5. dry_U1 then stays there (it never recedes
  // faster than a contact line can); dry_U2 tears: β falls to 0.4 β_max in the next frame at
  // D/dx = 40, one slow frame later at 48 (both falls are 60 %; β_max is 6 % apart, a miss); dry_U3 recedes
  // by 1 % a frame, well below Taylor-Culick's bound for a sheet one spacing thick, and tears
  // at t* = 2.05, eleven frames after its maximum.
  const auto shaped = [](json c, int resolution, int tearFrame, int slowFrames) {
    const double bmax = c["beta_max"].get<double>();
    c["resolution"] = resolution;
    c["dx"] = c["D0"].get<double>() / resolution;
    c["t_star_max"] = 1.5;
    c["wall_guard_corrections"] = 0;  // run with the wall guard: no † on the page
    json& beta = c["time_series"]["beta"];
    for (int k = 0; k < static_cast<int>(beta.size()); ++k) {
      const double slow = bmax * (1.0 - 0.01 * std::clamp(k - 30, 0, slowFrames));
      beta[k] = k <= 30 ? bmax * 0.05 * k / 1.5 : tearFrame > 0 && k >= tearFrame ? 0.4 * slow : slow;
    }
    return c;
  };
  for (const int resolution : {40, 48}) {
    const int u2Tear = resolution == 40 ? 31 : 32;
    json cs = json::array({shaped(dryCase("dry_U1", 1.0, 1.0, 0.5), resolution, 0, 0),
                           shaped(dryCase("dry_U2", 2.0, resolution == 40 ? 1.0 : 1.06, 0.5), resolution, u2Tear,
                                  u2Tear - 31),
                           shaped(dryCase("dry_U3", 3.0, 1.0, 0.5), resolution, 41, 10)});
    writeTable(d / ("res" + std::to_string(resolution)), cs);
  }
  ASSERT_EQ(report({d / "res40", d / "res48"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  // Every record counts its guard corrections: no row marked, no footnote.
  EXPECT_FALSE(contains(caseLine(md, "## 4.", "dry_U1"), "†")) << caseLine(md, "## 4.", "dry_U1");
  EXPECT_FALSE(contains(md, "†: run before the wall guard existed"));
  const std::string table = md.substr(md.find("How the spreading ended"));
  const auto row = [&](const std::string& name) { return caseLine(table, "| case |", name); };
  EXPECT_TRUE(contains(row("dry_U1"), "| receded | receded |")) << row("dry_U1");
  EXPECT_TRUE(contains(row("dry_U2"), "| torn at t* = 1.55 (-60.0 %) | torn at t* = 1.60 (-60.0 %) |")) << row("dry_U2");
  EXPECT_TRUE(contains(row("dry_U3"), "| receded, torn at t* = 2.05 | receded, torn at t* = 2.05 |")) << row("dry_U3");
  std::string note;
  EXPECT_EQ(resultOf(targets(d / "docs"), "β_max change D/Δx 40→48", "40/48", &note), "FAIL");
  EXPECT_TRUE(contains(note, "at both levels the spreading ended with the sheet tearing (t* = 1.55 at D/Δx = 40, "
                             "1.60 at D/Δx = 48)"))
      << note;
}

TEST(CampaignReport, ThetaTrendBoundsItsSlopeRatioWhenSomeMaximaAreLowerBounds) {
  const fs::path d = workDir("theta_trend");
  // Water at 2 m/s, θ = 30-150°, β_max = f × Pasandideh-Fard + c: the least-squares slope is
  // f × theirs, so the ratio is f. A lower bound at θ = 30° (below the mean angle) can only
  // steepen the slope (true ratio ≥ f); one at 150° can only flatten it (≤ f).
  struct Level {
    int resolution;
    double f;
    double boundAt;  // the angle whose β_max is a lower bound; 0: none
  };
  const std::vector<Level> levels{{24, 1.5, 0}, {32, 1.5, 150}, {40, 1.5, 30}, {48, 2.5, 30}};
  std::vector<fs::path> tables;
  for (const Level& lv : levels) {
    json cs = json::array();
    for (const double theta : {30.0, 60.0, 120.0, 150.0}) {
      json c = dryCase("dry_theta" + std::to_string(int(theta)), 2.0, 1.0, 0.5);
      c["theta_deg"] = theta;
      c["resolution"] = lv.resolution;
      c["beta_max"] = lv.f * impactmodel::correlations::betaMaxPasandidehFard1996(c["We"], c["Re"], theta * M_PI / 180.0) + 0.5;
      c["beta_max_reached"] = theta == lv.boundAt ? 0 : 1;
      cs.push_back(c);
    }
    tables.push_back(d / ("res" + std::to_string(lv.resolution)));
    writeTable(tables.back(), cs);
  }
  ASSERT_EQ(report(tables, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const auto t = targets(d / "docs");
  const std::string name = "θ trend of β_max";
  std::string note;
  EXPECT_EQ(resultOf(t, name, "24"), "pass");  // no bound: ratio 1.5 in [1/2, 2]
  const std::string l24 = caseLine(md, "## 3.", "24");
  EXPECT_TRUE(contains(l24, "| 1.50 | pass |")) << l24;
  // 150° a lower bound: the true ratio is ≤ 1.5, and could fall below 1/2.
  EXPECT_EQ(resultOf(t, name, "32", &note), "undetermined");
  EXPECT_TRUE(contains(note, "θ = 150° is a lower bound (true ratio ≤ 1.50)")) << note;
  const std::string l32 = caseLine(md, "## 3.", "32");
  EXPECT_TRUE(contains(l32, "| ≤ 1.50 | undetermined")) << l32;
  // 30° a lower bound: the true ratio is ≥ 1.5, and could exceed 2.
  EXPECT_EQ(resultOf(t, name, "40", &note), "undetermined");
  EXPECT_TRUE(contains(note, "true ratio ≥ 1.50")) << note;
  const std::string l40 = caseLine(md, "## 3.", "40");
  EXPECT_TRUE(contains(l40, "| ≥ ")) << l40;  // the bound's β_max is marked
  EXPECT_TRUE(contains(l40, "| ≥ 1.50 | undetermined")) << l40;
  // Ratio 2.5 with the bound at 30°: the true ratio is larger still, so the miss stands.
  EXPECT_EQ(resultOf(t, name, "48", &note), "FAIL");
  EXPECT_TRUE(contains(note, "can only take the ratio further out")) << note;
}

TEST(CampaignReport, CrownMaximaAtTheLastFrameLeaveTheCrownHeightTargetUndetermined) {
  // The same water series, but no case splashes and every crown is still rising when the run
  // ends (t*_Hmax = t*_end, as in the campaign's D/dx = 24 crowns at t*_end = 3): the maxima
  // are lower bounds on both sides of the mean U, so the report must not judge the slopes, and
  // the onset miss (no splash up to K = 4320, 87 % above K_c) must name the run length among
  // its causes.
  const fs::path d = workDir("censored");
  json cases = json::array();
  for (double we : {150.0, 200.0, 230.0, 300.0, 400.0}) {
    json c = wetCase("wet_water_We" + std::to_string(int(we)), "water", 998, 1.0e-3, 0.0728, we, 1.0e9);
    c["t_star_H_max"] = c["t_star_end"];
    cases.push_back(c);
  }
  writeTable(d / "res16", cases);
  ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const auto t = targets(d / "docs");
  std::string note;
  EXPECT_EQ(resultOf(t, "H_c,max and t*_Hmax rise with U (water", "16", &note), "undetermined") << note;
  EXPECT_TRUE(contains(note, "(on both sides of the mean U = 3.01 m/s)")) << note;
  EXPECT_TRUE(contains(note, "so the true slopes may be either way")) << note;
  EXPECT_EQ(resultOf(t, "splash onset K vs Cossali K_c (water, h_f/D = 0.1", "16", &note), "FAIL") << note;
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  EXPECT_TRUE(contains(md, "- water, h_f/D = 0.1, D/Δx = 16: run length: the crown was still rising at the last "
                           "frame (t*_end = 3) in 5 of 5 crown cases"))
      << md;
}

TEST(CampaignReport, ACrownHeightVerdictThatItsLowerBoundsCannotOverturnStands) {
  // A least-squares slope is sum (U_i - mean U) y_i / sum (U_i - mean U)^2: a maximum that is
  // only a lower bound (the crown still rising at t*_end) can only steepen the slope when its
  // U is above the mean, and only flatten it below. Five crowns at U = 2.34 ... 3.82 m/s
  // (mean 3.01): H_c,max and t*_Hmax rise with U in the first three tables, fall in the last.
  struct Series {
    const char* name;
    std::vector<int> bounded;  // which of the five speeds are still rising at t*_end
    bool falling;              // H_c,max and t*_Hmax fall with U
    const char* result;
    const char* why;
  };
  const std::vector<Series> series{
      {"above", {3, 4}, false, "pass", "(above the mean U = 3.01 m/s): their maxima and times are lower bounds, "
                                       "which can only make the true slopes steeper"},
      {"below", {0}, false, "undetermined", "(below the mean U = 3.01 m/s): their maxima and times are lower bounds, "
                                            "so the true slopes may be flatter; the cases need longer runs"},
      {"none", {}, false, "pass", ""},
      {"falling", {0, 1}, true, "FAIL", "H_c,max does not rise, t*_Hmax does not rise; H_c still rising at "
                                        "t*_end = 1.65, 1.83 at U = 2.34, 2.7 m/s (below the mean U = 3.01 m/s)"},
  };
  const double wes[] = {150.0, 200.0, 230.0, 300.0, 400.0};
  for (const Series& s : series) {
    const fs::path d = workDir(std::string("bounds_") + s.name);
    json cases = json::array();
    for (int i = 0; i < 5; ++i) {
      json c = wetCase("wet_water_We" + std::to_string(int(wes[i])), "water", 998, 1.0e-3, 0.0728, wes[i], 1.0e9);
      const double u = c["U"];
      if (s.falling) {
        c["H_c_max"] = 0.3 * 2.0e-3 * (6.0 - u);
        c["t_star_H_max"] = 0.5 * (6.0 - u);
      }
      // A bounded case ends at the frame of its maximum; the others run on to t* = 6.
      const bool bounded = std::find(s.bounded.begin(), s.bounded.end(), i) != s.bounded.end();
      c["t_star_end"] = bounded ? c["t_star_H_max"].get<double>() : 6.0;
      cases.push_back(c);
    }
    writeTable(d / "res16", cases);
    ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
    std::string note;
    EXPECT_EQ(resultOf(targets(d / "docs"), "H_c,max and t*_Hmax rise with U (water", "16", &note), s.result)
        << s.name << ": " << note;
    EXPECT_TRUE(contains(note, s.why)) << s.name << ": " << note;
  }
}

TEST(CampaignReport, AVerdictThatTheCasesNotRunCannotOverturnStands) {
  // Water over δ = 0.1 at We = 150 ... 400 (K = 1617, 2155, 2479, 3233, 4311; Cossali's
  // K_c = 2313, ±15 %: 1967–2661), one case not run. The onset is bracketed by the highest K
  // without splash below the lowest K from which every case splashes, so a case below that
  // bracket can never move it, and the droplet count's slope is taken over the cases above
  // K_c, so a case at or below K_c can never enter it: each verdict stands when no outcome of
  // the missing case could change it and is "incomplete" otherwise.
  struct Series {
    const char* name;
    double splashAbove;  // the ran cases splash above this K
    double pendingWe;    // the case not run
    const char* onset;
    const char* droplets;
  };
  const std::vector<Series> series{
      // K = 1078: below the bracket 2155–2479 (pass) and below K_c.
      {"below", 2400, 100, "pass", "pass"},
      // K = 2371: inside the bracket, where either outcome still passes (onset 2261 or 2425),
      // but above K_c, where its droplets would enter the slope.
      {"inside", 2400, 220, "pass", "incomplete"},
      // K = 3772: without a splash it would move the bracket to 3772–4311 (+75 %, FAIL).
      {"above", 2400, 350, "incomplete", "incomplete"},
      // An early onset (bracket 1617–2155, −19 %: FAIL) that the case at K = 2425 would move to
      // 2425–2479 (+6 %, pass) if it did not splash: the FAIL is not yet a verdict.
      {"early", 1800, 225, "incomplete", "incomplete"},
      // A late onset (3233–4311, +61 %: FAIL) and one splash above K_c (too few for a slope);
      // the case at K = 1078 changes neither.
      {"late", 4000, 100, "FAIL", "undetermined"},
  };
  for (const Series& s : series) {
    const fs::path d = workDir(std::string("missing_") + s.name);
    json cases = json::array();
    for (double we : {150.0, 200.0, 230.0, 300.0, 400.0}) {
      cases.push_back(
          wetCase("wet_water_We" + std::to_string(int(we)), "water", 998, 1.0e-3, 0.0728, we, s.splashAbove));
    }
    json pending = wetCase("wet_water_pending", "water", 998, 1.0e-3, 0.0728, s.pendingWe, s.splashAbove);
    pending["status"] = "pending";
    pending["regime"] = pending["beta_max"] = pending["H_c_max"] = pending["t_star_H_max"] = nullptr;
    pending["N_s_counted"] = nullptr;
    pending["time_series"] = json::object();
    cases.push_back(pending);
    writeTable(d / "res16", cases);
    ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
    const auto t = targets(d / "docs");
    std::string note;
    EXPECT_EQ(resultOf(t, "splash onset K vs Cossali K_c (water, h_f/D = 0.1", "16", &note), s.onset)
        << s.name << ": " << note;
    EXPECT_TRUE(contains(note, "1 case(s) not run")) << s.name << ": " << note;
    EXPECT_EQ(contains(note, "no outcome of theirs can change the verdict"), std::string(s.onset) != "incomplete")
        << s.name << ": " << note;
    EXPECT_EQ(resultOf(t, "secondary droplets grow with K above K_c (water", "16", &note), s.droplets)
        << s.name << ": " << note;
    EXPECT_EQ(contains(note, "all at K <= K_c, so none can enter the slope"), s.pendingWe < 150)
        << s.name << ": " << note;
  }
}

TEST(CampaignReport, TheCrownRadiusTableShowsWhenTheLocalExponentFalls) {
  // One crown run to t*_end = 6 whose base follows R = C_YW t*^½ up to t* = 2 and R ∝ t*^¼
  // after it (continuous at t* = 2), as the campaign's D/dx = 24 crowns lag Yarin–Weiss late.
  // The whole-run exponent misses ½; the windowed table must give 0.50 in the windows up to
  // t* = 2 and 0.25 in those after, from the frames alone. R is one particle's position, so at
  // t* = 4.2 it steps back by 2 % of a spacing (lattice jitter, as at D/dx = 32): the fit must
  // run on through it to t*_end, while a fall by a spacing would end it.
  const fs::path d = workDir("lagging_base");
  const auto lagging = [](const std::string& name, double fallInSpacings) {
    json c = wetCase(name, "water", 998, 1.0e-3, 0.0728, 300.0, 1.0e9);
    const double d0 = c["D0"].get<double>(), cyw = sph::yarinWeissCoefficient(0.1);
    const double dx = d0 / 32.0;
    c["dx"] = dx;
    json ts{{"t_star", json::array()}, {"beta", json::array()}, {"D_base", json::array()}};
    double previous = 0.0;
    for (int i = 0; i <= 60; ++i) {
      const double t = 0.1 * i;
      double r = t <= 2.0 ? cyw * std::sqrt(t) : cyw * std::sqrt(2.0) * std::pow(t / 2.0, 0.25);
      if (i == 42) r = previous - fallInSpacings * dx / d0;
      previous = r;
      ts["t_star"].push_back(t);
      ts["beta"].push_back(8.0);
      ts["D_base"].push_back(t > 0 ? json(2.0 * r * d0) : json(nullptr));
    }
    c["time_series"] = ts;
    c["t_star_end"] = 6.0;
    return c;
  };
  writeTable(d / "res16", json::array({lagging("wet_water_lag", 0.02), lagging("wet_water_recedes", 1.0)}));
  ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const std::string section = md.substr(md.find("## 5."), md.find("## 6.") - md.find("## 5."));
  const auto table = section.find("How the exponent changes with time");
  ASSERT_NE(table, std::string::npos) << section;
  EXPECT_TRUE(contains(section.substr(table), "| wet_water_lag | 16 | 0.50 | 0.50 | 0.25 | 0.25 | 0.25 |"))
      << section.substr(table);
  EXPECT_TRUE(contains(caseLine(md, "## 5.", "wet_water_lag"), "| 59 (0.20–6.00) |")) << caseLine(md, "## 5.", "wet_water_lag");
  EXPECT_TRUE(contains(caseLine(md, "## 5.", "wet_water_recedes"), "| 40 (0.20–4.10; R falls at 4.20) |"))
      << caseLine(md, "## 5.", "wet_water_recedes");
  std::string note;
  EXPECT_EQ(resultOf(targets(d / "docs"), "crown radius exponent", "16", &note), "FAIL") << note;
}

TEST(CampaignReport, TheCrownRadiusFitEndsWhereADropletLandsJustAheadOfASlowBase) {
  // Two crowns whose base follows R = C_YW t*^½ at D/dx = 32, so it moves 5.2 spacings a frame
  // at t* = 0.3 and 1.5 at t* = 3. In one a fragment lands 6 spacings ahead of the base at
  // t* = 3 and sets the "outermost r" from there (as at D/dx = 75 in the 2-D study): a step of
  // 7.5 spacings, below twice the early steps but five times the recent ones, so the fit must
  // end there. In the other the base stands still for five frames from t* = 3 and then moves
  // on by 1.5 spacings (R is one particle's position and moves by lattice steps): no step
  // before it is larger, but it is below two spacings, so the fit must run to t*_end.
  const fs::path d = workDir("landed_fragment");
  const auto crown = [](const std::string& name, bool landed) {
    json c = wetCase(name, "water", 998, 1.0e-3, 0.0728, 300.0, 1.0e9);
    const double d0 = c["D0"].get<double>(), cyw = sph::yarinWeissCoefficient(0.1);
    const double dx = d0 / 32.0, s = dx / d0;
    c["dx"] = dx;
    json ts{{"t_star", json::array()}, {"beta", json::array()}, {"D_base", json::array()}};
    for (int i = 0; i <= 60; ++i) {
      const double t = 0.1 * i;
      double r = cyw * std::sqrt(t);
      if (landed && i >= 30) r += 6.0 * s;
      if (!landed && i >= 30) r = cyw * std::sqrt(2.9) + (i >= 35 ? 1.5 * s + cyw * (std::sqrt(t) - std::sqrt(3.5)) : 0.0);
      ts["t_star"].push_back(t);
      ts["beta"].push_back(8.0);
      ts["D_base"].push_back(t > 0 ? json(2.0 * r * d0) : json(nullptr));
    }
    c["time_series"] = ts;
    c["t_star_end"] = 6.0;
    return c;
  };
  writeTable(d / "res16", json::array({crown("wet_water_landed", true), crown("wet_water_pauses", false)}));
  ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  EXPECT_TRUE(contains(caseLine(md, "## 5.", "wet_water_landed"), "| 28 (0.20–2.90; R jumps at 3.00) |"))
      << caseLine(md, "## 5.", "wet_water_landed");
  EXPECT_TRUE(contains(caseLine(md, "## 5.", "wet_water_pauses"), "| 59 (0.20–6.00) |"))
      << caseLine(md, "## 5.", "wet_water_pauses");
}

TEST(CampaignReport, ASensitivityStudyIsReadAgainstTheLevelCaseItRepeats) {
  // A 3-D sensitivity study (sensitivity_res24.json): the level case itself (the same hash,
  // so the same record) and two variants whose crown base is 10 % further out at every frame.
  // One variant's record names its changed input (a free-slip wall), the other has no record.
  // The report must take the level case as the reference, name the variant by what its
  // record changes, give +10.0 % at the t* the fit covers and "–" after the base jumps, and
  // keep the study out of the level's targets.
  const fs::path d = workDir("sensitivity_3d");
  const json level = studyLevelCase();
  const auto variant = [&](const std::string& name, const std::string& hash, double factor) {
    json c = level;
    c["case"] = name;
    c["hash"] = hash;
    for (auto& r : c["time_series"]["D_base"])
      if (!r.is_null()) r = factor * r.get<double>();
    return c;
  };
  writeTable(d / "res16", json::array({level}));
  writeTable(d / "study", json::array({variant("wet_water_U3.5", "aaaa", 1.0), variant("free_slip_U3.5", "bbbb", 1.1),
                                       variant("unrecorded_U3.5", "cccc", 1.1)}));
  fs::create_directories(d / "study" / "cases");
  const json numerics{{"cfl", 0.2}, {"wall_treatment", "adami-2012"}};
  json slip = numerics;
  slip["wall_slip"] = "free-slip";
  std::ofstream(d / "study" / "cases" / "aaaa.json") << json{{"impact", {{"name", "wet"}, {"numerics", numerics}}}};
  std::ofstream(d / "study" / "cases" / "bbbb.json") << json{{"impact", {{"name", "free_slip"}, {"numerics", slip}}}};
  // A second study of the same case, with the same case names (as sensitivity_res24 and
  // sensitivity_res32 are): each row must be read against its own folder's reference.
  writeTable(d / "study2", json::array({variant("wet_water_U3.5", "aaaa", 1.0), variant("free_slip_U3.5", "dddd", 1.2)}));
  fs::create_directories(d / "study2" / "cases");
  fs::copy_file(d / "study" / "cases" / "aaaa.json", d / "study2" / "cases" / "aaaa.json");
  fs::copy_file(d / "study" / "cases" / "bbbb.json", d / "study2" / "cases" / "dddd.json");
  ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt",
                   "--sensitivity \"" + (d / "study").string() + "\" \"" + (d / "study2").string() + "\""),
            0)
      << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const auto at = md.find("### What the 3-D crown base answers to");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at, md.find("## 6.") - at);
  // R/D0 = C_YW (t* − 0.1)^½ (wetCase) at t* = 1 and 2; the base jumps at t* = 2.5.
  const double cyw = sph::yarinWeissCoefficient(0.1);
  char ref[160], wide[200];
  std::snprintf(ref, sizeof ref, "| reference (the D/Δx = 16 level case) | 16 | %.0f | %.3f | %.3f | – |",
                level["Re"].get<double>(), cyw * std::sqrt(0.9), cyw * std::sqrt(1.9));
  std::snprintf(wide, sizeof wide, "| numerics.wall_slip = free-slip | 16 | %.0f | %.3f (+10.0 %%) | %.3f (+10.0 %%) | – |",
                level["Re"].get<double>(), 1.1 * cyw * std::sqrt(0.9), 1.1 * cyw * std::sqrt(1.9));
  EXPECT_TRUE(contains(section, ref)) << section;
  EXPECT_TRUE(contains(section, wide)) << section;
  EXPECT_TRUE(contains(section, "(+20.0 %) | – |")) << section;
  EXPECT_TRUE(contains(section, "| unrecorded_U3.5 | 16 |")) << section;
  // The §5 tolerances, applied to each variant and shown: a base 10 % wide keeps n = ½ and
  // is inside ±15 % of C_YW.
  EXPECT_TRUE(contains(section, "- numerics.wall_slip = free-slip: whole-run fit (fit to t* = 2.40, R jumps at 2.50) "
                                "n = 0.500 (inside ½ ± 0.05)"))
      << section;
  EXPECT_TRUE(contains(section, ": +10.0 % (inside ±15 %)")) << section;
  EXPECT_TRUE(fs::exists(d / "docs" / "img" / "campaign_crown_base_sensitivity.png"));
  // The level's crown-radius rows judge the level case alone: one fitted case, n = 0.5.
  std::string note;
  EXPECT_EQ(resultOf(targets(d / "docs"), "crown radius exponent", "16", &note), "pass") << note;
  const std::string fits = md.substr(md.find("## 5."), at - md.find("## 5."));
  EXPECT_FALSE(contains(fits, "free_slip_U3.5") || contains(fits, "unrecorded_U3.5")) << fits;
}

TEST(CampaignReport, AStudyCaseRunAtSeveralLevelsIsComparedLevelToLevel) {
  // The studies at D/dx = 24, 32 and 40 repeat their sweeps (sensitivity_res40.json runs the
  // ideal case only: its level case costs 5 core-hours). A variant run at two levels must be
  // tabled level to level: at the finer level its base 5 % further in, over a film whose
  // δ^-1/4 alone would move it out by (0.1/0.08)^(1/4) - 1 = +5.7 %; and the finer study,
  // whose reference has not run, must name its row as the coarser study names the same case.
  const fs::path d = workDir("sensitivity_levels");
  const json level = studyLevelCase();
  json slip = level;
  slip["case"] = "free_slip_U3.5";
  slip["hash"] = "bbbb";
  json fine = slip;
  fine["hash"] = "cccc";
  fine["resolution"] = 24;
  fine["delta"] = 0.08;
  fine["t_star_end"] = 2.0;
  for (auto& r : fine["time_series"]["D_base"])
    if (!r.is_null()) r = 0.95 * r.get<double>();
  writeTable(d / "res16", json::array({level}));
  writeTable(d / "study16", json::array({level, slip}));
  writeTable(d / "study24", json::array({fine}));
  fs::create_directories(d / "study16" / "cases");
  const json numerics{{"cfl", 0.2}};
  json slipNumerics = numerics;
  slipNumerics["wall_slip"] = "free-slip";
  std::ofstream(d / "study16" / "cases" / "aaaa.json") << json{{"impact", {{"name", "wet"}, {"numerics", numerics}}}};
  std::ofstream(d / "study16" / "cases" / "bbbb.json")
      << json{{"impact", {{"name", "free_slip"}, {"numerics", slipNumerics}}}};
  ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt",
                   "--sensitivity \"" + (d / "study16").string() + "\" \"" + (d / "study24").string() + "\""),
            0)
      << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const auto at = md.find("The same inputs at each level");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at, md.find("\n- ", at) - at);
  const double cyw = sph::yarinWeissCoefficient(0.1);
  char coarse[200], finer[240];
  std::snprintf(coarse, sizeof coarse, "| numerics.wall_slip = free-slip | 16 | 0.100 | %.3f | %.3f | – |",
                cyw * std::sqrt(0.9), cyw * std::sqrt(1.9));
  std::snprintf(finer, sizeof finer,
                "| numerics.wall_slip = free-slip (D/Δx = 24 reference not run) | 24 | 0.080 | %.3f (-5.0 %%) | "
                "%.3f (-5.0 %%) | – |",
                0.95 * cyw * std::sqrt(0.9), 0.95 * cyw * std::sqrt(1.9));
  EXPECT_TRUE(contains(section, coarse)) << section;
  EXPECT_TRUE(contains(section, finer)) << section;
  EXPECT_TRUE(contains(section, "| +5.7 % | 2 |")) << section;
  // The reference ran at one level only: it has no row here.
  EXPECT_FALSE(contains(section, "| reference (the D/Δx = 16 level case) |")) << section;
}

TEST(CampaignReport, TheCrownBase2DStudyGivesTheObservedOrderAndCutsALandedDroplet) {
  // bench/validation/crown_base_2d/report.py on three planar levels whose crown base is
  // R/D0 = t*^½ + 5 (dx/D0)², a second-order error: the observed order must come out as 2.00
  // at every t*, from the frames. At the finest level a droplet lands 3 D0 out at t* = 4 and
  // sets the "outermost r in the film band": its frames from there must read "–", and the
  // order "none" where a level has no value.
  const fs::path d = workDir("crown_base_2d");
  json cases = json::array();
  for (const int level : {25, 50, 100}) {
    const double d0 = 2.0e-3, dx = d0 / level;
    json ts{{"t_star", json::array()}, {"D_base", json::array()}, {"H_c", json::array()}};
    for (int i = 0; i <= 60; ++i) {
      const double t = 0.1 * i;
      double r = std::sqrt(t) + 5.0 * (dx / d0) * (dx / d0);
      if (level == 100 && t >= 3.95) r = 3.0 + std::sqrt(t);
      ts["t_star"].push_back(t);
      ts["D_base"].push_back(t > 0 ? json(2.0 * r * d0) : json(nullptr));
      ts["H_c"].push_back(0.3 * t * d0);
    }
    cases.push_back(json{{"case", "res_res" + std::to_string(level)}, {"status", "ok"}, {"message", ""},
                         {"dimension", 2}, {"liquid", "water"}, {"D", d0}, {"D0", d0}, {"dx", dx}, {"U", 3.5},
                         {"h_f", 0.2 * d0}, {"delta", 0.2}, {"resolution", level}, {"t_star_end", 6.0},
                         {"N_drop", 100 * level}, {"N_film", 50 * level}, {"N_wall", 25 * level},
                         {"steps", 100 * level}, {"wall_time_s", level}, {"regime", "crown"}, {"N_s_counted", 0},
                         {"H_c_max", 1.8 * d0}, {"t_star_H_max", 6.0}, {"time_series", ts}});
  }
  writeTable(d / "table", cases);
  // The sensitivity table (sensitivity.json): a reference and a variant whose base is 10 %
  // further out at every frame; the variant's row gives +10.0 % at every t* and the same
  // exponents.
  json variants = json::array();
  for (const auto& [name, factor] : {std::pair<const char*, double>{"reference_res25", 1.0}, {"wider_res25", 1.1}}) {
    json c = cases[0];
    c["case"] = name;
    c["index"] = variants.size();
    c["Re"] = 6937;
    for (std::size_t i = 0; i < c["time_series"]["t_star"].size(); ++i) {
      const double t = c["time_series"]["t_star"][i].get<double>();
      c["time_series"]["D_base"][i] = t > 0 ? json(2.0 * factor * std::sqrt(t) * 2.0e-3) : json(nullptr);
    }
    variants.push_back(c);
  }
  writeTable(d / "sensitivity", variants);
  // The sheet thickness (sheet_thickness.py's CSV beside the table): one row per level and t*.
  std::ofstream(d / "table" / "sheet_thickness.csv") << "# fixture\nresolution,t_star,thickness_dx,thickness_D0,sides\n"
                                                        "25,1,5.39,0.21560,2\n25,2,5.05,0.20200,2\n50,2,9.80,0.19600,2\n";
  const std::string cmd = std::string(SPH_PYTHON3) + " " + SPH_CROWN_BASE_2D_REPORT + " " + (d / "table").string() +
                          " -o " + (d / "docs").string() + " --sensitivity " + (d / "sensitivity").string();
  ASSERT_EQ(run(cmd, d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "crown_base_2d.md");
  EXPECT_TRUE(contains(md, "| reference | 25 | 6937 | 1.000 | 1.414 | 1.732 | 2.000 | 2.236 | 2.449 | 0.50 | 0.50 | 0.50 | "
                           "0.50 | 0.50 | 1.200 | 2500 |"))
      << md;
  EXPECT_TRUE(contains(md, "| wider | 25 | 6937 | 1.100 (+10.0 %) | 1.556 (+10.0 %) | 1.905 (+10.0 %) | 2.200 (+10.0 %) | "
                           "2.460 (+10.0 %) | 2.694 (+10.0 %) | 0.50 | 0.50 |"))
      << md;
  EXPECT_TRUE(fs::exists(d / "docs" / "img" / "crown_base_2d_sensitivity.png"));
  EXPECT_TRUE(fs::exists(d / "docs" / "img" / "crown_base_2d.png"));
  EXPECT_TRUE(contains(md, "| p | 2.00 | 2.00 | 2.00 | 2.00 | none | none | none |")) << md;
  // R/D0 at t* = 1 is 1 + 5/625 = 1.008 at D/dx = 25, +0.75 % of D/dx = 100's 1.0005.
  EXPECT_TRUE(contains(md, "| 25 | 0.715 (+1.1 %) | 1.008 (+0.7 %) |")) << md;
  EXPECT_TRUE(contains(md, "| 100 | 0.708 | 1.000 | 1.415 | 1.733 | – | – | – |")) << md;
  EXPECT_TRUE(contains(md, "| 100 | 0.50 | 0.50 | 0.50 | 0.50 | – | 0.499 | t* = 4.0 (jumps) |")) << md;
  EXPECT_TRUE(contains(md, "| D/Δx | t* = 1 | t* = 2 |\n| --- | --- | --- |\n| 25 | 5.4 (0.216) | 5.0 (0.202) |\n"
                           "| 50 | – | 9.8 (0.196) |"))
      << md;
}

#ifdef SPH_SNAPSHOT_CSV
/// The data rows of sheet_thickness.py's CSV (resolution, t*, thickness in Δx and in D0,
/// sides), each split into its cells.
std::vector<std::vector<std::string>> sheetRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("resolution", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(CampaignReport, TheSheetThicknessOfAPlanarCrownIsMeasuredFromItsSnapshots) {
  // bench/validation/sheet_thickness.py on snapshots built here: a film 6
  // spacings thick on a wall, and on each side a straight sheet of known normal thickness T,
  // leaning outwards by 20° from the vertical and rooted in the film, 40 spacings tall. Beside
  // each sheet, 4 spacings out, a detached droplet of 3 × 3 particles at mid-height, which is
  // not the crown's. At t* = 1 the sheet is 8 spacings thick, at t* = 2 5: the script must
  // give them back (the lattice puts a layer's count off by a particle or so: ±0.5 Δx), on
  // both sides, without the droplet.
  const fs::path d = workDir("sheet_thickness");
  const double d0 = 2.0e-3, dx = d0 / 25.0, hf = 6 * dx, lean = 20.0 * std::acos(-1.0) / 180.0;
  const auto frame = [&](double thickness) {
    sph::ParticleSet p;
    const double m = 1000.0 * dx * dx;
    for (int i = -80; i < 80; ++i) {
      for (int j = 0; j < 6; ++j) p.addFluid({(i + 0.5) * dx, (j + 0.5) * dx, 0}, sph::Vec3::Zero(), m, 1000.0, 1);
    }
    for (const double side : {1.0, -1.0}) {
      const double root = 40 * dx;  // inner face of the sheet at the film's surface
      const int layers = static_cast<int>(std::lround(thickness / dx));
      for (int s = 0; s * dx < 40 * dx / std::cos(lean); ++s) {
        for (int n = 0; n < layers; ++n) {
          const double along = (s + 0.5) * dx, across = (n + 0.5) * dx;
          const double x = root + along * std::sin(lean) + across * std::cos(lean);
          const double y = hf + along * std::cos(lean) - across * std::sin(lean);
          if (y > hf) p.addFluid({side * x, y, 0}, sph::Vec3::Zero(), m, 1000.0, 0);
        }
      }
      const double xOut = root + 20 * dx * std::tan(lean) + thickness / std::cos(lean) + 4 * dx;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) p.addFluid({side * (xOut + a * dx), hf + (20 + b) * dx, 0}, sph::Vec3::Zero(), m, 1000.0, 0);
      }
    }
    for (int i = -80; i < 80; ++i) p.addWall({(i + 0.5) * dx, -0.5 * dx, 0}, m, 1000.0);
    return p;
  };
  const fs::path table = d / "run";
  sph::io::SnapshotSeries snaps(table / "snapshots" / "res_res25", sph::io::RunMetadata{"{}"}, sph::Dimension::Two);
  snaps.write(frame(8 * dx), 0.0, 0);
  snaps.write(frame(8 * dx), 1.0e-3, 100);
  snaps.write(frame(5 * dx), 2.0e-3, 200);
  json ts{{"t_star", json::array({0.0, 1.0, 2.0})}};
  writeTable(table, json::array({json{{"case", "res_res25"}, {"status", "ok"}, {"dx", dx}, {"D0", d0}, {"h_f", hf},
                                      {"resolution", 25}, {"time_series", ts}}}));
  const std::string cmd = kPython + " " + SPH_SHEET_THICKNESS + " " + table.string() + " --csv-tool " +
                          SPH_SNAPSHOT_CSV + " -o " + (d / "sheet.csv").string();
  ASSERT_EQ(run(cmd, d / "sheet.txt"), 0) << slurp(d / "sheet.txt");
  const auto rows = sheetRows(d / "sheet.csv");
  ASSERT_EQ(rows.size(), 2u) << slurp(d / "sheet.csv");
  EXPECT_EQ(rows[0][1], "1");
  EXPECT_NEAR(std::stod(rows[0][2]), 8.0, 0.5) << slurp(d / "sheet.txt");
  EXPECT_NEAR(std::stod(rows[0][3]), 8.0 / 25.0, 0.5 / 25.0);
  EXPECT_EQ(rows[0][4], "2");
  EXPECT_EQ(rows[1][1], "2");
  EXPECT_NEAR(std::stod(rows[1][2]), 5.0, 0.5) << slurp(d / "sheet.txt");
  EXPECT_EQ(rows[1][4], "2");
}

TEST(CampaignReport, TheSheetThicknessOfA3DCrownIsMeasuredFromSavesAndFromUnfoldedSnapshots) {
  // bench/validation/sheet_thickness.py --record on two checkpoints (the 10-minute saves of a
  // case in progress) built here: a quarter domain between mirror planes (x, y > 0), a film 6
  // spacings thick on a wall, and a conical crown wall of known normal thickness T rooted in
  // it at r = 40 spacings, leaning outwards by 20° and 40 spacings tall, on the lattice (each
  // particle Δx³ of liquid); beyond it, 4 spacings out, a detached droplet of 3 × 3 × 3
  // particles at mid-height. T = 8 spacings at t* = 1 and 5 at t* = 2, each file read at the
  // frame of the record whose time it holds; and a snapshot of T = 6 at t* = 1.4, which
  // sph-batch writes as the whole flow unfolded across the mirror planes (four quadrants). The
  // script must give T back (the lattice counts a layer's cells to about a particle per
  // spacing of length: ±0.5 Δx) from the quarter and the whole flow alike, without the
  // droplet, and skip a file whose time is no frame of the record.
  const fs::path d = workDir("sheet_thickness_3d");
  const double d0 = 2.0e-3, dx = d0 / 32.0, hf = 6 * dx, u = 2.0, lean = 20.0 * std::acos(-1.0) / 180.0;
  const double m = 1000.0 * dx * dx * dx;
  const auto frame = [&](double thickness, bool whole) {
    sph::ParticleSet p;
    const auto add = [&](const sph::Vec3& x, int block) {
      for (const double sx : {1.0, -1.0}) {
        for (const double sy : {1.0, -1.0}) {
          if ((sx > 0 && sy > 0) || whole) p.addFluid({sx * x.x(), sy * x.y(), x.z()}, sph::Vec3::Zero(), m, 1000.0, block);
        }
      }
    };
    const double root = 40 * dx, height = 40 * dx;
    for (int i = 0; i < 70; ++i) {
      for (int j = 0; j < 70; ++j) {
        for (int k = 0; k < 6 + 40; ++k) {
          const sph::Vec3 x{(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx};
          const double r = std::hypot(x.x(), x.y()), above = x.z() - hf;
          const double inner = root + above * std::tan(lean);
          const bool film = x.z() < hf, wall = above > 0 && above < height && r >= inner &&
                                                r < inner + thickness / std::cos(lean);
          if (film || wall) add(x, film ? 1 : 0);
        }
      }
    }
    const double rOut = root + 20 * dx * std::tan(lean) + thickness / std::cos(lean) + 4 * dx;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        for (int c = 0; c < 3; ++c) {
          const double r = rOut + a * dx, phi = 0.25 * std::acos(-1.0) + b * dx / rOut;
          add({r * std::cos(phi), r * std::sin(phi), hf + (20 + c) * dx}, 0);
        }
      }
    }
    for (int i = 0; i < 70; ++i) {
      for (int j = 0; j < 70; ++j) p.addWall({(i + 0.5) * dx, (j + 0.5) * dx, -0.5 * dx}, m, 1000.0);
    }
    return p;
  };
  // The record: frames every 0.5 t* from the first (t[0] < 0: the drop falls through its gap
  // first, and a file holds the time since the first frame).
  const double t0 = -0.1 * d0 / u;
  json ts{{"t", json::array()}, {"t_star", json::array()}};
  for (int k = 0; k <= 5; ++k) {
    ts["t_star"].push_back(-0.1 + 0.5 * k);
    ts["t"].push_back(t0 + 0.5 * k * d0 / u);
  }
  const json record{{"row", {{"case", "wet_3d"}, {"dx", dx}, {"D0", d0}, {"h_f", hf}, {"U", u}, {"dimension", 3},
                             {"resolution", 32}}},
                    {"impact", {{"symmetry", "mirror"}}},
                    {"time_series", ts}};
  std::ofstream(d / "record.json") << record.dump(1);
  const auto at = [&](double tStar) { return tStar * d0 / u - t0; };  // a file's time
  sph::io::writeCheckpoint(d / "save_a.h5", frame(5 * dx, false), at(1.9), 900, "{}");
  sph::io::writeCheckpoint(d / "save_b.h5", frame(8 * dx, false), at(0.9), 400, "{}");
  sph::io::writeCheckpoint(d / "save_c.h5", frame(8 * dx, false), at(1.15), 500, "{}");  // between frames
  sph::io::SnapshotSeries snaps(d / "snapshots", sph::io::RunMetadata{"{}"}, sph::Dimension::Three);
  snaps.write(frame(6 * dx, true), at(1.4), 700);
  const fs::path whole = d / "snapshots" / "snapshots" / "snap_000000.h5";
  const std::string cmd = kPython + " " + SPH_SHEET_THICKNESS + " --record " + (d / "record.json").string() + " " +
                          (d / "save_a.h5").string() + " " + (d / "save_b.h5").string() + " " +
                          (d / "save_c.h5").string() + " " + whole.string() + " --csv-tool " + SPH_SNAPSHOT_CSV +
                          " -o " + (d / "sheet.csv").string();
  ASSERT_EQ(run(cmd, d / "sheet.txt"), 0) << slurp(d / "sheet.txt");
  EXPECT_TRUE(contains(slurp(d / "sheet.txt"), "save_c.h5: time")) << slurp(d / "sheet.txt");
  const auto rows = sheetRows(d / "sheet.csv");
  ASSERT_EQ(rows.size(), 3u) << slurp(d / "sheet.csv");  // in time order
  EXPECT_EQ(rows[0][0], "32");
  EXPECT_EQ(rows[0][1], "0.9");
  EXPECT_NEAR(std::stod(rows[0][2]), 8.0, 0.5) << slurp(d / "sheet.txt");
  EXPECT_NEAR(std::stod(rows[0][3]), 8.0 / 32.0, 0.5 / 32.0);
  EXPECT_EQ(rows[0][4], "1");
  EXPECT_EQ(rows[0][5], "wet_3d");  // the case the row is of
  EXPECT_EQ(rows[1][1], "1.4");  // the unfolded snapshot
  EXPECT_NEAR(std::stod(rows[1][2]), 6.0, 0.5) << slurp(d / "sheet.txt");
  EXPECT_EQ(rows[2][1], "1.9");
  EXPECT_NEAR(std::stod(rows[2][2]), 5.0, 0.5) << slurp(d / "sheet.txt");
}

/// The rows of a CSV with a header line (comment lines '#' skipped), each as column -> cell.
std::vector<std::map<std::string, std::string>> csvByColumn(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(CampaignReport, TheCrownBaseIsComparedWithTheJumpConditionOfItsLamella) {
  // bench/validation/crown_jump.py --record on six saves of a quarter domain built here, at
  // t* = 1.0, 1.2, ..., 2.0: a lamella 3 spacings thick moving out at u = r / t up to its edge
  // r_in / D0 = 0.6 + 0.2 t*; beyond it, up to the crown base R / D0 = 0.9 + 0.2 t* (the
  // record's D_base / 2 at every frame), a slow foot 8 spacings thick at u = 0.1 U; beyond R
  // the film, 6 spacings thick and at rest. In the last save the lamella has a dry ring at
  // 0.3 D0 < r < 0.4 D0, so it is no longer whole. The script must find the lamella's edge within
  // 1.5 bins (3 Δx), read h_l / h_f = 1/2 (to the lattice's ±5 %) and u_l t / r_in = 1 less the
  // half bin its two bins' mean lies inside the edge (0.9–1), give the base's speed 0.2 U and
  // exponent 0.2 t* / R, the edge's speed 0.2 U to the bins' quantum (none at the first and
  // the last file), and the jump
  // condition's speed u_l √h_l / (√h_l + √h_f) from its own h_l and u_l, say which lamella is
  // whole; and draw the figure.
  const fs::path d = workDir("crown_jump");
  const double d0 = 2.0e-3, dx = d0 / 32.0, u = 2.0;
  const double m = 1000.0 * dx * dx * dx;
  const auto edge = [](double tStar) { return 0.6 + 0.2 * tStar; };  // r_in / D0
  const auto base = [](double tStar) { return 0.9 + 0.2 * tStar; };  // R / D0
  const auto frame = [&](double tStar, bool broken) {
    sph::ParticleSet p;
    const double t = tStar * d0 / u;
    const int n = static_cast<int>(std::ceil((base(tStar) + 0.4) * d0 / dx));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, r = std::hypot(x, y);
        const bool dry = broken && r > 0.3 * d0 && r < 0.4 * d0;
        const bool lamella = r < edge(tStar) * d0, foot = !lamella && r < base(tStar) * d0;
        const int layers = dry ? 0 : lamella ? 3 : foot ? 8 : 6;
        const double ur = lamella ? r / t : foot ? 0.1 * u : 0.0;
        for (int k = 0; k < layers; ++k) {
          p.addFluid({x, y, (k + 0.5) * dx}, sph::Vec3{ur * x / r, ur * y / r, 0.0}, m, 1000.0, 0);
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) p.addWall({(i + 0.5) * dx, (j + 0.5) * dx, -0.5 * dx}, m, 1000.0);
    }
    return p;
  };
  // The record: frames every 0.1 t* from the first (t[0] < 0: a file holds the time since
  // the first frame), the base's D_base at each from contact on.
  const double t0 = -0.1 * d0 / u;
  json ts{{"t", json::array()}, {"t_star", json::array()}, {"D_base", json::array()}};
  for (int k = 0; k <= 25; ++k) {
    const double tStar = -0.1 + 0.1 * k;
    ts["t_star"].push_back(tStar);
    ts["t"].push_back(t0 + tStar * d0 / u);
    ts["D_base"].push_back(tStar < 0 ? json(nullptr) : json(2.0 * base(tStar) * d0));
  }
  const json record{{"row", {{"case", "ideal_3d"}, {"dx", dx}, {"D0", d0}, {"h_f", 6 * dx}, {"U", u},
                             {"dimension", 3}, {"resolution", 32}}},
                    {"time_series", ts}};
  std::ofstream(d / "record.json") << record.dump(1);
  std::string files;
  for (int s = 0; s < 6; ++s) {
    const double tStar = 1.0 + 0.2 * s;
    const fs::path f = d / ("save_" + std::to_string(s) + ".h5");
    sph::io::writeCheckpoint(f, frame(tStar, s == 5), tStar * d0 / u - t0, 100 * s, "{}");
    files.append(" ").append(f.string());
  }
  const std::string cmd = kPython + " " + SPH_CROWN_JUMP + " --record " + (d / "record.json").string() + files +
                          " --csv-tool " + SPH_SNAPSHOT_CSV + " -o " + (d / "jump.csv").string() + " --figure " +
                          (d / "foot.png").string();
  ASSERT_EQ(run(cmd, d / "jump.txt"), 0) << slurp(d / "jump.txt");
  const auto rows = csvByColumn(d / "jump.csv");
  ASSERT_EQ(rows.size(), 6u) << slurp(d / "jump.csv");
  for (std::size_t s = 0; s < rows.size(); ++s) {
    const auto& row = rows[s];
    const auto num = [&](const char* c) { return std::stod(row.at(c)); };
    const double tStar = 1.0 + 0.2 * static_cast<double>(s);
    SCOPED_TRACE("t* = " + row.at("t_star") + "\n" + slurp(d / "jump.txt"));
    EXPECT_NEAR(num("t_star"), tStar, 1e-9);
    EXPECT_EQ(row.at("case"), "ideal_3d");
    EXPECT_NEAR(num("R_D0"), base(tStar), 1e-4);
    EXPECT_NEAR(num("r_in_D0"), edge(tStar), 3 * dx / d0);
    EXPECT_NEAR(num("foot_D0"), num("R_D0") - num("r_in_D0"), 1e-4);
    EXPECT_EQ(row.at("whole"), s == 5 ? "0" : "1");
    EXPECT_NEAR(num("hl_hf"), 0.5, 0.025);
    EXPECT_NEAR(num("hl_dx"), 6 * num("hl_hf"), 1e-3);
    EXPECT_GT(num("ul_t_r"), 0.9);
    EXPECT_LT(num("ul_t_r"), 1.0);
    EXPECT_NEAR(num("Rdot_U"), 0.2, 1e-3);
    EXPECT_NEAR(num("n_out"), 0.2 * tStar / base(tStar), 1e-3);
    // r_in moves in whole bins (2 Δx = 0.0625 D0) over windows of 0.4 t*; the first and the
    // last file have a neighbour on one side only, too few for a slope.
    if (s == 0 || s + 1 == rows.size()) {
      EXPECT_TRUE(std::isnan(num("rdot_in_U")));
    } else {
      EXPECT_NEAR(num("rdot_in_U"), 0.2, 0.1);
    }
    const double h = num("hl_hf"), jump = num("ul_U") * std::sqrt(h) / (std::sqrt(h) + 1.0);
    EXPECT_NEAR(num("Rdot_jump_U"), jump, 2e-3);
    EXPECT_NEAR(num("n_jump"), jump * tStar / num("r_in_D0"), 2e-3);
  }
  EXPECT_GT(fs::file_size(d / "foot.png"), 1000u);
}
#endif

TEST(CampaignReport, ARunLengthStudySaysWhetherTheCrownPeaksAndSplashesAfterTheShorterRun) {
  // Two crowns of a level table (t*_end = 3, still rising at the end) repeated to t*_end = 6
  // in a study folder, both above Cossali's K_c: in one the crown peaks at t* = 4.5 and a
  // droplet detaches at t* = 4.2, after the short run ended; in the other it peaks too but
  // nothing detaches. The report must pair each study case with its level case and say which
  // of the two happened.
  const fs::path d = workDir("runlength");
  auto withSeries = [](json c, double tEnd, double peak, double firstDroplet) {
    const double d0 = c["D0"];
    json& ts = c["time_series"];
    ts = json{{"t_star", json::array()}, {"H_c", json::array()}, {"N_s_counted", json::array()}};
    for (int i = 0; i <= static_cast<int>(std::lround(tEnd * 10)); ++i) {
      const double t = 0.1 * i;
      ts["t_star"].push_back(t);
      ts["H_c"].push_back(0.2 * d0 * (t <= peak ? t : 2 * peak - t));
      ts["N_s_counted"].push_back(t >= firstDroplet - 1e-9 ? 1 : 0);
    }
    c["t_star_end"] = tEnd;
    c["t_star_H_max"] = std::min(peak, tEnd);
    c["H_c_max"] = 0.2 * d0 * std::min(peak, tEnd);
    const bool splashed = firstDroplet <= tEnd;
    c["regime"] = splashed ? "splash" : "crown";
    c["N_s"] = splashed ? 1 : 0;
    c["N_s_counted"] = splashed ? 1 : 0;
    c["splashed_mass_fraction"] = splashed ? 0.02 : 0.0;
    return c;
  };
  json level = json::array(), study = json::array();
  for (double we : {230.0, 300.0}) {
    const json c = wetCase("wet_water_We" + std::to_string(int(we)), "water", 998, 1.0e-3, 0.0728, we, 1.0e9);
    level.push_back(withSeries(c, 3.0, 4.5, 99.0));
    study.push_back(withSeries(c, 6.0, 4.5, we > 250 ? 4.2 : 99.0));
  }
  writeTable(d / "res16", level);
  writeTable(d / "runlength_res16", study);
  const std::string cmd = "\"" + kPython + "\" \"" + kReport + "\" \"" + (d / "res16").string() + "\" --studies \"" +
                          (d / "runlength_res16").string() + "\" --impact-bin \"" + std::string(SPH_IMPACT_BIN) +
                          "\" --models \"" + (d / "docs" / "models").string() + "\" -o \"" + (d / "docs").string() + "\"";
  ASSERT_EQ(run(cmd, d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  EXPECT_TRUE(contains(md, "**wet_water_We300 (K = ")) << md;
  EXPECT_TRUE(contains(md, "the crown peaks at t* = 4.50, H_c,max/D0 = 0.900 (the t*_end = 3 run read ≥ 0.600); "
                           "a secondary droplet first detaches at t* = 4.20, after the shorter run ended"))
      << md;
  EXPECT_TRUE(contains(md, "no secondary droplet detaches up to t* = 6: run length does not explain this case's "
                           "missing splash (K +7.1 % from Cossali's K_c = 2313)"))
      << md;
  // The longer runs bracket an onset of their own, computed as §6 brackets one.
  EXPECT_TRUE(contains(md, "- Onset in the runs to t*_end = 6 (water, h_f/D = 0.1, D/Δx = 16): between K = 2478 and "
                           "3233, onset 2831"))
      << md;
  // The level's onset miss names the study's late splash among its causes.
  EXPECT_TRUE(contains(md, "confirmed by the run-length study: K = 3233, a crown at t*_end = 3, splashes when run to "
                           "t*_end = 6 (first droplet at t* = 4.20)"))
      << md;
  // Up to t* = 3 both runs have the same crown: the difference column reads 0.
  EXPECT_TRUE(contains(md, "| 0.000 (t* ≤ 3) |")) << md;
  // The study's cases are not the level's: the crown-height target still sees only t*_end = 3.
  std::string note;
  resultOf(targets(d / "docs"), "H_c,max and t*_Hmax rise with U (water", "16", &note);
  const auto t = targets(d / "docs");
  const auto row = std::find_if(t.begin(), t.end(), [](const auto& r) {
    return r.size() >= 6 && r[0].rfind("H_c,max and t*_Hmax rise with U (water", 0) == 0 && r[2] == "16";
  });
  ASSERT_NE(row, t.end());
  EXPECT_EQ((*row)[3], "2 crown case(s)");
}

/// A markdown table row's cells (without the outer pipes), trimmed.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, '|')) {
    const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
  }
  if (!out.empty()) out.erase(out.begin());  // before the first pipe
  return out;
}

/// printf("%.3g") of x, as the report writes its numbers.
std::string g3(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

// The lamella's edge R_l = D_lamella/2 is fitted over the base's frames: a crown whose base
// follows Yarin–Weiss (wetCase: R = C_YW (t* − 0.1)^½ to t* = 2.4, a droplet landing far out
// after it) and whose lamella ends at R_l = 0.6 C_YW t*^½ from t* = 0.5 on. The table gives its
// C exactly (0.6 C_YW, −40 %), n = ½ from t* = 1, the frames of the base's fit that have an
// edge, and the foot R − R_l. A record without the column (made before D_lamella) has no row.
TEST(CampaignReport, TheLamellasEdgeIsFittedOverTheBasesFramesBesideTheBase) {
  const fs::path d = workDir("lamella_edge");
  json withEdge = wetCase("wet_water_edge", "water", 998, 1.0e-3, 0.0728, 300.0, 1.0e9);
  const double d0 = withEdge["D0"].get<double>(), cyw = sph::yarinWeissCoefficient(0.1);
  json& ts = withEdge["time_series"];
  ts["D_lamella"] = json::array();
  for (std::size_t i = 0; i < ts["t_star"].size(); ++i) {
    const double t = ts["t_star"][i].get<double>();
    // Beyond t* = 2.4 the edge stays on the crown, but the base's fit has ended there.
    ts["D_lamella"].push_back(t >= 0.45 ? json(2.0 * 0.6 * cyw * d0 * std::sqrt(t)) : json(nullptr));
  }
  const json without = wetCase("wet_water_no_edge", "water", 998, 1.0e-3, 0.0728, 300.0, 1.0e9);
  writeTable(d / "res16", json::array({withEdge, without}));
  ASSERT_EQ(report({d / "res16"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  const std::string section = "### The lamella's edge";
  ASSERT_TRUE(contains(md, section)) << md;
  const auto row = cells(caseLine(md, section, "wet_water_edge"));
  ASSERT_EQ(row.size(), 10u) << caseLine(md, section, "wet_water_edge");
  EXPECT_EQ(row[3], "20 (0.50–2.40)");
  EXPECT_EQ(row[4], "0.500") << "n, log-log from t* = 1";
  EXPECT_NEAR(std::stod(row[6]), 0.6 * cyw, 5e-4) << "C, the exponent held at ½ (three places)";
  EXPECT_EQ(row[7], "-40.0 %");
  EXPECT_EQ(row[8], g3(0.6 * cyw) + ", " + g3(0.6 * cyw * std::sqrt(2.0)) + ", –, –")
      << "R_l/D0 at t* = 1 and 2; none after the base's fit ended";
  EXPECT_EQ(row[9], g3(cyw * (std::sqrt(0.9) - 0.6)) + ", " + g3(cyw * (std::sqrt(1.9) - 0.6 * std::sqrt(2.0))) + ", –, –");
  const auto from = md.find(section);
  const std::string table = md.substr(from, md.find("\n#", from + 1) - from);  // to the next heading
  EXPECT_FALSE(contains(table, "| wet_water_no_edge |")) << "a record without D_lamella: " << table;
}

TEST(CampaignReport, TheImpactModelIsFittedOnTheTableWithAFifthHeldOutAndMapped) {
  const fs::path d = workDir("model");
  // 13 usable rows: dry water 1-4 m/s (1 m/s deposits), dry 85 % glycerol (deposits), water
  // at 2 m/s at two contact angles, water films of δ = 0.1 at five We (splash above K = 2400);
  // one pending and one refused case that the fit must not see.
  auto dry = [](const std::string& name, double u, double factor, const char* regime) {
    json c = dryCase(name, u, factor, 0.5);
    c["regime"] = regime;
    c["N_s"] = std::string(regime) == "splash" ? 4.0 * u : 0.0;
    c["splashed_mass_fraction"] = std::string(regime) == "splash" ? 0.05 * u : 0.0;
    // sph-batch writes the contact-line diameter beside β (impact-fit reads t_star with D_base).
    json base = json::array();
    for (const auto& b : c["time_series"]["beta"]) base.push_back(b.get<double>() * c["D0"].get<double>());
    c["time_series"]["D_base"] = base;
    return c;
  };
  json cases = json::array({dry("dry_U1", 1.0, 1.05, "deposition"), dry("dry_U2", 2.0, 1.02, "splash"),
                            dry("dry_U3", 3.0, 0.97, "splash"), dry("dry_U4", 4.0, 0.95, "splash")});
  for (double theta : {60.0, 120.0}) {
    json c = dry("dry_theta" + std::to_string(int(theta)), 2.0, theta < 90 ? 1.08 : 0.92, "splash");
    c["theta_deg"] = theta;
    c["beta_laan"] = nullptr;
    cases.push_back(c);
  }
  for (double u : {2.0, 4.0}) {
    json c = dry("dry_U" + std::to_string(int(u)) + "_glycerol-85", u, 0.7, "deposition");
    c["liquid"] = "glycerol-85";
    c["rho"] = 1220.0;
    c["mu"] = 0.109;
    c["sigma"] = 0.066;
    c["D"] = c["D0"] = 2.45e-3;
    for (const char* k : {"We", "Re", "Oh", "beta_laan"}) c[k] = nullptr;
    cases.push_back(c);
  }
  for (double we : {150.0, 200.0, 230.0, 300.0, 400.0}) {
    json c = wetCase("wet_water_We" + std::to_string(int(we)), "water", 998, 1.0e-3, 0.0728, we, 2400);
    c["N_s"] = c["N_s_counted"];
    cases.push_back(c);
  }
  json pending = dryCase("dry_U5", 5.0, 1.0, 0.5);
  pending["status"] = "pending";
  cases.push_back(pending);
  writeTable(d / "res16", cases);
  // A finer level whose wet cases have only begun: 10 dry rows, one wet crown and one wet splash
  // (as D/dx = 32 after its first two wet cases). Its wet rows bracket the threshold, but the
  // hold-out never takes a group's last case, so its three held-out cases would all be dry and
  // the wet wall would have no held-out error: the model must still be fitted on D/dx = 16,
  // whose hold-out takes a wet case. (A fit on a level with one wet crown and no wet splash,
  // which cannot place the wet threshold at all, is passed over by the same rule.)
  json finer = json::array();
  for (const auto& c : cases) {
    if (c["status"] == "ok" && c["h_f"].get<double>() == 0.0) finer.push_back(c);
  }
  for (double u : {1.5, 2.5}) finer.push_back(dry("dry_U" + std::to_string(u), u, 1.0, "splash"));
  json firstWet = wetCase("wet_water_We200", "water", 998, 1.0e-3, 0.0728, 200.0, 2400);
  firstWet["N_s"] = firstWet["N_s_counted"];
  finer.push_back(firstWet);
  json firstSplash = wetCase("wet_water_We300", "water", 998, 1.0e-3, 0.0728, 300.0, 2400);
  firstSplash["N_s"] = firstSplash["N_s_counted"];
  ASSERT_EQ(firstSplash["regime"], "splash");
  finer.push_back(firstSplash);
  for (auto& c : finer) c["resolution"] = 24;
  ASSERT_EQ(finer.size(), 12u);
  writeTable(d / "res24", finer);
  ASSERT_EQ(report({d / "res16", d / "res24"}, d / "docs", d / "report.txt"), 0) << slurp(d / "report.txt");
  const std::string md = slurp(d / "docs" / "validation_campaign.md");
  ASSERT_TRUE(contains(md, "## 9. The impact model fitted on the campaign")) << md;
  EXPECT_FALSE(fs::exists(d / "docs" / "models" / "dropwall_fit_campaign_res24.json"));

  // The model file, with its side folder, where --models pointed.
  const fs::path model = d / "docs" / "models" / "dropwall_fit_campaign_res16.json";
  ASSERT_TRUE(fs::exists(model)) << md;
  const fs::path side = d / "docs" / "models" / "dropwall_fit_campaign_res16";
  for (const char* f : {"report.txt", "points.csv", "outcomes.json", "regime_map.png", "fit_beta_max.png"})
    EXPECT_TRUE(fs::exists(side / f)) << f;
  const json spec = json::parse(slurp(model));

  // The hold-out rule (campaign_model.py hold_out()) worked by hand on these rows: n = 13,
  // m = ceil(13/5) = 3; groups (wall, SPH regime): dry/splash 5 (U2, θ120, θ60 at K 1189, U3,
  // U4), dry/deposition 3 (U1 K 297, glycerol 2 m/s K 318, 4 m/s K 1277), wet/splash 3
  // (We 230, 300, 400), wet/crown 2; more groups than m: one each to the 3 largest, at
  // position floor(n_g/2) of each: θ60, glycerol 2 m/s, We 300.
  std::size_t n = 0;
  for (const auto& c : cases) n += c["status"] == "ok";
  ASSERT_EQ(n, 13u);
  const std::size_t m = (n + 4) / 5;
  const std::vector<std::string> expected{"dry_U2_glycerol-85", "dry_theta60", "wet_water_We300"};
  const auto held = spec["provenance"]["fit"]["hold_out"].get<std::vector<std::string>>();
  EXPECT_EQ(held, expected);
  EXPECT_GE(5 * held.size(), n);  // at least a fifth
  EXPECT_TRUE(contains(md, "**" + std::to_string(n) + " usable cases, " + std::to_string(n - m) + " fitted, " +
                               std::to_string(m) + " held out**"))
      << md;
  for (const auto& h : held) EXPECT_TRUE(contains(caseLine(md, "### The held-out cases", h), "| " + h + " |")) << h;

  // The held-out errors on the page are impact-fit's (fit_quality.held_out of the model file).
  const json& ho = spec["fit_quality"]["held_out"];
  ASSERT_TRUE(ho["outputs"].contains("beta_max")) << ho.dump();
  const auto row = cells(caseLine(md, "### Held-out errors per output", "beta_max"));
  ASSERT_GE(row.size(), 5u) << caseLine(md, "### Held-out errors per output", "beta_max");
  EXPECT_EQ(row[1], std::to_string(ho["outputs"]["beta_max"]["n"].get<int>()));
  EXPECT_EQ(row[2], g3(ho["outputs"]["beta_max"]["rms"].get<double>()));
  EXPECT_EQ(row[3], g3(ho["outputs"]["beta_max"]["max_abs"].get<double>()));
  // And the confusion matrix: its trace over its sum.
  int right = 0, total = 0;
  const auto mat = ho["regime_confusion"]["matrix"].get<std::vector<std::vector<int>>>();
  for (std::size_t i = 0; i < mat.size(); ++i)
    for (std::size_t j = 0; j < mat[i].size(); ++j) {
      total += mat[i][j];
      if (i == j) right += mat[i][j];
    }
  EXPECT_EQ(total, static_cast<int>(m));
  EXPECT_TRUE(contains(md, std::to_string(right) + " of " + std::to_string(total) + " held-out cases in the SPH regime"))
      << md;
  const auto t = targets(d / "docs");
  EXPECT_EQ(resultOf(t, "impact model: held-out regimes", "16"), "reported");
  // The regime map, on the page and as a file.
  EXPECT_TRUE(contains(md, "img/campaign_regime_map.png"));
  ASSERT_TRUE(fs::exists(d / "docs" / "img" / "campaign_regime_map.png"));
  EXPECT_GT(fs::file_size(d / "docs" / "img" / "campaign_regime_map.png"), 20000u);

  // The report run again on the same tables fits the same model, so it keeps the file it
  // finds, generator block and all (a committed model then changes only with its fit); a file
  // whose fit differs is replaced.
  json stale = spec;
  stale["generator"]["created"] = "2000-01-01T00:00:00Z";
  std::ofstream(model) << stale.dump(2);
  const std::string kept = slurp(model);
  ASSERT_EQ(report({d / "res16", d / "res24"}, d / "docs", d / "again.txt"), 0) << slurp(d / "again.txt");
  EXPECT_EQ(slurp(model), kept);
  stale["description"] = "another fit";
  std::ofstream(model) << stale.dump(2);
  ASSERT_EQ(report({d / "res16", d / "res24"}, d / "docs", d / "third.txt"), 0) << slurp(d / "third.txt");
  EXPECT_EQ(json::parse(slurp(model))["description"], spec["description"]);
  EXPECT_NE(json::parse(slurp(model))["generator"]["created"], "2000-01-01T00:00:00Z");
}

TEST(CampaignReport, CorrelationsThatDisagreeWithTheSolversStopTheReport) {
  const fs::path d = workDir("drift");
  json c = dryCase("dry_U2", 2.0, 1.0, 0.5);
  c["beta_laan"] = c["beta_laan"].get<double>() * 1.01;  // as if libsph's Laan had changed
  writeTable(d / "res16", json::array({c}));
  EXPECT_NE(report({d / "res16"}, d / "docs", d / "report.txt"), 0);
  EXPECT_TRUE(contains(slurp(d / "report.txt"), "drifted apart")) << slurp(d / "report.txt");
}

}  // namespace
