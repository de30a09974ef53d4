// Wet-wall drop impact benchmark (issue 6, second benchmark): the campaign's 3-D case with
// surface tension and wall adhesion on (water D = 2 mm over a film, θ = 90°, pair force
// H = 5 Δx), at a chosen resolution, timed over a fixed number of steps from the start.
// Writes one JSON record: particles (fluid, wall, mirror ghosts), steps, wall and CPU
// seconds, particle-steps per second (fluid and all, per core), neighbour-list candidates,
// the mean Δt, and the wall time to t* = 5 projected from them.
//
//   build/release/bench/impact/sph_impact_bench --resolution 24 --threads 2 --steps 40
//   build/release/bench/impact/sph_impact_bench --resolution 56 --threads 2 --steps 20 --out run.json
//   bench/run_impact_bench.sh     # the table in docs/performance.md (resumable)
//
// Projection: steps to the end = (contact time + 5 D0/U) / mean Δt of the timed steps, times
// the measured seconds per step. Δt is set by c0 = 10 U (CFL), the viscous and the capillary
// limits, which do not change while the drop spreads, so the projection holds to the extent
// that the cost per step does (the neighbour rows grow a little as the film is disturbed);
// the record says it is a projection.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "../bench_record.hpp"
#include "sph/core/version.hpp"
#include "sph/neighbours/simd.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

void usage() {
  std::cerr << "usage: sph_impact_bench [--resolution D/dx] [--speed U] [--film H_F] [--symmetry mirror|full]\n"
               "                        [--threads N] [--steps N] [--end-time-star T] [--skin RATIO] [--simd NAME]\n"
               "                        [--out FILE.json]\n"
               "  defaults: D/dx 24, U 3 m/s, film 0.4 mm (delta = 0.2), mirror, 1 thread, 30 steps, t* 5, skin 0.15 h\n";
}

}  // namespace

int main(int argc, char** argv) {
  sph::ImpactSpec spec;
  spec.name = "impact-bench";
  spec.dimension = sph::Dimension::Three;
  spec.diameter = 2.0e-3;
  spec.speed = 3.0;
  spec.filmThickness = 4.0e-4;
  spec.resolution = 24.0;
  spec.mirrorSymmetry = true;
  int threads = 1;
  long steps = 30;
  double endTimeStar = 5.0;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--resolution") spec.resolution = std::stod(value());
      else if (a == "--speed") spec.speed = std::stod(value());
      else if (a == "--film") spec.filmThickness = std::stod(value());
      else if (a == "--symmetry") {
        const std::string s = value();
        if (s != "mirror" && s != "full") throw std::runtime_error("must be mirror or full, got " + s);
        spec.mirrorSymmetry = s == "mirror";
      } else if (a == "--threads") threads = std::stoi(value());
      else if (a == "--steps") steps = std::stol(value());
      else if (a == "--end-time-star") endTimeStar = std::stod(value());
      else if (a == "--skin") spec.numerics.skinRatio = std::stod(value());
      else if (a == "--simd") sph::simd::setActive(sph::simd::parse(value()));
      else if (a == "--out") out = value();
      else {
        usage();
        return 2;
      }
    } catch (const std::exception& e) {
      std::cerr << a << ": " << e.what() << "\n";
      return 2;
    }
  }
  if (threads < 1 || steps < 1) {
    std::cerr << "--threads and --steps must be >= 1\n";
    return 2;
  }
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  spec.endTimeStar = endTimeStar;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  sph::ImpactCase impact;
  try {
    impact = sph::buildImpactCase(spec);
  } catch (const std::exception& e) {
    std::cerr << "impact case: " << e.what() << "\n";
    return 2;
  }
  sph::Simulation sim(impact.config);
  const auto t1 = clock::now();
  const double cpu0 = bench::cpuSeconds();
  const double time0 = sim.time();
  const long rebuilds0 = sim.neighbours().rebuilds();
  for (long s = 0; s < steps; ++s) sim.step();
  const auto t2 = clock::now();
  const double cpu = bench::cpuSeconds() - cpu0;
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  const double wall = std::chrono::duration<double>(t2 - t1).count();
  const double meanDt = (sim.time() - time0) / static_cast<double>(steps);

  const auto& ps = sim.particles();
  const std::size_t fluid = ps.fluidCount(), owned = ps.ownedFluidCount(), walls = ps.wallCount();
  const auto& list = sim.neighbours().list();
  double candidates = 0.0;
  for (std::size_t a = 0; a < owned; ++a) candidates += static_cast<double>(list.of(a).size());
  const double endTime = impact.contactTime + endTimeStar * impact.effectiveDiameter / impact.normalSpeed;
  const double projectedSteps = endTime / meanDt;
  const double secondsPerStep = wall / static_cast<double>(steps);
  const double ownedSteps = static_cast<double>(owned) * static_cast<double>(steps);
  const double allSteps = static_cast<double>(owned + walls) * static_cast<double>(steps);
  char json[4096];
  std::snprintf(
      json, sizeof json,
      "{\n  \"benchmark\": \"wet-wall-impact-3d\",\n  \"version\": \"%s\",\n  \"git_commit\": \"%s\",\n"
      "  \"host\": \"%s\",\n  \"cpu\": \"%s\",\n"
      "  \"threads\": %d,\n  \"simd\": \"%s\",\n  \"resolution\": %.6g,\n  \"speed_m_per_s\": %.6g,\n"
      "  \"film_thickness_m\": %.6g,\n  \"symmetry\": \"%s\",\n  \"skin_ratio\": %.6g,\n"
      "  \"fluid_particles\": %zu,\n  \"mirror_ghosts\": %zu,\n  \"wall_particles\": %zu,\n"
      "  \"particles\": %zu,\n  \"steps\": %ld,\n  \"list_rebuilds\": %ld,\n  \"setup_s\": %.6g,\n"
      "  \"wall_s\": %.6g,\n  \"cpu_s\": %.6g,\n  \"seconds_per_step\": %.6g,\n"
      "  \"fluid_particle_steps_per_s\": %.6g,\n  \"fluid_particle_steps_per_s_per_core\": %.6g,\n"
      "  \"fluid_particle_steps_per_cpu_s\": %.6g,\n  \"particle_steps_per_s_per_core\": %.6g,\n"
      "  \"candidates_per_fluid_particle\": %.5g,\n  \"mean_dt_s\": %.6g,\n  \"end_time_star\": %.6g,\n"
      "  \"end_time_s\": %.6g,\n  \"projected_steps\": %.0f,\n  \"projected_wall_s\": %.6g\n}\n",
      sph::kVersion, sph::kGitCommit, bench::hostName().c_str(), bench::cpuModel().c_str(), threads, sph::simd::name(sph::simd::active()).c_str(), spec.resolution,
      spec.speed, spec.filmThickness, spec.mirrorSymmetry ? "mirror" : "full", spec.numerics.skinRatio, owned, fluid - owned, walls,
      ps.size(), steps, sim.neighbours().rebuilds() - rebuilds0, setup, wall, cpu, secondsPerStep, ownedSteps / wall,
      ownedSteps / wall / threads, ownedSteps / cpu, allSteps / wall / threads, candidates / static_cast<double>(owned),
      meanDt, endTimeStar, endTime, projectedSteps, projectedSteps * secondsPerStep);
  return bench::emitRecord(json, out);
}
