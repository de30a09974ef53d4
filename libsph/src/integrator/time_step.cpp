#include "sph/integrator/time_step.hpp"

#include <algorithm>
#include <cmath>

namespace sph::integrator {

Real TimeStepLimits::dt() const { return std::min({acoustic, viscous, force, capillary}); }

const char* TimeStepLimits::binding() const {
  const Real d = dt();
  if (d == acoustic) return "acoustic";
  if (d == viscous) return "viscous";
  if (d == capillary) return "capillary";
  return "force";
}

TimeStepLimits timeStepLimits(const ParticleSet& particles, const TimeStepParameters& params) {
  Real vmax2 = 0.0, amax2 = 0.0;
  const auto& v = particles.v();
  const auto& a = particles.a();
  const std::size_t n = particles.fluidCount();
#pragma omp parallel for schedule(static) reduction(max : vmax2, amax2)
  for (std::size_t i = 0; i < n; ++i) {
    vmax2 = std::max(vmax2, v[i].squaredNorm());
    amax2 = std::max(amax2, a[i].squaredNorm());
  }
  TimeStepLimits limits;
  limits.maxSpeed = std::sqrt(vmax2);
  limits.acoustic = params.cfl * params.h / (params.c0 + std::sqrt(vmax2));
  if (params.mu > 0.0) limits.viscous = 0.125 * params.h * params.h * params.rho0 / params.mu;
  if (amax2 > 0.0) limits.force = 0.25 * std::sqrt(params.h / std::sqrt(amax2));
  if (params.sigma > 0.0) {
    limits.capillary = 0.25 * std::sqrt(params.rho0 * params.h * params.h * params.h / (2.0 * kPi * params.sigma));
  }
  return limits;
}

}  // namespace sph::integrator
