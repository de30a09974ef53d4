// Does the film of a wet-wall impact stay at rest without the drop? For each film thickness
// in particle layers, contact angle and density-diffusion model given, the film of the
// impact case (water, D = 2 mm, the given D/Δx and U: the impact's Δx, c0, wall λ,
// pair-force range, wall treatment) alone on a periodic patch (sph::filmAtRest) is run for
// END_MS milliseconds and its largest liquid speed followed. One row per run, resumable (a
// run already in TABLE is skipped). docs/validation.md, "Thin films at rest", is built on it.
//
//   build/release/bench/validation/sph_film_at_rest docs/data/film_at_rest.csv 3 16
//       2,3,4,5 30,90 molteni-colagrossi-2009 [END_MS] [U] [HALF_CELLS]   (one command line;
//   END_MS default 10, U 1.5 m/s, HALF_CELLS 32 in 2-D and 16 in 3-D)
//
// Columns: dimension, D/dx, layers, theta_deg, diffusion, U, end_ms (the run's length; the
// key), then
// - dx [m], h_f [m], c0 [m/s], H/dx;
// - tau_dx = sqrt(rho dx^3 / sigma) [s], the capillary time of one particle layer;
// - t_unstable [s]: first output time at which the largest speed exceeds u_limit = 0.1 m/s
//   (empty: stayed below to the end), t_unstable / tau_dx; t_diverged [s]: when the run
//   failed (a particle left the domain, NaN), empty if it did not;
// - u_max_first [m/s]: the largest speed over the first tenth of the run (the film relaxing
//   from its lattice start), u_max [m/s]: over the whole run, u_end [m/s];
// - steps, wall_s.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "resumable_csv.hpp"
#include "sph/core/error.hpp"
#include "sph/diagnostics/flow_stats.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

constexpr double kSpeedLimit = 0.1;  // [m/s]: a film at rest that moves this fast is not at rest

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr,
                 "usage: %s TABLE DIM D/DX LAYERS[,...] THETA_DEG[,...] DIFFUSION[,...] [END_MS] [U] [HALF_CELLS]\n",
                 argv[0]);
    return 2;
  }
  const std::string dimText = argv[2], resolutionText = argv[3];
  const std::string endText = argc > 7 ? argv[7] : "10";
  const double endMs = std::stod(endText);
  const std::string speedText = argc > 8 ? argv[8] : "1.5";
  const int halfCells = argc > 9 ? std::stoi(argv[9]) : (dimText == "2" ? 32 : 16);
  sph::bench::ResumableCsv table(argv[1],
                                 "dimension,resolution,layers,theta_deg,diffusion,U,end_ms,dx,h_f,c0,H_over_dx,tau_dx,"
                                 "t_unstable,t_unstable_over_tau,t_diverged,u_max_first,u_max,u_end,steps,wall_s",
                                 7);
  for (const std::string& diffusion : sph::bench::splitCommas(argv[6])) {
    for (const std::string& thetaText : sph::bench::splitCommas(argv[5])) {
      for (const std::string& layersText : sph::bench::splitCommas(argv[4])) {
        const std::string key =
            sph::bench::ResumableCsv::key(dimText, resolutionText, layersText, thetaText, diffusion, speedText, endText);
        if (table.done(key)) continue;
        sph::ImpactSpec s;
        s.name = "film";
        s.dimension = dimText == "2" ? sph::Dimension::Two : sph::Dimension::Three;
        s.diameter = 2.0e-3;
        s.speed = std::stod(speedText);
        s.resolution = std::stod(resolutionText);
        s.contactAngle = std::stod(thetaText) * sph::kPi / 180.0;
        const double dx = s.diameter / s.resolution;
        s.filmThickness = std::stoi(layersText) * dx;
        s.numerics.densityDiffusion.model = diffusion;
        const double end = endMs * 1e-3;
        const sph::CaseConfig cfg = sph::filmAtRest(s, halfCells, end, end / 100.0);
        const double tau = std::sqrt(s.liquid.density * dx * dx * dx / s.liquid.surfaceTension);
        sph::Simulation sim(cfg);
        double uFirst = 0.0, uMax = 0.0, uEnd = 0.0;
        std::string unstable, unstableOverTau, diverged;
        const auto start = std::chrono::steady_clock::now();
        try {
          for (int k = 1; k <= 100; ++k) {
            sim.advanceTo(k * end / 100.0);
            uEnd = sph::diagnostics::flowStats(sim.particles(), s.liquid.density).maxSpeed;
            uMax = std::max(uMax, uEnd);
            if (k <= 10) uFirst = std::max(uFirst, uEnd);
            if (unstable.empty() && uEnd > kSpeedLimit) {
              char t[64];
              std::snprintf(t, sizeof t, "%.4g", sim.time());
              unstable = t;
              std::snprintf(t, sizeof t, "%.1f", sim.time() / tau);
              unstableOverTau = t;
            }
          }
        } catch (const sph::NumericalError& e) {
          std::fprintf(stderr, "  %s: diverged at t = %g s: %s\n", key.c_str(), sim.time(), e.what());
          if (unstable.empty()) {
            char t[64];
            std::snprintf(t, sizeof t, "%.4g", sim.time());
            unstable = t;
            std::snprintf(t, sizeof t, "%.1f", sim.time() / tau);
            unstableOverTau = t;
          }
          char t[64];
          std::snprintf(t, sizeof t, "%.4g", sim.time());
          diverged = t;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        char rest[512];
        std::snprintf(rest, sizeof rest, "%.6g,%.6g,%.4g,%.3g,%.4g,%s,%s,%s,%.3g,%.3g,%.3g,%ld,%.0f", dx,
                      s.filmThickness, cfg.fluid.soundSpeed, cfg.numerics.surfaceTension.rangeRatio, tau,
                      unstable.c_str(), unstableOverTau.c_str(), diverged.c_str(), uFirst, uMax, uEnd, sim.stepCount(), wall);
        table.append(key, rest);
        std::printf("%s,%s\n", key.c_str(), rest);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
