#pragma once
/// @file Tait equation of state.
#include <cmath>

#include "sph/core/types.hpp"

namespace sph::physics {

/// Tait equation of state for weakly-compressible SPH (Monaghan 1994 @cite Monaghan1994;
/// sph-method.md §3): p = B[(ρ/ρ0)^γ − 1] + p_b, B = ρ0 c0²/γ. The background pressure p_b
/// (0 for free-surface flows, where the surface must sit at p = 0) keeps confined flows
/// away from negative pressure and the tensile instability (Morris, Fox & Zhu 1997).
class TaitEos {
 public:
  /// @param rho0 reference density [kg/m³]; @param c0 sound speed [m/s]; @param gamma exponent [-];
  /// @param background background pressure p_b [Pa]
  TaitEos(Real rho0, Real c0, Real gamma, Real background = 0.0)
      : m_rho0(rho0), m_c0(c0), m_gamma(gamma), m_b(rho0 * c0 * c0 / gamma), m_background(background) {}

  /// Pressure p(ρ) [Pa].
  Real pressure(Real rho) const {
    const Real ratio = rho / m_rho0;
    if (m_gamma == 7.0) {
      const Real r2 = ratio * ratio;
      return m_b * (r2 * r2 * r2 * ratio - 1.0) + m_background;
    }
    return m_b * (std::pow(ratio, m_gamma) - 1.0) + m_background;
  }

  /// Density ρ(p) [kg/m³], the inverse of pressure(). Pressures below −B (tension beyond
  /// the EOS's range) are clamped to give ρ → 0⁺ rather than NaN.
  Real density(Real p) const {
    const Real base = std::max(1.0 + (p - m_background) / m_b, 1e-12);
    return m_rho0 * std::pow(base, 1.0 / m_gamma);
  }

  /// Speed of sound at density ρ, c = c0 (ρ/ρ0)^((γ−1)/2) [m/s].
  Real soundSpeed(Real rho) const { return m_c0 * std::pow(rho / m_rho0, 0.5 * (m_gamma - 1.0)); }

  Real rho0() const { return m_rho0; }
  Real c0() const { return m_c0; }
  Real gamma() const { return m_gamma; }
  /// Stiffness B = ρ0 c0²/γ [Pa].
  Real stiffness() const { return m_b; }
  /// Background pressure p_b [Pa].
  Real background() const { return m_background; }

 private:
  Real m_rho0, m_c0, m_gamma, m_b, m_background;
};

}  // namespace sph::physics
