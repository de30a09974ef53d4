// SPHERIC Test 2 dam break (Kleefsman et al. 2005), the benchmark of issue 6: a 1.228 ×
// 1.0 × 0.55 m water column against the x = 3.22 m wall of a 3.22 × 1.0 × 1.0 m tank, with
// a 0.16 × 0.40 × 0.16 m box on the floor at x = 0.66, y = 0.30. Runs a fixed physical
// time and writes one JSON record: physical seconds per wall second, fluid particle-steps
// per second (and per core), neighbours per fluid particle, steps and list rebuilds.
//
//   build/release/bench/spheric/sph_spheric_dam_break --dp 0.02 --threads 2 --end-time 0.0233
//   build/release/bench/spheric/sph_spheric_dam_break --dp 0.01 --threads 1 --out run.json
//   bench/run_spheric.sh          # the table in docs/performance.md (resumable)
//
// Settings follow the issue and the DualSPHysics reference run: cubic spline h = 1.3 dp,
// c0 = 20 √(g · 0.55), CFL 0.2, Fourtakas density diffusion δ = 0.1, ρ0 = 1000, g = 9.81,
// μ = 1e-3 (Morris), Adami walls; the tank is open at the top (the water never reaches it).
// The timing covers the time stepping only; building the particles and the first list is
// reported apart (setup_s).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <sys/utsname.h>

#include "../bench_record.hpp"
#include "sph/core/version.hpp"
#include "sph/neighbours/simd.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

sph::CaseConfig sphericDamBreak(sph::Real dp, const std::string& wallTreatment) {
  using namespace sph;
  const Real g = 9.81, height = 0.55;
  CaseConfig c;
  c.name = "spheric-test2-dam-break";
  c.numerics.dimension = Dimension::Three;
  c.numerics.spacing = dp;
  c.numerics.smoothingRatio = 1.3;
  c.numerics.kernel = "cubic-spline";
  c.numerics.wallTreatment = wallTreatment;
  c.numerics.cfl = 0.2;
  c.numerics.densityDiffusion.model = "fourtakas-2019";
  c.numerics.densityDiffusion.delta = 0.1;
  c.fluid.density = 1000.0;
  c.fluid.viscosity = 1.0e-3;
  c.fluid.soundSpeed = 20.0 * std::sqrt(g * height);
  c.gravity = Vec3(0, 0, -g);
  scenario::FluidBlock water;
  water.min = Vec3(3.22 - 1.228, 0.0, 0.0);
  water.max = Vec3(3.22, 1.0, height);
  water.hydrostatic = true;
  c.geometry.fluid.push_back(water);
  scenario::WallBlock tank;
  tank.min = Vec3(0, 0, 0);
  tank.max = Vec3(3.22, 1.0, 1.0);
  tank.faces = {true, true, true, true, true, false};
  c.geometry.walls.push_back(tank);
  scenario::WallBlock obstacle;
  obstacle.shape = scenario::WallShape::Box;
  obstacle.min = Vec3(0.66, 0.30, 0.0);
  obstacle.max = Vec3(0.66 + 0.16, 0.30 + 0.40, 0.16);
  c.geometry.walls.push_back(obstacle);
  const Real margin = 0.1;
  c.geometry.domain.min = Vec3(-margin, -margin, -margin);
  c.geometry.domain.max = Vec3(3.22 + margin, 1.0 + margin, 1.0 + margin);
  c.run.endTime = 1.0;
  return c;
}

void usage() {
  std::cerr << "usage: sph_spheric_dam_break [--dp M] [--threads N] [--end-time S] [--walls adami-2012|dynamic-boundary]"
               " [--simd scalar|sse2|avx2|avx512] [--out FILE.json]\n"
               "  --simd: the vector width of the pair-batch kernels (default: the widest this CPU has)\n";
}

}  // namespace

int main(int argc, char** argv) {
  double dp = 0.02, endTime = 0.0233;
  int threads = 1;
  std::string out, walls = "adami-2012";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--dp") dp = std::stod(value());
    else if (a == "--threads") threads = std::stoi(value());
    else if (a == "--end-time") endTime = std::stod(value());
    else if (a == "--walls") walls = value();
    else if (a == "--out") out = value();
    else if (a == "--simd") {
      try {
        sph::simd::setActive(sph::simd::parse(value()));
      } catch (const std::exception& e) {
        std::cerr << "--simd: " << e.what() << "\n";
        return 2;
      }
    }
    else {
      usage();
      return 2;
    }
  }
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  sph::Simulation sim(sphericDamBreak(dp, walls));
  const auto t1 = clock::now();
  const long rebuilds0 = sim.neighbours().rebuilds();
  const double cpu0 = bench::cpuSeconds();
  sim.advanceTo(endTime);
  const auto t2 = clock::now();
  const double cpu = bench::cpuSeconds() - cpu0;
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  const double wall = std::chrono::duration<double>(t2 - t1).count();

  // Neighbours per fluid particle: list entries within the kernel support (fluid + wall),
  // and list candidates (support + skin), at the end of the run.
  const auto& ps = sim.particles();
  const auto& x = ps.x();
  const auto& list = sim.neighbours().list();
  const double support = sim.neighbours().cutoff();
  const std::size_t fluid = ps.fluidCount();
  double within = 0.0, candidates = 0.0;
  for (std::size_t a = 0; a < fluid; ++a) {
    for (const std::uint32_t b : list.of(a)) {
      candidates += 1.0;
      if ((x[a] - x[b]).squaredNorm() < support * support) within += 1.0;
    }
  }
  const double steps = static_cast<double>(sim.stepCount());
  const double fps = static_cast<double>(fluid) * steps / wall;
  const auto stats = sim.stats();
  utsname un{};
  uname(&un);
  char json[4096];
  std::snprintf(json, sizeof json,
                "{\n  \"benchmark\": \"spheric-test2-dam-break\",\n  \"version\": \"%s\",\n  \"git_commit\": \"%s\",\n"
                "  \"host\": \"%s\",\n  \"cpu\": \"%s\",\n  \"cpus\": %u,\n  \"kernel_release\": \"%s\",\n"
                "  \"dp_m\": %.6g,\n  \"threads\": %d,\n  \"simd\": \"%s\",\n  \"walls\": \"%s\",\n  \"end_time_s\": %.9g,\n"
                "  \"fluid_particles\": %zu,\n  \"wall_particles\": %zu,\n  \"steps\": %.0f,\n"
                "  \"list_rebuilds\": %ld,\n  \"setup_s\": %.6g,\n  \"wall_s\": %.6g,\n  \"cpu_s\": %.6g,\n"
                "  \"fluid_particle_steps_per_cpu_s\": %.6g,\n"
                "  \"physical_s_per_wall_s\": %.6g,\n  \"fluid_particle_steps_per_s\": %.6g,\n"
                "  \"fluid_particle_steps_per_s_per_core\": %.6g,\n  \"neighbours_per_fluid_particle\": %.4g,\n"
                "  \"candidates_per_fluid_particle\": %.4g,\n  \"max_speed_m_per_s\": %.6g,\n"
                "  \"max_density_error\": %.17g,\n  \"kinetic_energy_J\": %.17g\n}\n",
                sph::kVersion, sph::kGitCommit, bench::hostName().c_str(), bench::cpuModel().c_str(),
                std::thread::hardware_concurrency(), un.release, dp, threads,
                sph::simd::name(sph::simd::active()).c_str(), walls.c_str(), sim.time(), fluid,
                ps.wallCount(), steps, sim.neighbours().rebuilds() - rebuilds0, setup, wall, cpu,
                static_cast<double>(fluid) * steps / cpu, sim.time() / wall, fps,
                fps / threads, within / static_cast<double>(fluid), candidates / static_cast<double>(fluid),
                stats.maxSpeed, stats.maxDensityError, stats.kineticEnergy);
  return bench::emitRecord(json, out);
}
