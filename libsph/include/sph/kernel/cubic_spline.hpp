#pragma once
/// @file Cubic B-spline (M4) kernel, support 2h.
#include "sph/core/types.hpp"

namespace sph::kernel {

/// Cubic-spline smoothing kernel of Yang, Dai & Kong (2017), eq. 2 @cite Yang2017,
/// the M4 spline of Monaghan & Lattanzio (1985) @cite Monaghan1985:
///   W(s,h) = σ_d [(2−s)³ − 4(1−s)³] for s < 1, σ_d (2−s)³ for 1 ≤ s < 2, 0 beyond, s = r/h,
/// with σ_d = 1/(4πh³) in 3-D and 5/(14πh²) in 2-D.
class CubicSpline {
 public:
  static constexpr const char* kName = "cubic-spline";

  /// @param h smoothing length [m], > 0.
  CubicSpline(Real h, Dimension dim)
      : m_h(h), m_invH(1.0 / h),
        m_sigma(dim == Dimension::Three ? 1.0 / (4.0 * kPi * h * h * h)
                                        : 5.0 / (14.0 * kPi * h * h)) {}

  /// Smoothing length h [m].
  Real h() const { return m_h; }
  /// Support radius 2h [m]: W = 0 beyond.
  Real support() const { return 2.0 * m_h; }

  /// Kernel value W(r) [1/m^d].
  Real W(Real r) const {
    const Real s = r * m_invH;
    if (s >= 2.0) return 0.0;
    const Real a = 2.0 - s;
    Real w = a * a * a;
    if (s < 1.0) {
      const Real b = 1.0 - s;
      w -= 4.0 * b * b * b;
    }
    return m_sigma * w;
  }

  /// Radial derivative dW/dr [1/m^(d+1)] (≤ 0).
  Real dWdr(Real r) const {
    const Real s = r * m_invH;
    if (s >= 2.0) return 0.0;
    const Real a = 2.0 - s;
    Real d = -3.0 * a * a;
    if (s < 1.0) {
      const Real b = 1.0 - s;
      d += 12.0 * b * b;
    }
    return m_sigma * d * m_invH;
  }

  /// F(r) = (dW/dr)/r, so that ∇_a W_ab = r_ab F(r) [1/m^(d+2)]. Finite as r → 0.
  Real gradFactor(Real r) const {
    const Real s = r * m_invH;
    if (s >= 2.0) return 0.0;
    if (s < 1.0) {
      // (−3(2−s)² + 12(1−s)²)/s = −12 + 9 s, exact and finite at s = 0.
      return m_sigma * (-12.0 + 9.0 * s) * m_invH * m_invH;
    }
    const Real a = 2.0 - s;
    return m_sigma * (-3.0 * a * a) * m_invH / r;
  }

 private:
  Real m_h;
  Real m_invH;
  Real m_sigma;
};

}  // namespace sph::kernel
