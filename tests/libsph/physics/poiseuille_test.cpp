// 2-D Poiseuille flow against the analytic transient series of Morris, Fox & Zhu (1997)
// (validation.md §2: L2 error ≤ 2 % at steady state).
#include <gtest/gtest.h>

#include <cmath>

#include "sph/simulation/simulation.hpp"
#include "test_cases.hpp"

namespace sph {
namespace {

// Morris, Fox & Zhu (1997) eq. 21: start-up flow between plates at y = 0 and y = L.
Real poiseuilleVelocity(Real y, Real t, Real F, Real nu, Real L) {
  Real u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const Real k = (2 * n + 1) * kPi;
    u -= 4 * F * L * L / (nu * k * k * k) * std::sin(k * y / L) * std::exp(-k * k * nu * t / (L * L));
  }
  return u;
}

// Relative L2 error of the fluid velocity profile against the analytic one at time t.
Real profileError(int layers, Real t) {
  const CaseConfig config = testing::poiseuille2D(layers);
  Simulation sim(config);
  sim.advanceTo(t);
  const Real F = config.gravity.x(), nu = config.fluid.viscosity / config.fluid.density, L = 1e-3;
  const auto& ps = sim.particles();
  Real err2 = 0.0, ref2 = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const Real exact = poiseuilleVelocity(ps.x()[i].y(), t, F, nu, L);
    err2 += (ps.v()[i].x() - exact) * (ps.v()[i].x() - exact) + ps.v()[i].y() * ps.v()[i].y();
    ref2 += exact * exact;
  }
  return std::sqrt(err2 / ref2);
}

TEST(Poiseuille2D, SteadyProfileMatchesAnalyticWithinTwoPercent) {
  // Steady after ~5 L²/(π² ν) = 0.5 s.
  const Real error = profileError(40, 1.0);
  std::printf("[ poiseuille ] L/dx = 40, t = 1 s: L2 error %.4f\n", error);
  EXPECT_LT(error, 0.02);
}

TEST(Poiseuille2D, StartUpTransientFollowsTheSeriesSolution) {
  const Real error = profileError(40, 0.05);
  std::printf("[ poiseuille ] L/dx = 40, t = 0.05 s: L2 error %.4f\n", error);
  EXPECT_LT(error, 0.03);
}

TEST(Poiseuille2D, ErrorFallsWithResolution) {
  const Real coarse = profileError(20, 1.0);
  const Real fine = profileError(40, 1.0);
  std::printf("[ poiseuille ] L2 error L/dx=20: %.4f, L/dx=40: %.4f\n", coarse, fine);
  EXPECT_LT(fine, coarse);
}

}  // namespace
}  // namespace sph
