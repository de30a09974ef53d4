#include "sph/physics/density_diffusion.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "sph/core/error.hpp"
#include "sph/boundary/symmetry_planes.hpp"
#include "sph/neighbours/pair_loop.hpp"

namespace sph::physics {
namespace {

// Shared pair loop of both diffusion terms: dρ_a/dt += C Σ_b V_b ψ_ab (r² F)/(r² + η), over
// fluid neighbours only (Term::psi is the density difference the term diffuses).
template <class Term>
void diffuse(const PairContext& ctx, std::size_t count, std::span<Real> drho, const Term& term) {
  const auto& x = ctx.particles.x();
  const auto& m = ctx.particles.m();
  const auto& rho = ctx.particles.rho();
  const std::size_t fluid = ctx.particles.fluidCount();
  const std::size_t last = std::min(count, ctx.particles.ownedFluidCount());
  const Real coefficient = term.coefficient(), eta = term.eta();
  std::visit(
      [&](const auto& W) {
        const Real support = W.support();
        parallelFor(0, last, [&](std::size_t a) {
          Real sum = 0.0;
          forEachNeighbourBelow(a, fluid, x, ctx.neighbours, ctx.domain, support, [&](std::size_t b, const Vec3& xab, Real r) {
            sum += diffusionPair(m[b] / rho[b], term.psi(rho[a], rho[b], xab), r, W.gradFactor(r), eta);
          });
          drho[a] += coefficient * sum;
        });
      },
      ctx.kernel);
}

}  // namespace

void MolteniColagrossi2009DensityDiffusion::addDensityRate(const PairContext& ctx, std::size_t count,
                                                           std::span<Real> drho) const {
  diffuse(ctx, count, drho, *this);
}

void Fourtakas2019DensityDiffusion::addDensityRate(const PairContext& ctx, std::size_t count,
                                                   std::span<Real> drho) const {
  diffuse(ctx, count, drho, *this);
}

namespace {

// L_a⁻¹ restricted to the directions the neighbourhood resolves: M = Σ_b V_b (−F) r_ab ⊗ r_ab
// is symmetric positive semi-definite; eigenvalues below 10⁻³ of the largest (a free surface
// seen from one side, a 2-D run's z axis, a particle with one neighbour) are left out.
Vec3 renormalisedGradient(const Eigen::Matrix3d& M, const Vec3& rawSum) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(M);
  const Vec3 lambda = eig.eigenvalues();
  const Real largest = lambda.maxCoeff();
  if (!(largest > 0.0)) return Vec3::Zero();
  Vec3 g = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (lambda[k] <= 1e-3 * largest) continue;
    const Vec3 e = eig.eigenvectors().col(k);
    g += (e.dot(rawSum) / lambda[k]) * e;
  }
  return g;
}

}  // namespace

void Antuono2010DensityDiffusion::addDensityRate(const PairContext& ctx, std::size_t count,
                                                 std::span<Real> drho) const {
  const auto& x = ctx.particles.x();
  const auto& m = ctx.particles.m();
  const auto& rho = ctx.particles.rho();
  const std::size_t fluid = ctx.particles.fluidCount();
  const std::size_t owned = ctx.particles.ownedFluidCount();
  const std::size_t last = std::min(count, owned);
  m_gradient.assign(fluid, Vec3::Zero());
  std::visit(
      [&](const auto& W) {
        const Real support = W.support();
        // ⟨∇ρ⟩_a = M⁻¹ Σ_b V_b (ρ_b − ρ_a) F r_ab with ∇_a W_ab = F r_ab, so that a linear field
        // ρ = ρ0 + g·x gives back g exactly (Σ_b V_b (−g·r_ab) F r_ab = M g).
        parallelFor(0, owned, [&](std::size_t a) {
          Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
          Vec3 raw = Vec3::Zero();
          forEachNeighbourBelow(a, fluid, x, ctx.neighbours, ctx.domain, support, [&](std::size_t b, const Vec3& xab, Real r) {
            const Real VF = m[b] / rho[b] * W.gradFactor(r);
            M.noalias() -= VF * (xab * xab.transpose());
            raw += (VF * (rho[b] - rho[a])) * xab;
          });
          m_gradient[a] = renormalisedGradient(M, raw);
        });
        if (ctx.symmetry != nullptr) ctx.symmetry->mirrorToGhosts(std::span<Vec3>(m_gradient), owned);
        parallelFor(0, last, [&](std::size_t a) {
          Real sum = 0.0;
          forEachNeighbourBelow(a, fluid, x, ctx.neighbours, ctx.domain, support, [&](std::size_t b, const Vec3& xab, Real r) {
            const Real psi = (rho[a] - rho[b]) - 0.5 * (m_gradient[a] + m_gradient[b]).dot(xab);
            sum += diffusionPair(m[b] / rho[b], psi, r, W.gradFactor(r), m_eta);
          });
          drho[a] += m_coefficient * sum;
        });
      },
      ctx.kernel);
}

std::vector<std::string> densityDiffusionNames() {
  return {"none", "molteni-colagrossi-2009", "fourtakas-2019", "antuono-2010"};
}

std::unique_ptr<DensityRateTerm> makeDensityDiffusion(const std::string& name, Real delta, Real h,
                                                      const TaitEos& eos, const Vec3& gravity) {
  if (name == "none") return nullptr;
  if (name == "molteni-colagrossi-2009") return std::make_unique<MolteniColagrossi2009DensityDiffusion>(delta, h, eos.c0());
  if (name == "fourtakas-2019") return std::make_unique<Fourtakas2019DensityDiffusion>(delta, h, eos, gravity);
  if (name == "antuono-2010") return std::make_unique<Antuono2010DensityDiffusion>(delta, h, eos.c0());
  std::string known;
  for (const auto& n : densityDiffusionNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("/numerics/density_diffusion/model", "unknown model \"" + name + "\"; known: " + known);
}

}  // namespace sph::physics
