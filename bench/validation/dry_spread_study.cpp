// Resolution and wall-ratio study of the 3-D dry-wall impact of the default suite
// (DryWallImpact3D: water, D = 2 mm, U = 2 m/s, θ = 90°, quarter domain, t* = 3): β_max for
// each D/Δx and each wall ratio λ given, the wall's λ set directly
// (WallBlock::wallRatioOverride) or, for "table", from the shipped wetting calibration at
// θ = 90°. One row per run, resumable (a run already in TABLE is skipped), so the study can be
// stopped and continued. docs/validation.md §3, "Resolution of the lamella", is built on it.
//
//   build/release/bench/validation/sph_dry_spread_study docs/data/dry_spread_3d.csv
//       table,0.482,0.523 16,24,32,40,48 [U] [STATES_DIR]   (one command line)
//
// Columns: U [m/s], D/dx, lambda (the key), then
// - beta_max, t_star_max, beta_max_reached: the outcome definitions (3-D: the coverage front);
// - beta_laan: Laan et al. (2014) for the run's We and Re;
// - layers_at_max = (2/3) (D/Δx) / β_max²: the mean thickness in particle layers of a disc
//   of the drop's volume and diameter β_max D — below ~2 the lamella is not resolved;
// - t_star_breakup: first frame after β_max with β < β_max / 2 (the lamella tore: no
//   annulus is half wet any more), empty if none;
// - bodies_at_max: liquid bodies at β_max (a resolved lamella is one body and a few drops);
// - steps, wall_s.
// With STATES_DIR each run also writes STATES_DIR/lambda_<λ>_res<D/dx>_U<U>.csv: the quarter
// drop's liquid positions at every output frame (t_star,x,y,z [m], wall at z = 0).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "resumable_csv.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s TABLE LAMBDA|table[,...] D/DX[,...] [U] [STATES_DIR]\n", argv[0]);
    return 2;
  }
  const std::string speedText = argc > 4 ? argv[4] : "2";
  const std::string statesDir = argc > 5 ? argv[5] : "";
  if (!statesDir.empty()) std::filesystem::create_directories(statesDir);
  sph::bench::ResumableCsv table(argv[1],
                                 "U,resolution,lambda,beta_max,t_star_max,beta_max_reached,beta_laan,"
                                 "layers_at_max,t_star_breakup,bodies_at_max,steps,wall_s",
                                 3);
  for (const std::string& resolutionText : sph::bench::splitCommas(argv[3])) {
    for (const std::string& lambdaText : sph::bench::splitCommas(argv[2])) {
      const std::string key = sph::bench::ResumableCsv::key(speedText, resolutionText, lambdaText);
      if (table.done(key)) continue;
      sph::ImpactSpec s;
      s.dimension = sph::Dimension::Three;
      s.diameter = 2.0e-3;
      s.speed = std::stod(speedText);
      s.resolution = std::stoi(resolutionText);
      s.endTimeStar = 3.0;
      s.outputIntervalStar = 0.1;
      s.mirrorSymmetry = true;
      sph::ImpactCase c = sph::buildImpactCase(s);
      if (lambdaText != "table") {
        for (auto& wall : c.config.geometry.walls) wall.wallRatioOverride = std::stod(lambdaText);
      }
      sph::diagnostics::ImpactOutcomeAccumulator outcome(c.geometry, c.settings);
      std::ofstream states;
      if (!statesDir.empty()) {
        states.open(statesDir + "/lambda_" + lambdaText + "_res" + resolutionText + "_U" + speedText + ".csv");
        states << "t_star,x,y,z\n";
      }
      const double wallZ = c.geometry.wallHeight;
      auto onFrame = [&](const sph::Simulation& sim, const sph::diagnostics::FrameOutcome& f) {
        std::fprintf(stderr, "  U %s D/dx %s lambda %s: t* %.2f beta %.4f H_apex/dx %.2f bodies %zu\n",
                     speedText.c_str(), resolutionText.c_str(), lambdaText.c_str(), f.timeStar, f.beta,
                     f.apexHeight ? *f.apexHeight / c.geometry.dx : -1.0, f.bodies);
        if (!states.is_open()) return;
        const auto& x = sim.particles().x();
        char line[112];
        for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
          std::snprintf(line, sizeof line, "%.3f,%.7g,%.7g,%.7g\n", f.timeStar, x[i].x(), x[i].y(), x[i].z() - wallZ);
          states << line;
        }
      };
      const auto start = std::chrono::steady_clock::now();
      const long steps = sph::runImpact(c, outcome, onFrame);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto sum = outcome.summary();
      const auto& series = outcome.series();
      std::optional<double> breakup;
      std::size_t bodiesAtMax = 0;
      bool pastMax = false;
      for (const auto& f : series) {
        if (f.time == sum.betaMaxTime) {
          pastMax = true;
          bodiesAtMax = f.bodies;
        } else if (pastMax && !breakup && f.beta < 0.5 * sum.betaMax) {
          breakup = f.timeStar;
        }
      }
      const double layers = (2.0 / 3.0) * s.resolution / (sum.betaMax * sum.betaMax);
      char breakupText[32] = "";
      if (breakup) std::snprintf(breakupText, sizeof breakupText, "%.2f", *breakup);
      char rest[256];
      std::snprintf(rest, sizeof rest, "%.4f,%.2f,%d,%.4f,%.3f,%s,%zu,%ld,%.0f", sum.betaMax, sum.betaMaxTimeStar,
                    sum.betaMaxReached ? 1 : 0, sph::laanMaxSpread(c.groups.we, c.groups.re), layers, breakupText,
                    bodiesAtMax, steps, wall);
      table.append(key, rest);
      std::printf("%s,%s\n", key.c_str(), rest);
      std::fflush(stdout);
    }
  }
  return 0;
}
