#include "sph/physics/morris_viscosity.hpp"

#include "sph/neighbours/pair_loop.hpp"

namespace sph::physics {

void MorrisViscosity::addAcceleration(const PairContext& ctx, std::span<Vec3> acc) const {
  const auto& x = ctx.particles.x();
  const auto& v = ctx.particles.v();
  const auto& m = ctx.particles.m();
  const auto& rho = ctx.particles.rho();
  const Real twoMu = 2.0 * m_mu;
  const Real eta = m_eta;
  std::visit(
      [&](const auto& W) {
        const Real support = W.support();
        parallelFor(0, ctx.particles.fluidCount(), [&](std::size_t a) {
          Vec3 sum = Vec3::Zero();
          const Vec3 va = v[a];
          forEachNeighbour(a, x, ctx.neighbours, ctx.domain, support, [&](std::size_t b, const Vec3&, Real r) {
            // r_ab·∇_a W_ab = r² F(r).
            const Real rDotGrad = r * r * W.gradFactor(r);
            sum += (m[b] * rDotGrad / (rho[b] * (r * r + eta))) * (va - ctx.viscousVelocity(b));
          });
          acc[a] += (twoMu / rho[a]) * sum;
        });
      },
      ctx.kernel);
}

}  // namespace sph::physics
