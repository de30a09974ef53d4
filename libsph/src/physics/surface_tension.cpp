#include "sph/physics/surface_tension.hpp"

#include <cmath>

#include "sph/neighbours/pair_loop.hpp"

namespace sph::physics {

void TartakovskyMeakin2005Force::addAcceleration(const PairContext& ctx, std::span<Vec3> acc) const {
  const auto& x = ctx.particles.x();
  const auto& m = ctx.particles.m();
  const std::size_t fluid = ctx.particles.fluidCount();
  const Real k = 1.5 * kPi / m_range;
  parallelFor(0, fluid, [&](std::size_t a) {
    Vec3 sum = Vec3::Zero();
    forEachNeighbour(a, x, ctx.neighbours, ctx.domain, m_range, [&](std::size_t b, const Vec3& xab, Real r) {
      const Real strength = b < fluid ? m_s : m_lambda * m_s;
      sum += (strength * std::cos(k * r) / r) * xab;
    });
    acc[a] += sum / m[a];
  });
}

Real continuumPairStrength(Real sigma, Real dx, Real range, Dimension dim) {
  if (dim == Dimension::Three) {
    const Real n = 1.0 / (dx * dx * dx);
    return sigma / (0.042357 * n * n * std::pow(range, 5));
  }
  const Real n = 1.0 / (dx * dx);
  return sigma / (0.047568 * n * n * std::pow(range, 4));
}

}  // namespace sph::physics
