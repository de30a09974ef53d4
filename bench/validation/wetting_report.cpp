// Wetting calibration of the Tartakovsky–Meakin pair force (issue 3): the static contact
// angle of a sessile drop for each wall ratio λ = s_lw/s_ll, from two starting shapes, a cap
// at 60° and one at 120°, so contact-line pinning shows as a band (3-D, λ ≤ 0.15: 120° and
// 150°, since a drop released at 60° on so weak a wall pulls itself off it). One CSV row per run,
// appended as each finishes, so an interrupted sweep resumes where it stopped; several
// processes may share the sweep by each taking a part of the λ list. The liquid's positions
// at the measured instants are saved beside the table (liquid_states.hpp), so
// sph_sessile_remeasure can recompute the angles when the measure changes.
// bench/validation/surface_tension_report.py turns the rows into the calibration table.
//
//   build/release/bench/validation/sph_wetting_report docs/data/sessile_2d.csv [R/dx]
//   build/release/bench/validation/sph_wetting_report docs/data/sessile_3d.csv 10 3 [λ,λ,...] [start°]
//
// A given start applies to every λ of the list.
//
// 3-D runs use the strength factor 1/0.877 = 1.140, an early mean of docs/data/laplace_3d.csv
// (the calibrated one is 1.192): λ is a ratio of strengths, so θ(λ) should not depend on it,
// and the 3-D sessile checks, which run with the calibrated factor, test that it does not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "liquid_states.hpp"
#include "resumable_csv.hpp"
#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/validation_checks.hpp"

int main(int argc, char** argv) {
  const std::string csv = argc > 1 ? argv[1] : "docs/data/sessile_2d.csv";
  const int across = argc > 2 ? std::atoi(argv[2]) : 10;
  const bool threeD = argc > 3 && std::string(argv[3]) == "3";
  std::vector<double> lambdas{0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.75, 0.9, 1.05, 1.2, 1.4};
  if (threeD) lambdas = {0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 0.9, 1.0, 1.1};
  if (argc > 4) {
    lambdas.clear();
    std::stringstream list(argv[4]);
    for (std::string item; std::getline(list, item, ',');) lambdas.push_back(std::stod(item));
  }
  const auto startsFor = [&](double lambda) {
    if (argc > 5) return std::vector<int>{std::stoi(argv[5])};
    return threeD && lambda <= 0.15 + 1e-9 ? std::vector<int>{120, 150} : std::vector<int>{60, 120};
  };
  const double range = 5.0;
  sph::bench::ResumableCsv table(csv, "range_ratio,r_over_dx,wall_ratio,start,contact_angle_deg,max_speed,steps,settle_time,drift_deg", 4);
  for (double lambda : lambdas) {
    for (int start : startsFor(lambda)) {
      const std::string key = sph::bench::ResumableCsv::key(range, across, lambda, start);
      if (table.done(key)) continue;
      std::printf("running lambda = %g from %d deg, R/dx = %d ...\n", lambda, start, across);
      std::fflush(stdout);
      const double startAngle = start * sph::kPi / 180.0;
      sph::CaseConfig config = threeD ? sph::cases::sessileDrop3D(across, startAngle, lambda, std::nullopt, range)
                                      : sph::cases::sessileDrop2D(across, startAngle, lambda, std::nullopt, range);
      if (threeD) config.numerics.surfaceTension.strengthFactorOverride = 1.0 / 0.877;  // see the header
      sph::Simulation sim(config, sph::cases::staticDropInitialState(config));
      sph::bench::LiquidStates states(csv, key);
      const sph::checks::SettledAngle settled = sph::bench::settledSessileAngle(sim, states);
      double theta = settled.angle;
      // A drop that wets out to the plate's edge has no cap angle (the fit would see the film's
      // rim): recorded as nan, and the calibration skips it.
      double reach = 0.0;
      for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
        const sph::Vec3& x = sim.particles().x()[i];
        reach = std::max({reach, std::abs(x.x()), std::abs(x.y())});
      }
      const double plateEdge = config.geometry.walls.front().max.x() - range * config.numerics.spacing;
      if (threeD && reach > plateEdge) theta = std::nan("");
      table.append(key, sph::bench::ResumableCsv::key(theta, sim.stats().maxSpeed, sim.stepCount(), settled.settleTime,
                                                      settled.drift));
      std::printf("  contact angle = %.1f deg\n", theta);
    }
  }
  return 0;
}
