// The fused sweeps (physics/fused_terms.hpp) against the separate terms they replace:
// continuity + density diffusion and pressure + viscosity + gravity must give bit-identical
// rates, with walls (Adami and dynamic boundary), with periodic axes, with and without each
// optional term. Also: one-sided wall rows keep every fluid neighbour of a wall.
#include <gtest/gtest.h>

#include <random>

#include "sph/boundary/adami_wall.hpp"
#include "sph/kernel/kernel.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/physics/fused_terms.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {
namespace {

struct FusedCase {
  const char* diffusion;
  bool viscous;
  bool gravity;
  bool periodic;
  const char* walls;
};

// A 3-D block of water in a tank with an obstacle (or a periodic box), with a random velocity
// and density field so every pair term is active.
CaseConfig fusedCase(const FusedCase& f) {
  CaseConfig c;
  const Real dx = 0.05;
  c.numerics.spacing = dx;
  c.numerics.densityDiffusion.model = f.diffusion;
  c.numerics.wallTreatment = f.walls;
  c.fluid.viscosity = f.viscous ? 1e-2 : 0.0;
  c.fluid.soundSpeed = 10.0;
  c.gravity = f.gravity ? Vec3(0, 0, -9.81) : Vec3::Zero();
  scenario::FluidBlock water;
  water.max = Vec3(0.6, 0.5, 0.45);
  c.geometry.fluid.push_back(water);
  if (f.periodic) {
    c.geometry.domain.max = water.max;
    c.geometry.domain.periodic = {true, true, true};
  } else {
    scenario::WallBlock tank;
    tank.max = Vec3(0.6, 0.5, 0.6);
    c.geometry.walls.push_back(tank);
    scenario::WallBlock obstacle;
    obstacle.shape = scenario::WallShape::Box;
    obstacle.min = Vec3(0.2, 0.2, 0.0);
    obstacle.max = Vec3(0.3, 0.3, 0.1);
    c.geometry.walls.push_back(obstacle);
    c.geometry.domain.min = Vec3(-0.3, -0.3, -0.3);
    c.geometry.domain.max = Vec3(0.9, 0.8, 0.9);
  }
  return c;
}

class FusedTerms : public ::testing::TestWithParam<FusedCase> {};

TEST_P(FusedTerms, GiveBitIdenticalRatesToTheSeparateTerms) {
  const FusedCase f = GetParam();
  const CaseConfig c = fusedCase(f);
  ParticleSet ps = initialStateFromGeometry(c).particles;
  std::mt19937 rng(5);
  std::normal_distribution<Real> n(0.0, 1.0);
  const physics::TaitEos eos(c.fluid.density, c.fluid.soundSpeed, c.fluid.gamma);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.isFluid(i)) {
      ps.v()[i] = Vec3(n(rng), n(rng), n(rng));
      ps.x()[i] += 0.1 * c.numerics.spacing * Vec3(n(rng), n(rng), n(rng));
    }
    ps.rho()[i] = c.fluid.density * (1.0 + 0.01 * n(rng));
    ps.p()[i] = eos.pressure(ps.rho()[i]);
  }
  const Domain domain(c.geometry.domain.min, c.geometry.domain.max, c.geometry.domain.periodic, Dimension::Three);
  if (f.periodic) {
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) domain.wrap(ps.x()[i]);
  }
  const Real h = c.numerics.smoothingRatio * c.numerics.spacing;
  const kernel::Kernel kernel = kernel::makeKernel(c.numerics.kernel, h, Dimension::Three);
  NeighbourSearch search(domain, kernel::supportRadius(kernel), 0.15 * h);
  search.update(ps.x(), true);
  std::vector<Vec3> wallVelocity(ps.wallCount());
  for (auto& u : wallVelocity) u = Vec3(n(rng), n(rng), n(rng));
  const physics::PairContext ctx{ps, search.list(), search.list(), domain, kernel, wallVelocity};
  const bool dynamic = std::string(f.walls) == "dynamic-boundary";
  const std::size_t count = dynamic ? ps.size() : ps.fluidCount();

  // Density rate: separate terms, then the fused sweep.
  std::vector<Real> separate(count, 0.0), fused(count, 0.0);
  physics::Continuity().addDensityRate(ctx, count, separate);
  auto diffusion = physics::makeDensityDiffusion(f.diffusion, 0.1, h, eos, c.gravity);
  if (diffusion) diffusion->addDensityRate(ctx, count, separate);
  physics::FusedDensityRate(physics::makeDensityDiffusion(f.diffusion, 0.1, h, eos, c.gravity))
      .addDensityRate(ctx, count, fused);
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(fused[i], separate[i]) << "particle " << i;

  // Accelerations.
  std::vector<Vec3> accSeparate(ps.fluidCount(), Vec3::Zero()), accFused(ps.fluidCount(), Vec3::Zero());
  const physics::MorrisViscosity viscosity(1e-2, 0.01 * h * h);
  const physics::Gravity gravity(c.gravity);
  physics::PressureGradient().addAcceleration(ctx, accSeparate);
  if (f.viscous) viscosity.addAcceleration(ctx, accSeparate);
  if (f.gravity) gravity.addAcceleration(ctx, accSeparate);
  physics::FusedFluidForces(f.viscous ? std::optional(viscosity) : std::nullopt,
                            f.gravity ? std::optional(gravity) : std::nullopt)
      .addAcceleration(ctx, accFused);
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    for (int k = 0; k < 3; ++k) ASSERT_EQ(accFused[i][k], accSeparate[i][k]) << "particle " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Terms, FusedTerms,
                         ::testing::Values(FusedCase{"fourtakas-2019", true, true, false, "adami-2012"},
                                           FusedCase{"molteni-colagrossi-2009", true, false, false, "adami-2012"},
                                           FusedCase{"none", false, true, false, "adami-2012"},
                                           FusedCase{"fourtakas-2019", true, true, false, "dynamic-boundary"},
                                           FusedCase{"molteni-colagrossi-2009", true, false, true, "adami-2012"},
                                           FusedCase{"none", false, false, true, "adami-2012"}));

// Wall rows that list only fluid candidates give the Adami wall update exactly the state it
// gets from complete rows.
TEST(OneSidedWallRows, LeaveTheAdamiWallStateUnchanged) {
  const CaseConfig c = fusedCase(FusedCase{"none", true, true, false, "adami-2012"});
  ParticleSet full = initialStateFromGeometry(c).particles;
  std::mt19937 rng(9);
  std::normal_distribution<Real> n(0.0, 1.0);
  for (std::size_t i = 0; i < full.fluidCount(); ++i) full.v()[i] = Vec3(n(rng), n(rng), n(rng));
  ParticleSet oneSided = full;
  const Domain domain(c.geometry.domain.min, c.geometry.domain.max, c.geometry.domain.periodic, Dimension::Three);
  const Real h = c.numerics.smoothingRatio * c.numerics.spacing;
  const kernel::Kernel kernel = kernel::makeKernel(c.numerics.kernel, h, Dimension::Three);
  NeighbourSearch complete(domain, kernel::supportRadius(kernel), 0.15 * h);
  NeighbourSearch restricted(domain, kernel::supportRadius(kernel), 0.15 * h);
  restricted.setOneSidedRowsFrom(full.fluidCount());
  complete.update(full.x(), true);
  restricted.update(full.x(), true);
  EXPECT_LT(restricted.list().pairCount(), complete.list().pairCount());
  for (std::size_t i = 0; i < full.fluidCount(); ++i) {
    const auto a = complete.list().of(i), b = restricted.list().of(i);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "fluid row " << i;
  }
  const physics::TaitEos eos(c.fluid.density, c.fluid.soundSpeed, c.fluid.gamma);
  const boundary::AdamiWall walls(eos, c.gravity);
  std::vector<Vec3> uFull, uOneSided;
  walls.update(physics::PairContext{full, complete.list(), complete.list(), domain, kernel, {}}, full, uFull);
  walls.update(physics::PairContext{oneSided, restricted.list(), restricted.list(), domain, kernel, {}}, oneSided, uOneSided);
  for (std::size_t w = full.fluidCount(); w < full.size(); ++w) {
    ASSERT_EQ(full.p()[w], oneSided.p()[w]);
    ASSERT_EQ(full.rho()[w], oneSided.rho()[w]);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(uFull[w - full.fluidCount()][k], uOneSided[w - full.fluidCount()][k]);
  }
}

}  // namespace
}  // namespace sph
