// Run control: restart reproduces an uninterrupted run bit for bit; 1 and 2 threads agree;
// a diverging run stops with an error naming the step, the particle and the quantity.
#include <gtest/gtest.h>

#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/simulation/standard_cases.hpp"
#include "sph/core/error.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {
namespace {

InitialState snapshotOf(const Simulation& sim) {
  const auto& ps = sim.particles();
  InitialState s;
  s.particles.assign(ps.x(), ps.v(), ps.a(), ps.rho(), ps.p(), ps.m(), ps.kind(), ps.id());
  s.time = sim.time();
  s.step = sim.stepCount();
  s.hasAcceleration = true;
  return s;
}

void expectBitwiseEqual(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x()[i], b.x()[i]) << "particle " << i;
    ASSERT_EQ(a.v()[i], b.v()[i]) << "particle " << i;
    ASSERT_EQ(a.rho()[i], b.rho()[i]) << "particle " << i;
    ASSERT_EQ(a.p()[i], b.p()[i]) << "particle " << i;
  }
}

class Restart : public ::testing::TestWithParam<std::string> {};

TEST_P(Restart, FromAMidRunStateEqualsTheUninterruptedRunBitForBit) {
  const CaseConfig config = cases::damBreak2D(GetParam());
  // The uninterrupted run keeps the same schedule of stops (a checkpoint at 0.02 s): the
  // step that lands on a stop is shortened, so the schedule is part of the run.
  Simulation full(config);
  full.advanceTo(0.02);
  full.advanceTo(0.05);
  Simulation first(config);
  first.advanceTo(0.02);
  Simulation resumed(config, snapshotOf(first));
  resumed.advanceTo(0.05);
  EXPECT_EQ(resumed.stepCount(), full.stepCount());
  EXPECT_EQ(resumed.time(), full.time());
  expectBitwiseEqual(resumed.particles(), full.particles());
  EXPECT_GT(full.stats().maxSpeed, 0.1);  // the column really collapsed
}

INSTANTIATE_TEST_SUITE_P(WallTreatments, Restart, ::testing::Values("adami-2012", "dynamic-boundary"),
                         [](const auto& paramInfo) { return paramInfo.param == "adami-2012" ? "Adami2012" : "DynamicBoundary"; });

#ifdef _OPENMP
TEST(Threads, OneAndTwoThreadsGiveTheSameParticles) {
  const CaseConfig config = cases::damBreak2D();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  Simulation one(config);
  one.advanceTo(0.03);
  omp_set_num_threads(2);
  Simulation two(config);
  two.advanceTo(0.03);
  omp_set_num_threads(saved);
  // Each particle's sums run in a fixed neighbour order on one thread, so the results are
  // identical, not merely close.
  expectBitwiseEqual(one.particles(), two.particles());
}
#endif

TEST(Divergence, AParticleLeavingTheDomainNamesStepParticleAndQuantity) {
  CaseConfig config = cases::damBreak2D();
  config.geometry.walls.clear();  // nothing holds the column: it falls out of the domain
  Simulation sim(config);
  try {
    sim.advanceTo(1.0);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.quantity(), "position");
    EXPECT_GT(e.step(), 0);
    EXPECT_GE(e.particle(), 0);
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
  }
}

TEST(Divergence, ANonFiniteVelocityIsReportedWithItsParticle) {
  const CaseConfig config = cases::damBreak2D();
  Simulation healthy(config);
  InitialState state = snapshotOf(healthy);
  state.particles.v()[17] = Vec3(std::nan(""), 0, 0);
  const auto id = state.particles.id()[17];  // ids travel with particles when they are reordered
  Simulation sick(config, std::move(state));
  try {
    sick.step();
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.step(), 1);
    EXPECT_EQ(e.particle(), id);
  }
}

TEST(Divergence, ACollapsingTimeStepIsReported) {
  const CaseConfig config = cases::damBreak2D();
  Simulation healthy(config);
  InitialState state = snapshotOf(healthy);
  state.particles.a()[5] = Vec3(0, -1e18, 0);  // an absurd force: Δt would fall by 1e-7
  const auto id = state.particles.id()[5];
  Simulation sick(config, std::move(state));
  try {
    sick.step();
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.quantity(), "time step");
    EXPECT_EQ(e.particle(), id);
  }
}

TEST(Simulation, AdvanceToLandsExactlyOnTheRequestedTime) {
  Simulation sim(cases::damBreak2D());
  sim.advanceTo(0.0123);
  EXPECT_EQ(sim.time(), 0.0123);
  sim.advanceTo(0.0123);  // already there: no step
  EXPECT_EQ(sim.time(), 0.0123);
}

}  // namespace
}  // namespace sph
