#include "sph/physics/density_diffusion.hpp"

#include <cmath>

#include "sph/core/error.hpp"
#include "sph/neighbours/pair_loop.hpp"

namespace sph::physics {
namespace {

// Shared pair loop of both diffusion terms: dρ_a/dt += C Σ_b V_b ψ_ab (r² F)/(r² + η), over
// fluid neighbours only; `psi(a, b, xab)` is the density difference the term diffuses.
template <class Psi>
void diffuse(const PairContext& ctx, std::size_t count, std::span<Real> drho, Real coefficient, Real eta,
             Psi&& psi) {
  const auto& x = ctx.particles.x();
  const auto& m = ctx.particles.m();
  const auto& rho = ctx.particles.rho();
  const std::size_t fluid = ctx.particles.fluidCount();
  const std::size_t last = std::min(count, fluid);
  std::visit(
      [&](const auto& W) {
        const Real support = W.support();
        parallelFor(0, last, [&](std::size_t a) {
          Real sum = 0.0;
          forEachNeighbourBelow(a, fluid, x, ctx.neighbours, ctx.domain, support, [&](std::size_t b, const Vec3& xab, Real r) {
            const Real r2 = r * r;
            sum += (m[b] / rho[b]) * psi(a, b, xab) * r2 * W.gradFactor(r) / (r2 + eta);
          });
          drho[a] += coefficient * sum;
        });
      },
      ctx.kernel);
}

}  // namespace

void MolteniColagrossi2009DensityDiffusion::addDensityRate(const PairContext& ctx, std::size_t count,
                                                           std::span<Real> drho) const {
  const auto& rho = ctx.particles.rho();
  diffuse(ctx, count, drho, m_coefficient, m_eta,
          [&](std::size_t a, std::size_t b, const Vec3&) { return rho[a] - rho[b]; });
}

void Fourtakas2019DensityDiffusion::addDensityRate(const PairContext& ctx, std::size_t count,
                                                   std::span<Real> drho) const {
  const auto& rho = ctx.particles.rho();
  const Real rho0 = m_eos.rho0();
  const Real scale = rho0 / m_eos.stiffness();
  const Real k = 1.0 / m_eos.gamma();
  // Binomial series of (1 + s)^k − 1 to third order: s = ρ0 g·r_ab / B is below 1e-2 for any
  // pair inside the kernel support of a case that keeps density variations near 1 %, so the
  // truncation error (~s⁴) is below 1e-8 relative; std::pow here cost a third of a step.
  const Real c1 = k, c2 = k * (k - 1.0) / 2.0, c3 = k * (k - 1.0) * (k - 2.0) / 6.0;
  const Vec3 g = m_g;
  diffuse(ctx, count, drho, m_coefficient, m_eta, [&](std::size_t a, std::size_t b, const Vec3& xab) {
    // p_a^H − p_b^H = ρ0 g·r_ab (hydrostatic pressure grows along g).
    const Real s = scale * g.dot(xab);
    const Real hydrostatic = std::abs(s) < 0.05 ? rho0 * s * (c1 + s * (c2 + s * c3))
                                                : rho0 * (std::pow(1.0 + s, k) - 1.0);
    return (rho[a] - rho[b]) - hydrostatic;
  });
}

std::vector<std::string> densityDiffusionNames() {
  return {"none", "molteni-colagrossi-2009", "fourtakas-2019"};
}

std::unique_ptr<DensityRateTerm> makeDensityDiffusion(const std::string& name, Real delta, Real h,
                                                      const TaitEos& eos, const Vec3& gravity) {
  if (name == "none") return nullptr;
  if (name == "molteni-colagrossi-2009") return std::make_unique<MolteniColagrossi2009DensityDiffusion>(delta, h, eos.c0());
  if (name == "fourtakas-2019") return std::make_unique<Fourtakas2019DensityDiffusion>(delta, h, eos, gravity);
  std::string known;
  for (const auto& n : densityDiffusionNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("/numerics/density_diffusion/model", "unknown model \"" + name + "\"; known: " + known);
}

}  // namespace sph::physics
