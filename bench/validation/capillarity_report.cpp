// Capillarity checks of the calibrated pair force at several resolutions (issue 3,
// docs/validation.md §2): the sessile-drop angle for each requested θ, started from another
// angle than the calibration's (sessileAngle()), and the square patch relaxing to a
// circle. One CSV row per run, appended as each finishes, so an interrupted run resumes.
// Columns check,r_over_dx,target,value,extra: for the square patch value = circularity and
// extra = max speed/(σ/μ); for a sessile drop value = angle [deg] and extra = its drift over
// the two capillary times before the samples [deg] (checks::settleAndMeasure), or value =
// "refused" when the angle lies outside the wetting calibration at that resolution.
//
//   build/release/bench/validation/sph_capillarity_report docs/data/capillarity_2d.csv
//   build/release/bench/validation/sph_capillarity_report docs/data/capillarity_3d.csv 3 [R/dx,...]
//   build/release/bench/validation/sph_capillarity_report docs/data/capillarity_2d_csf.csv 2 10,15,20 csf-free-surface
//   build/release/bench/validation/sph_capillarity_report docs/data/capillarity_3d.csv 3 12 tartakovsky-meakin-2005 30,150
//
// The 4th argument is the surface-tension model (/numerics/surface_tension/model). The CSF
// model imposes the contact angle directly (its wall condition), the pair force through the
// wetting calibration. The 5th, a list of requested angles [deg] (default 30,60,90,120,150),
// lets several processes share a resolution's sessile drops (each appends its own rows).
//
// In 3-D only the sessile angles are measured (the square patch is a 2-D check), at R/dx = 8
// unless a list is given.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "liquid_states.hpp"
#include "resumable_csv.hpp"
#include "sph/core/error.hpp"
#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace {

sph::checks::SettledAngle sessileAngle(int across, double targetDeg, bool threeD, const std::string& model,
                                       sph::bench::LiquidStates& states) {
  const double target = targetDeg * sph::kPi / 180.0;
  // The start differs from the calibration's, so the check tests it rather than replaying it:
  // the calibration was measured from 60° and 120° starts (3-D, λ ≤ 0.15: 120° and 150°, since
  // a hemisphere pulls itself off so weak a wall), the check starts from 90° (3-D, 150°:
  // from 135°).
  const double start = threeD && targetDeg >= 150.0 ? 135.0 : 90.0;
  sph::CaseConfig config = threeD ? sph::cases::sessileDrop3D(across, start * sph::kPi / 180.0, std::nullopt, target)
                                  : sph::cases::sessileDrop2D(across, start * sph::kPi / 180.0, std::nullopt, target);
  config.numerics.surfaceTension.model = model;
  sph::Simulation sim(config, sph::cases::staticDropInitialState(config));
  return sph::bench::settledSessileAngle(sim, states);  // as the wetting calibration read it
}

}  // namespace

int main(int argc, char** argv) {
  const std::string csv = argc > 1 ? argv[1] : "docs/data/capillarity_2d.csv";
  const bool threeD = argc > 2 && std::string(argv[2]) == "3";
  const std::string model = argc > 4 ? argv[4] : "tartakovsky-meakin-2005";
  std::vector<int> resolutions = threeD ? std::vector<int>{8} : std::vector<int>{10, 15, 20};
  if (argc > 3) {
    resolutions.clear();
    std::stringstream list(argv[3]);
    for (std::string item; std::getline(list, item, ',');) resolutions.push_back(std::stoi(item));
  }
  std::vector<int> targets{30, 60, 90, 120, 150};
  if (argc > 5) {
    targets.clear();
    for (const std::string& item : sph::bench::splitCommas(argv[5])) targets.push_back(std::stoi(item));
  }
  sph::bench::ResumableCsv table(csv, "check,r_over_dx,target,value,extra", 3);
  for (int across : resolutions) {
    if (!threeD) {
      const std::string key = sph::bench::ResumableCsv::key("square_patch", across, 1);
      if (!table.done(key)) {
        std::printf("square patch, R/dx = %d ...\n", across);
        std::fflush(stdout);
        sph::CaseConfig config = sph::cases::squarePatch2D(across);
        config.numerics.surfaceTension.model = model;
        sph::Simulation sim(config, sph::cases::staticDropInitialState(config));
        sim.advanceTo(8.0);
        const double circularity = sph::checks::outlineShape2D(sim).circularity();
        const double spurious = sim.stats().maxSpeed / (config.fluid.surfaceTension / config.fluid.viscosity);
        table.append(key, sph::bench::ResumableCsv::key(circularity, spurious));
        std::printf("  circularity %.4f, max speed / (sigma/mu) %.2e\n", circularity, spurious);
      }
    }
    for (int target : targets) {
      const std::string key = sph::bench::ResumableCsv::key("sessile_angle", across, target);
      if (table.done(key)) continue;
      std::printf("sessile drop, theta = %d deg, R/dx = %d ...\n", target, across);
      std::fflush(stdout);
      sph::bench::LiquidStates states(csv, key);
      try {
        sph::checks::SettledAngle r = sessileAngle(across, target, threeD, model, states);
        // A drop spread into a film thinner than the measure's band has no cap whose fitted
        // centre lies below it: the measure clamps to 180°. Recorded as nan ("no cap").
        if (r.angle >= 179.9) r.angle = std::nan("");
        table.append(key, sph::bench::ResumableCsv::key(r.angle, r.drift));
        std::printf("  measured %.1f deg after %g capillary times (%+.1f deg over the two before)\n", r.angle,
                    r.settleTime, r.drift);
      } catch (const sph::ConfigError& e) {
        // Outside the calibrated range at this resolution: recorded, so the report says the
        // solver refuses the request there (surface_tension_report.py names the range).
        table.append(key, sph::bench::ResumableCsv::key("refused", ""));
        std::printf("  refused: %s\n", e.what());
      }
    }
  }
  return 0;
}
