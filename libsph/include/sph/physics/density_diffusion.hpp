#pragma once
/// @file δ-SPH density diffusion terms.
#include <cmath>
#include <memory>

#include "sph/physics/tait_eos.hpp"
#include "sph/physics/term.hpp"

namespace sph::physics {

/// The pair sum both diffusion terms share: V_b ψ_ab (r² F)/(r² + η) [kg/m⁵ in 3-D], with
/// V_b = m_b/ρ_b [m³], ψ_ab the diffused density difference [kg/m³], F = (dW/dr)/r; the term
/// multiplies a particle's sum by 2 δ h c0.
inline Real diffusionPair(Real Vb, Real psi, Real r, Real F, Real eta) {
  const Real r2 = r * r;
  return Vb * psi * r2 * F / (r2 + eta);
}

/// Density diffusion of Molteni & Colagrossi (2009) @cite Molteni2009:
///   dρ_a/dt += 2 δ h c0 Σ_b (m_b/ρ_b) (ρ_a − ρ_b) (r_ab·∇_a W_ab)/(r² + η),
/// fluid–fluid pairs only. It damps the acoustic noise of weakly-compressible SPH but also
/// diffuses the hydrostatic density gradient away (a known drawback, removed by
/// Fourtakas2019DensityDiffusion).
class MolteniColagrossi2009DensityDiffusion final : public DensityRateTerm {
 public:
  /// @param delta δ [-]; @param h smoothing length [m]; @param c0 sound speed [m/s]
  MolteniColagrossi2009DensityDiffusion(Real delta, Real h, Real c0)
      : m_coefficient(2.0 * delta * h * c0), m_eta(0.01 * h * h) {}
  std::string name() const override { return "molteni-colagrossi-2009"; }
  void addDensityRate(const PairContext& ctx, std::size_t count, std::span<Real> drho) const override;

  /// ψ_ab = ρ_a − ρ_b [kg/m³].
  Real psi(Real rhoA, Real rhoB, const Vec3& /*xab*/) const { return rhoA - rhoB; }
  /// 2 δ h c0 [m²/s].
  Real coefficient() const { return m_coefficient; }
  /// η = 0.01 h² [m²].
  Real eta() const { return m_eta; }

 private:
  Real m_coefficient;
  Real m_eta;
};

/// Density diffusion of Fourtakas et al. (2019) @cite Fourtakas2019 (the DualSPHysics
/// default): the Molteni–Colagrossi term applied to the departure from the hydrostatic
/// density difference, (ρ_a − ρ_b) − (ρ_a^H − ρ_b^H), with
/// ρ_a^H − ρ_b^H = ρ0 [(1 + ρ0 g·r_ab / B)^(1/γ) − 1], so that a fluid at hydrostatic rest
/// is left untouched.
class Fourtakas2019DensityDiffusion final : public DensityRateTerm {
 public:
  Fourtakas2019DensityDiffusion(Real delta, Real h, const TaitEos& eos, const Vec3& gravity)
      : m_coefficient(2.0 * delta * h * eos.c0()), m_eta(0.01 * h * h), m_rho0(eos.rho0()),
        m_scale(eos.rho0() / eos.stiffness()), m_k(1.0 / eos.gamma()), m_g(gravity) {
    m_c1 = m_k;
    m_c2 = m_k * (m_k - 1.0) / 2.0;
    m_c3 = m_k * (m_k - 1.0) * (m_k - 2.0) / 6.0;
  }
  std::string name() const override { return "fourtakas-2019"; }
  void addDensityRate(const PairContext& ctx, std::size_t count, std::span<Real> drho) const override;

  /// ψ_ab = (ρ_a − ρ_b) − (ρ_a^H − ρ_b^H) [kg/m³].
  Real psi(Real rhoA, Real rhoB, const Vec3& xab) const {
    // p_a^H − p_b^H = ρ0 g·r_ab (hydrostatic pressure grows along g). Binomial series of
    // (1 + s)^k − 1 to third order: s = ρ0 g·r_ab / B is below 1e-2 for any pair inside the
    // kernel support of a case that keeps density variations near 1 %, so the truncation
    // error (~s⁴) is below 1e-8 relative; std::pow here cost a third of a step.
    const Real s = m_scale * m_g.dot(xab);
    const Real hydrostatic = std::abs(s) < 0.05 ? m_rho0 * s * (m_c1 + s * (m_c2 + s * m_c3))
                                                : m_rho0 * (std::pow(1.0 + s, m_k) - 1.0);
    return (rhoA - rhoB) - hydrostatic;
  }
  Real coefficient() const { return m_coefficient; }
  Real eta() const { return m_eta; }

 private:
  Real m_coefficient;
  Real m_eta;
  Real m_rho0, m_scale, m_k;
  Real m_c1 = 0.0, m_c2 = 0.0, m_c3 = 0.0;
  Vec3 m_g;
};

/// Density diffusion of Antuono, Colagrossi, Marrone & Molteni (2010) @cite Antuono2010
/// (the δ-SPH scheme): the Molteni–Colagrossi term with the density difference corrected by
/// the renormalised density gradients of both particles,
///   ψ_ab = (ρ_a − ρ_b) − ½ (⟨∇ρ⟩_a + ⟨∇ρ⟩_b)·r_ab,
///   ⟨∇ρ⟩_a = L_a Σ_b V_b (ρ_b − ρ_a) ∇_a W_ab,  L_a = [Σ_b V_b (x_b − x_a) ⊗ ∇_a W_ab]⁻¹,
/// fluid–fluid pairs only. ψ vanishes for any linear density field, so a fluid at rest keeps
/// whatever density gradient holds it there: the hydrostatic one, and the one the pair force's
/// cohesion and wall adhesion set up in a thin film or a lamella. The Molteni–Colagrossi term
/// diffuses the latter away; on an Adami wall a two-layer film then creeps towards the wall
/// and its vertical breathing mode grows until the film flies apart (docs/validation.md,
/// "Thin films at rest"). L_a is inverted on the directions the neighbourhood resolves
/// (eigenvalues above 10⁻³ of the largest): a particle with a one-sided or planar
/// neighbourhood gets the gradient along the resolved directions only. One extra neighbour
/// sweep a step (the gradients); mirror ghosts take their sources' gradients, reflected.
class Antuono2010DensityDiffusion final : public DensityRateTerm {
 public:
  Antuono2010DensityDiffusion(Real delta, Real h, Real c0) : m_coefficient(2.0 * delta * h * c0), m_eta(0.01 * h * h) {}
  std::string name() const override { return "antuono-2010"; }
  void addDensityRate(const PairContext& ctx, std::size_t count, std::span<Real> drho) const override;

  Real coefficient() const { return m_coefficient; }
  Real eta() const { return m_eta; }
  /// The renormalised density gradients of the last evaluation [kg/m⁴], one per fluid particle.
  std::span<const Vec3> densityGradients() const { return m_gradient; }

 private:
  Real m_coefficient;
  Real m_eta;
  mutable std::vector<Vec3> m_gradient;  // scratch of addDensityRate (one term per simulation)
};

/// Names of the density-diffusion models ("none" first), for input checking and docs.
std::vector<std::string> densityDiffusionNames();

/// Builds the density-diffusion term registered under `name`; nullptr for "none".
/// @throws ConfigError (path "/numerics/density_diffusion/model") for an unknown name.
std::unique_ptr<DensityRateTerm> makeDensityDiffusion(const std::string& name, Real delta, Real h,
                                                      const TaitEos& eos, const Vec3& gravity);

}  // namespace sph::physics
