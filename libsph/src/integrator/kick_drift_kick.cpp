#include "sph/integrator/kick_drift_kick.hpp"

#include "sph/neighbours/pair_loop.hpp"

namespace sph::integrator {

void KickDriftKick::step(ParticleSet& particles, Real dt, RateModel& model) {
  const std::size_t fluid = particles.fluidCount();
  auto& x = particles.x();
  auto& v = particles.v();
  auto& a = particles.a();
  auto& rho = particles.rho();
  auto& drho = particles.drho();
  const Real half = 0.5 * dt;

  parallelFor(0, fluid, [&](std::size_t i) { v[i] += half * a[i]; });

  model.computeDensityRate(particles);
  const std::size_t evolving = model.evolvingDensityCount(particles);
  if (model.computeShift(particles, dt, m_shift)) {
    parallelFor(0, fluid, [&](std::size_t i) { x[i] += dt * v[i] + m_shift[i]; });
  } else {
    parallelFor(0, fluid, [&](std::size_t i) { x[i] += dt * v[i]; });
  }
  parallelFor(0, evolving, [&](std::size_t i) { rho[i] += dt * drho[i]; });

  model.afterDrift(particles);
  model.computeAcceleration(particles);

  parallelFor(0, fluid, [&](std::size_t i) { v[i] += half * a[i]; });
}

}  // namespace sph::integrator
