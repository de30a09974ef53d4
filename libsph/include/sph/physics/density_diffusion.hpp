#pragma once
/// @file δ-SPH density diffusion terms.
#include <memory>

#include "sph/physics/tait_eos.hpp"
#include "sph/physics/term.hpp"

namespace sph::physics {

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
      : m_coefficient(2.0 * delta * h * eos.c0()), m_eta(0.01 * h * h), m_eos(eos), m_g(gravity) {}
  std::string name() const override { return "fourtakas-2019"; }
  void addDensityRate(const PairContext& ctx, std::size_t count, std::span<Real> drho) const override;

 private:
  Real m_coefficient;
  Real m_eta;
  TaitEos m_eos;
  Vec3 m_g;
};

/// Names of the density-diffusion models ("none" first), for input checking and docs.
std::vector<std::string> densityDiffusionNames();

/// Builds the density-diffusion term registered under `name`; nullptr for "none".
/// @throws ConfigError (path "/numerics/density_diffusion/model") for an unknown name.
std::unique_ptr<DensityRateTerm> makeDensityDiffusion(const std::string& name, Real delta, Real h,
                                                      const TaitEos& eos, const Vec3& gravity);

}  // namespace sph::physics
