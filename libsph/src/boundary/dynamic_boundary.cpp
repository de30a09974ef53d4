#include "sph/boundary/dynamic_boundary.hpp"

#include <algorithm>

#include "sph/boundary/adami_wall.hpp"
#include "sph/neighbours/pair_loop.hpp"

namespace sph::boundary {

void DynamicBoundary::update(const physics::PairContext&, ParticleSet& particles,
                             std::vector<Vec3>& wallVelocity) const {
  const std::size_t first = particles.fluidCount();
  auto& rho = particles.rho();
  auto& p = particles.p();
  const auto& v = particles.v();
  wallVelocity.resize(particles.wallCount());
  parallelFor(first, particles.size(), [&](std::size_t w) {
    rho[w] = std::max(rho[w], m_eos.rho0());
    p[w] = m_eos.pressure(rho[w]);
    wallVelocity[w - first] = v[w];
  });
}

void DynamicBoundary::initialise(const physics::PairContext& ctx, ParticleSet& particles) const {
  std::vector<Vec3> unused;
  AdamiWall(m_eos, m_g).update(ctx, particles, unused);
}

}  // namespace sph::boundary
