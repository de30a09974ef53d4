// 2-D Taylor–Green vortex at Re = 100 (validation.md §2): the kinetic energy decays as
// exp(−16π²νt/L²); the measured decay rate must be within 5 %.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/scenario/builder.hpp"
#include "sph/simulation/simulation.hpp"
#include "test_cases.hpp"

namespace sph {
namespace {

struct DecayFit {
  Real rate = 0.0;      // fitted −d ln E/dt [1/s]
  Real expected = 0.0;  // 16 π² ν / L² [1/s]
};

// Least-squares slope of ln E(t) over the output times in (0, tEnd].
DecayFit measureDecay(int particlesAcross, Real reynolds, Real tEnd) {
  const CaseConfig config = testing::taylorGreen2D(particlesAcross, reynolds);
  const physics::TaitEos eos(config.fluid.density, config.fluid.soundSpeed, config.fluid.gamma);
  scenario::LatticeSpec lattice{config.numerics.dimension, config.numerics.spacing, 0.0};
  InitialState init{scenario::buildParticles(config.geometry, lattice, eos, config.gravity)};
  const Real U = 1.0, L = 1.0, rho0 = config.fluid.density;
  for (std::size_t i = 0; i < init.particles.fluidCount(); ++i) {
    const Vec3& x = init.particles.x()[i];
    const Real kx = 2 * kPi * x.x() / L, ky = 2 * kPi * x.y() / L;
    init.particles.v()[i] = Vec3(U * std::sin(kx) * std::cos(ky), -U * std::cos(kx) * std::sin(ky), 0);
    const Real p = rho0 * U * U / 4 * (std::cos(2 * kx) + std::cos(2 * ky));
    init.particles.rho()[i] = eos.density(p);
  }
  Simulation sim(config, std::move(init));
  const Real e0 = sim.stats().kineticEnergy;
  const int samples = 20;
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 1; k <= samples; ++k) {
    const Real t = tEnd * k / samples;
    sim.advanceTo(t);
    const Real y = std::log(sim.stats().kineticEnergy / e0);
    sx += t; sy += y; sxx += t * t; sxy += t * y;
  }
  DecayFit fit;
  // Fit through the origin-free line; slope = −rate.
  fit.rate = -(samples * sxy - sx * sy) / (samples * sxx - sx * sx);
  const Real nu = config.fluid.viscosity / rho0;
  fit.expected = 16 * kPi * kPi * nu / (L * L);
  return fit;
}

// Particle shifting (Sun et al. 2017) is on: without it particles string along the
// streamlines of the stagnation points and the energy decays more than twice too fast
// (measured: rate 3.52 against 1.58 at L/Δx = 50; docs/validation.md).
TEST(TaylorGreen2D, KineticEnergyDecayRateWithinFivePercentAtRe100) {
  for (int across : {25, 50}) {
    const DecayFit fit = measureDecay(across, 100.0, 1.0);
    std::printf("[ taylor-green ] L/dx = %d, Re = 100: decay rate %.4f, expected %.4f (error %+.2f %%)\n", across,
                fit.rate, fit.expected, 100 * (fit.rate / fit.expected - 1));
    EXPECT_NEAR(fit.rate / fit.expected, 1.0, 0.05) << "L/dx = " << across;
  }
}

}  // namespace
}  // namespace sph
