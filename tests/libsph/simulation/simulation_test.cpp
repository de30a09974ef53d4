// Run control: restart reproduces an uninterrupted run bit for bit; 1 and 2 threads agree;
// a diverging run stops with an error naming the step, the particle and the quantity.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/simulation/standard_cases.hpp"
#include "sph/core/error.hpp"
#include "sph/neighbours/domain.hpp"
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

// A water column in the middle of a tank collapsing both ways: symmetric about x = 0.
CaseConfig centralColumn(const std::string& wallTreatment, bool mirrored,
                         const std::string& diffusion = "fourtakas-2019") {
  CaseConfig c = cases::damBreak2D(wallTreatment);
  c.numerics.densityDiffusion.model = diffusion;
  c.name = "central-column-2d";
  const Real reach = std::ceil(interactionRadius(c) / c.numerics.spacing - 1e-9) * c.numerics.spacing;
  c.geometry.fluid[0].min = Vec3(mirrored ? 0.0 : -0.3, 0, 0);
  c.geometry.walls[0].min = Vec3(mirrored ? -reach : -0.8, 0, 0);
  c.geometry.walls[0].faces = {!mirrored, true, true, true, false, false};
  c.geometry.domain.min = Vec3(mirrored ? -symmetryGhostMargin(c) - 0.01 : -0.9, -0.1, 0);
  if (mirrored) c.geometry.symmetryPlanes.push_back({0, 0.0, +1});
  return c;
}

// The owned particles of the mirrored run are the x > 0 half of the whole run (matched by
// initial position), to round-off: a ghost sees the neighbourhood its source's image has.
// Antuono's diffusion also reads each neighbour's density gradient, which a ghost (no
// neighbour row of its own) takes from its source, reflected.
TEST(SymmetryPlane, HalfOfASymmetricCollapseIsTheWholeCollapse) {
  for (const auto& [walls, diffusion] : {std::pair{"adami-2012", "fourtakas-2019"}, std::pair{"dynamic-boundary", "fourtakas-2019"},
                                        std::pair{"adami-2012", "antuono-2010"}}) {
    Simulation full(centralColumn(walls, false, diffusion));
    Simulation half(centralColumn(walls, true, diffusion));
    ASSERT_EQ(2 * half.particles().ownedFluidCount(), full.particles().fluidCount()) << walls << " " << diffusion;
    ASSERT_GT(half.particles().ghostCount(), 0u);
    auto key = [](const Vec3& x) { return std::make_pair(std::lround(x.x() * 1e6), std::lround(x.y() * 1e6)); };
    std::map<std::pair<long, long>, std::int64_t> idAt;
    for (std::size_t i = 0; i < full.particles().fluidCount(); ++i) idAt[key(full.particles().x()[i])] = full.particles().id()[i];
    std::map<std::int64_t, std::int64_t> fullIdOf;
    for (std::size_t i = 0; i < half.particles().ownedFluidCount(); ++i) {
      fullIdOf[half.particles().id()[i]] = idAt.at(key(half.particles().x()[i]));
    }
    full.advanceTo(0.1);
    half.advanceTo(0.1);
    EXPECT_GT(full.stats().maxSpeed, 0.5);  // the column really collapsed
    std::map<std::int64_t, std::size_t> fullIndex;
    for (std::size_t i = 0; i < full.particles().fluidCount(); ++i) fullIndex[full.particles().id()[i]] = i;
    Real worst = 0.0;
    for (std::size_t i = 0; i < half.particles().ownedFluidCount(); ++i) {
      const std::size_t j = fullIndex.at(fullIdOf.at(half.particles().id()[i]));
      worst = std::max(worst, (half.particles().x()[i] - full.particles().x()[j]).norm());
      EXPECT_NEAR(half.particles().rho()[i], full.particles().rho()[j], 1e-9 * 1000.0) << walls << " " << diffusion;
    }
    EXPECT_LT(worst, 1e-9 * 0.02) << walls << " " << diffusion << ": largest position difference " << worst << " m";
    EXPECT_EQ(half.stepCount(), full.stepCount()) << walls << " " << diffusion;
  }
}

TEST(SymmetryPlane, TheCsfModelIsRefusedWithMirrorPlanes) {
  CaseConfig c = cases::staticDrop2D(10, 5.0);
  c.numerics.surfaceTension.model = "csf-free-surface";
  c.geometry.symmetryPlanes.push_back({0, 0.0, +1});
  try {
    Simulation sim(c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/symmetry_planes") << e.what();
  }
}

// A restart from the owned particles (what a checkpoint holds) continues the mirrored run:
// the ghosts are rebuilt, so the sums run in another order — equal to round-off, not bit for bit.
TEST(SymmetryPlane, ARestartFromTheOwnedParticlesContinuesTheRun) {
  const CaseConfig config = centralColumn("adami-2012", true);
  Simulation whole(config);
  whole.advanceTo(0.02);
  whole.advanceTo(0.05);
  Simulation first(config);
  first.advanceTo(0.02);
  InitialState state;
  const ParticleSet owned = first.ownedParticles();
  ASSERT_EQ(owned.ghostCount(), 0u);
  state.particles.assign(owned.x(), owned.v(), owned.a(), owned.rho(), owned.p(), owned.m(), owned.kind(), owned.id());
  state.time = first.time();
  state.step = first.stepCount();
  state.hasAcceleration = true;
  Simulation resumed(config, std::move(state));
  EXPECT_GT(resumed.particles().ghostCount(), 0u);
  resumed.advanceTo(0.05);
  ASSERT_EQ(resumed.particles().ownedFluidCount(), whole.particles().ownedFluidCount());
  Real worst = 0.0;
  for (std::size_t i = 0; i < whole.particles().ownedFluidCount(); ++i) {
    worst = std::max(worst, (resumed.particles().x()[i] - whole.particles().x()[i]).norm());
  }
  EXPECT_LT(worst, 1e-9 * 0.02);
}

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

// A block of water in free flight upwards (gravity reversed, no walls), in three boxes: a tall
// closed one it never leaves; a short one whose top it passes; the same short box with the
// top open (DomainConfig::openMax, an impact's sky). The open box must run on as the tall
// one does: the neighbour grid's top layer of cells holds the particles past the side, so no
// pair is lost.
CaseConfig risingBlock(Real top, bool open) {
  CaseConfig config = cases::damBreak2D();
  config.geometry.walls.clear();
  config.geometry.fluid.front().hydrostatic = false;
  config.gravity = Vec3(0, 9.81, 0);
  config.geometry.domain.max.y() = top;
  config.geometry.domain.openMax = {false, open, false};
  return config;
}

TEST(OpenTop, ABlockRisingThroughAnOpenTopFliesOnAsInATallerBox) {
  const Real t = 0.3;  // the block rises by g t^2 / 2 = 0.44 m: its bottom (y = 0) passes y = 0.4
  Simulation tall(risingBlock(2.0, false));
  Simulation open(risingBlock(0.4, true));
  tall.advanceTo(t);
  open.advanceTo(t);
  std::map<long, std::size_t> where;
  for (std::size_t i = 0; i < tall.particles().fluidCount(); ++i) where[tall.particles().id()[i]] = i;
  ASSERT_EQ(open.particles().fluidCount(), tall.particles().fluidCount());
  Real lowest = 1e9, worst = 0.0, meanVy = 0.0;
  const std::size_t n = open.particles().fluidCount();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = open.particles().x()[i];
    lowest = std::min(lowest, x.y());
    worst = std::max(worst, (x - tall.particles().x()[where.at(open.particles().id()[i])]).norm());
    meanVy += open.particles().v()[i].y() / static_cast<Real>(n);
  }
  EXPECT_GT(lowest, 0.4) << "the whole block is past the open top";
  // The same pairs: a lost pair would change a density, and the block's shape with it. Measured
  // 2026-12-24: the two runs agree bit for bit (worst = 0); the bound allows another summation
  // order, should the neighbour grid ever order pairs by cell, and is 1e-10 of a spacing.
  EXPECT_LT(worst, 2e-12) << "largest position difference to the tall box [m]";
  // Pair forces are antisymmetric, so the block's momentum changes by gravity alone.
  EXPECT_NEAR(meanVy, 9.81 * open.time(), 1e-9 * 9.81 * t);
}

TEST(OpenTop, AClosedTopStillStopsTheRunWhereTheBlockLeaves) {
  Simulation closed(risingBlock(0.4, false));
  try {
    closed.advanceTo(0.3);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
  }
}

TEST(OpenTop, TheBoxDropsAnOpenSideOnAPeriodicAxisAndOnZIn2D) {
  const Domain d(Vec3(0, 0, 0), Vec3(1, 1, 1), {true, false, false}, Dimension::Three, {true, true, false});
  EXPECT_FALSE(d.openHi(0)) << "a periodic axis has no side to pass";
  EXPECT_TRUE(d.openHi(1));
  EXPECT_TRUE(d.contains(Vec3(0.5, 7.0, 0.5)));
  EXPECT_FALSE(d.contains(Vec3(0.5, -0.1, 0.5))) << "the lower side stays closed";
  EXPECT_FALSE(d.contains(Vec3(0.5, 0.5, 1.1))) << "z is closed";
  const Domain flat(Vec3(0, 0, 0), Vec3(1, 1, 0), {false, false, false}, Dimension::Two, {false, false, true});
  EXPECT_FALSE(flat.openHi(2));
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
