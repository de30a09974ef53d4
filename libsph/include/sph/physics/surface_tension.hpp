#pragma once
/// @file Pairwise inter-particle force for surface tension and wetting.
#include <array>
#include <string>
#include <vector>

#include "sph/physics/term.hpp"

namespace sph {
struct PairBatch;
}

namespace sph::physics {

namespace detail {
// Taylor coefficients of g(u) = cos(3π/4 (1 + u)) = −(√2/2) (cos(a u) + sin(a u)), a = 3π/4,
// about u = 0: c_k = −(√2/2) σ_k a^k / k!, σ_k = +, +, −, − repeating.
constexpr std::array<Real, 26> tartakovskyMeakinShapeCoefficients() {
  std::array<Real, 26> c{};
  const Real a = 0.75 * kPi;
  Real term = 0.70710678118654752440;  // √2/2 · a^k / k!
  for (int k = 0; k < 26; ++k) {
    if (k > 0) term *= a / k;
    c[static_cast<std::size_t>(k)] = (k % 4 < 2 ? -term : term);
  }
  return c;
}
inline constexpr std::array<Real, 26> kTartakovskyMeakinShape = tartakovskyMeakinShapeCoefficients();
}  // namespace detail

/// cos(1.5 π q) for q ∈ [0, 1], the shape of the Tartakovsky–Meakin pair force, as the
/// Taylor polynomial of degree 25 about q = 1/2 in u = 2q − 1 (truncation 1e-17 on |u| ≤ 1),
/// evaluated as even and odd halves in u² (two independent Horner chains).
/// Why not std::cos: libm's cos, with its range reduction and branches, was 28–31 % of a 3-D
/// wet-impact profile (every fluid row holds ~590 pairs inside H = 5 Δx); the polynomial is
/// branch-free and as accurate: its largest error over [0, 1] is 6.7e-16 against an 80-bit
/// reference, the same as std::cos(1.5 π q) with its rounded argument (test
/// SurfaceTension.ShapePolynomialMatchesCosine).
inline Real tartakovskyMeakinShape(Real q) {
  const auto& c = detail::kTartakovskyMeakinShape;
  const Real u = 2.0 * q - 1.0;
  const Real u2 = u * u;
  Real even = c[24], odd = c[25];
  for (int k = 22; k >= 0; k -= 2) {
    even = even * u2 + c[static_cast<std::size_t>(k)];
    odd = odd * u2 + c[static_cast<std::size_t>(k + 1)];
  }
  return even + u * odd;
}

/// Pairwise inter-particle force of Tartakovsky & Meakin (2005) @cite Tartakovsky2005, the
/// surface-tension model of Yang, Dai & Kong (2017) @cite Yang2017 (sph-method.md §4–5):
///   F_ab = s_ab cos(1.5 π r / H) r_ab / r   for r ≤ H, 0 beyond            [N]
/// repulsive for r < H/3 and attractive for H/3 < r < H. Between liquid particles
/// s_ab = s; between a liquid particle and a particle of wall block k s_ab = λ_k s, which
/// sets that wall's wettability (λ = 0: no adhesion; λ → n_l/n_w: complete wetting,
/// sph-method.md §5). The force is a
/// central pair force, so linear and angular momentum are conserved exactly; the
/// acceleration of a liquid particle is Σ_b F_ab / m_a.
///
/// The strength s is in newtons: the seed paper does not say whether it folds masses into
/// s, so the force is defined per pair, independent of particle mass.
class TartakovskyMeakin2005Force final : public AccelerationTerm {
 public:
  /// @param strength s [N] (≥ 0); @param range H [m] (> 0); @param wallRatioByBlock λ_k [-]
  /// (≥ 0) of each wall block k, indexed by ParticleSet::block() of the wall particles.
  TartakovskyMeakin2005Force(Real strength, Real range, std::vector<Real> wallRatioByBlock);
  /// One λ for every wall.
  TartakovskyMeakin2005Force(Real strength, Real range, Real wallRatio)
      : TartakovskyMeakin2005Force(strength, range, std::vector<Real>{wallRatio}) {}
  std::string name() const override { return "tartakovsky-meakin-2005"; }
  void addAcceleration(const PairContext& ctx, std::span<Vec3> acc) const override;

  /// The pair force F(r) along r̂_ab between two liquid particles [N].
  Real pairForce(Real r) const { return r <= m_range ? m_s * tartakovskyMeakinShape(r * m_inverseRange) : 0.0; }
  Real strength() const { return m_s; }
  Real range() const { return m_range; }
  /// λ of wall block k [-].
  Real wallRatio(std::size_t k = 0) const { return m_lambda.at(k); }

 private:
  Real m_s;
  Real m_range;
  Real m_inverseRange;
  std::vector<Real> m_lambda;
};

/// Fills r = √r2 and F = tartakovskyMeakinShape(r/H)/r [1/m] for entries [0, size) of a
/// gathered batch (1/H = `inverseRange`), two pairs at a time with the scalar function's
/// operations lane-wise (the same values as the scalar loop).
void evaluateShapeOverDistance(PairBatch& batch, Real inverseRange);

/// Names of the surface-tension models, for the case format ("tartakovsky-meakin-2005",
/// "csf-free-surface"; the factory is sph::makeSurfaceTension, simulation/surface_tension_model.hpp).
std::vector<std::string> surfaceTensionNames();

/// Continuum estimate of the pair strength s [N] that gives surface tension σ [N/m] on a
/// lattice of spacing Δx with range H (sph-method.md §4, Kirkwood–Buff integral for a sharp
/// interface of number density n = 1/Δx^d):
///   3-D: σ = 0.042357 s n² H⁵,   2-D: σ = 0.047568 s n² H⁴.
/// The effective σ of the discrete force differs from this estimate; the project's measured
/// correction factor multiplies it (see docs/validation.md).
Real continuumPairStrength(Real sigma, Real dx, Real range, Dimension dim);

}  // namespace sph::physics
