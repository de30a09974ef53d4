// The δ-SPH density diffusion of Antuono et al. (2010) (physics/density_diffusion.hpp): its
// renormalised density gradient is exact for a linear field, in the bulk and at free surfaces
// seen from one side; the diffusion then vanishes where the Molteni–Colagrossi term does
// not; it is antisymmetric (Σ V_a dρ_a/dt = 0); the model is chosen by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sph/physics/density_diffusion.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {
namespace {

physics::PairContext contextOf(const Simulation& sim) {
  return physics::PairContext{sim.particles(), sim.neighbours().innerList(), sim.neighbours().list(), sim.domain(), sim.kernel(), {}};
}

// A block of water at rest, free on every side (no walls, no gravity), 12 Δx (3-D) or
// 30 Δx (2-D) across.
CaseConfig freeBlock(Dimension dim) {
  CaseConfig c;
  c.numerics.dimension = dim;
  const int across = dim == Dimension::Three ? 12 : 30;
  c.numerics.spacing = 1e-3 / across;
  c.fluid.soundSpeed = 10.0;
  c.gravity = Vec3::Zero();
  scenario::FluidBlock block;
  block.max = Vec3(1e-3, 1e-3, dim == Dimension::Three ? 1e-3 : 0.0);
  c.geometry.fluid.push_back(block);
  c.geometry.domain.min = Vec3(-1e-3, -1e-3, dim == Dimension::Three ? -1e-3 : 0.0);
  c.geometry.domain.max = Vec3(2e-3, 2e-3, dim == Dimension::Three ? 2e-3 : 0.0);
  return c;
}

// The simulation's particles with ρ = ρ0 + g·x: what a fluid at rest under a body force
// (gravity, or the pair force's adhesion near a wall) holds.
void setLinearDensity(Simulation& sim, const Vec3& g) {
  auto& ps = const_cast<ParticleSet&>(sim.particles());
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) ps.rho()[i] = 1000.0 + g.dot(ps.x()[i]);
}

std::vector<Real> rates(const physics::DensityRateTerm& term, const Simulation& sim) {
  std::vector<Real> drho(sim.particles().fluidCount(), 0.0);
  term.addDensityRate(contextOf(sim), drho.size(), drho);
  return drho;
}

Real largest(const std::vector<Real>& v) {
  Real m = 0.0;
  for (const Real x : v) m = std::max(m, std::abs(x));
  return m;
}

class Antuono2010 : public ::testing::TestWithParam<Dimension> {};

TEST_P(Antuono2010, RecoversALinearDensityGradientExactlyEverywhere) {
  const Dimension dim = GetParam();
  Simulation sim(freeBlock(dim));
  const Vec3 g = dim == Dimension::Three ? Vec3(2e4, -1e4, 3e4) : Vec3(2e4, -3e4, 0.0);  // [kg/m⁴]: 3 % across
  setLinearDensity(sim, g);
  const physics::Antuono2010DensityDiffusion term(0.1, 1.3 * sim.config().numerics.spacing, 10.0);
  (void)rates(term, sim);
  const auto grad = term.densityGradients();
  ASSERT_EQ(grad.size(), sim.particles().fluidCount());
  Real worst = 0.0;
  for (const Vec3& gi : grad) worst = std::max(worst, (gi - g).norm());
  // Corners and edges included: their neighbourhoods are one-sided but span every direction.
  EXPECT_LT(worst, 1e-9 * g.norm());
}

TEST_P(Antuono2010, VanishesOnALinearDensityFieldWhereMolteniColagrossiDoesNot) {
  const Dimension dim = GetParam();
  Simulation sim(freeBlock(dim));
  setLinearDensity(sim, dim == Dimension::Three ? Vec3(0, 0, 3e4) : Vec3(0, 3e4, 0));
  const Real h = 1.3 * sim.config().numerics.spacing;
  const Real mc = largest(rates(physics::MolteniColagrossi2009DensityDiffusion(0.1, h, 10.0), sim));
  const Real an = largest(rates(physics::Antuono2010DensityDiffusion(0.1, h, 10.0), sim));
  EXPECT_GT(mc, 0.0);  // the Molteni–Colagrossi term diffuses the gradient at the surfaces
  EXPECT_LT(an, 1e-9 * mc) << "Molteni-Colagrossi " << mc << ", Antuono " << an << " kg/(m^3 s)";
}

TEST_P(Antuono2010, IsAntisymmetricSoTheVolumeWeightedRatesSumToZero) {
  const Dimension dim = GetParam();
  Simulation sim(freeBlock(dim));
  auto& ps = const_cast<ParticleSet&>(sim.particles());
  std::mt19937 rng(5);
  std::normal_distribution<Real> n(0.0, 5.0);
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) ps.rho()[i] = 1000.0 + n(rng);
  const std::vector<Real> drho =
      rates(physics::Antuono2010DensityDiffusion(0.1, 1.3 * sim.config().numerics.spacing, 10.0), sim);
  Real sum = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const Real V = ps.m()[i] / ps.rho()[i];
    sum += V * drho[i];
    scale += V * std::abs(drho[i]);
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::abs(sum), 1e-12 * scale);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Antuono2010, ::testing::Values(Dimension::Two, Dimension::Three),
                         [](const auto& paramInfo) { return paramInfo.param == Dimension::Two ? "TwoD" : "ThreeD"; });

TEST(DensityDiffusion, AntuonoIsChosenByName) {
  const physics::TaitEos eos(1000.0, 10.0, 7.0);
  const auto term = physics::makeDensityDiffusion("antuono-2010", 0.1, 1e-4, eos, Vec3::Zero());
  ASSERT_NE(term, nullptr);
  EXPECT_EQ(term->name(), "antuono-2010");
  const auto names = physics::densityDiffusionNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "antuono-2010"), names.end());
}

}  // namespace
}  // namespace sph
