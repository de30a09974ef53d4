// 2-D Taylor–Green vortex at Re = 100 (validation.md §2): the kinetic energy decays as
// exp(−16π²νt/L²); the measured decay rate over 0 < t ≤ 1 s must be within 5 %.
#include <gtest/gtest.h>

#include "sph/simulation/validation_checks.hpp"

namespace sph {
namespace {

// Particle shifting (Sun et al. 2017) is on: without it particles string along the
// streamlines of the stagnation points and the energy decays more than twice too fast
// (measured: rate 3.52 against 1.58 at L/Δx = 50; docs/validation.md).
TEST(TaylorGreen2D, KineticEnergyDecayRateWithinFivePercentAtRe100) {
  for (int across : {25, 50}) {
    const checks::DecayFit fit = checks::taylorGreenDecay(across, 100.0, 1.0);
    std::printf("[ taylor-green ] L/dx = %d, Re = 100: decay rate %.4f, expected %.4f (error %+.2f %%)\n", across,
                fit.rate, fit.expected, 100 * fit.relativeError());
    EXPECT_NEAR(fit.relativeError(), 0.0, 0.05) << "L/dx = " << across;
  }
}

}  // namespace
}  // namespace sph
