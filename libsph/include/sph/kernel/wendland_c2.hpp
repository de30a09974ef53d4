#pragma once
/// @file Wendland C2 kernel, support 2h.
#include "sph/core/types.hpp"

namespace sph::kernel {

/// Wendland C2 kernel @cite Wendland1995, in the scaling of Dehnen & Aly (2012) @cite Dehnen2012
/// with support 2h: W = σ_d (1 − q/2)⁴ (2q + 1), q = r/h < 2, σ_d = 21/(16πh³) in 3-D,
/// 7/(4πh²) in 2-D. Its Fourier transform is positive, so it does not suffer the pairing
/// instability at large neighbour counts.
class WendlandC2 {
 public:
  static constexpr const char* kName = "wendland-c2";

  /// @param h smoothing length [m], > 0.
  WendlandC2(Real h, Dimension dim)
      : m_h(h), m_invH(1.0 / h),
        m_sigma(dim == Dimension::Three ? 21.0 / (16.0 * kPi * h * h * h)
                                        : 7.0 / (4.0 * kPi * h * h)) {}

  Real h() const { return m_h; }
  Real support() const { return 2.0 * m_h; }

  /// Kernel value W(r) [1/m^d].
  Real W(Real r) const {
    const Real q = r * m_invH;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    const Real a2 = a * a;
    return m_sigma * a2 * a2 * (2.0 * q + 1.0);
  }

  /// dW/dr = −5 q σ_d (1 − q/2)³ / h [1/m^(d+1)].
  Real dWdr(Real r) const {
    const Real q = r * m_invH;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    return -5.0 * q * m_sigma * a * a * a * m_invH;
  }

  /// F(r) = (dW/dr)/r = −5 σ_d (1 − q/2)³ / h² (finite at r = 0).
  Real gradFactor(Real r) const {
    const Real q = r * m_invH;
    if (q >= 2.0) return 0.0;
    const Real a = 1.0 - 0.5 * q;
    return -5.0 * m_sigma * a * a * a * m_invH * m_invH;
  }

 private:
  Real m_h;
  Real m_invH;
  Real m_sigma;
};

}  // namespace sph::kernel
