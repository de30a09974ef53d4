// Solver throughput: fluid particle-steps per second for a 3-D box of water at rest in a
// tank with walls (Adami 2012 walls, cubic spline h = 1.3 Δx, Fourtakas density diffusion),
// at ~30k, ~300k and ~1M fluid particles and 1 and 2 threads. docs/performance.md holds the
// results; regenerate them with
//
//   bench/run_throughput.sh            # builds Release, runs, rewrites docs/performance.md
//
// or run this program directly:
//
//   build/release/bench/throughput/sph_throughput_bench --benchmark_counters_tabular=true
//
// A benchmark measures speed; the physics of this case is checked by the hydrostatic test.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/simulation/simulation.hpp"

namespace {

// A cube of water n particles on a side, at hydrostatic rest in a closed tank.
sph::CaseConfig waterCube(int n) {
  using namespace sph;
  CaseConfig c;
  c.name = "throughput-cube";
  const Real dx = 0.01;
  const Real side = n * dx;
  c.numerics.dimension = Dimension::Three;
  c.numerics.spacing = dx;
  c.numerics.densityDiffusion.model = "fourtakas-2019";
  c.fluid.soundSpeed = 10.0 * std::sqrt(9.81 * side);
  c.gravity = Vec3(0, 0, -9.81);
  scenario::FluidBlock water;
  water.max = Vec3(side, side, side);
  water.hydrostatic = true;
  c.geometry.fluid.push_back(water);
  scenario::WallBlock tank;
  tank.max = Vec3(side, side, side);
  tank.faces = {true, true, true, true, true, false};
  c.geometry.walls.push_back(tank);
  c.geometry.domain.min = Vec3(-0.1 * side - 5 * dx, -0.1 * side - 5 * dx, -0.1 * side - 5 * dx);
  c.geometry.domain.max = Vec3(1.1 * side + 5 * dx, 1.1 * side + 5 * dx, 1.5 * side);
  c.run.endTime = 1.0;
  return c;
}

void BM_WaterCubeStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  sph::Simulation sim(waterCube(n));
  // Warm up: a few steps so the neighbour list has aged as in a real run.
  for (int i = 0; i < 3; ++i) sim.step();
  const long rebuildsBefore = sim.neighbours().rebuilds();
  for (auto _ : state) {
    sim.step();
  }
  const double fluid = static_cast<double>(sim.particles().fluidCount());
  state.counters["fluid"] = fluid;
  state.counters["walls"] = static_cast<double>(sim.particles().wallCount());
  state.counters["threads"] = threads;
  state.counters["candidates_per_particle"] = sim.neighbours().meanCandidates();
  state.counters["rebuilds_per_step"] =
      static_cast<double>(sim.neighbours().rebuilds() - rebuildsBefore) / static_cast<double>(state.iterations());
  // Fluid particle-steps per second (wall-clock) and per second per core.
  state.counters["fluid_particle_steps_per_s"] =
      benchmark::Counter(fluid * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["per_core"] = benchmark::Counter(fluid * static_cast<double>(state.iterations()) / threads,
                                                  benchmark::Counter::kIsRate);
}

// 31³ ≈ 30k, 67³ ≈ 300k, 100³ = 1M fluid particles; 1 and 2 threads.
BENCHMARK(BM_WaterCubeStep)
    ->ArgsProduct({{31, 67, 100}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
