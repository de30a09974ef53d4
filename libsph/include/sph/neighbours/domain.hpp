#pragma once
/// @file Domain: the box particles live in, with optional periodic axes.
#include <array>
#include <cmath>

#include "sph/core/types.hpp"

namespace sph {

/// The computational box [lo, hi]. On a periodic axis positions wrap into [lo, hi) and pair
/// separations use the minimum image; on the other axes a particle outside is an error.
class Domain {
 public:
  Domain() = default;
  Domain(const Vec3& lo, const Vec3& hi, std::array<bool, 3> periodic, Dimension dim)
      : m_lo(lo), m_hi(hi), m_periodic(periodic), m_dim(dim) {
    if (dim == Dimension::Two) m_periodic[2] = false;
  }

  const Vec3& lo() const { return m_lo; }
  const Vec3& hi() const { return m_hi; }
  Vec3 length() const { return m_hi - m_lo; }
  bool periodic(int axis) const { return m_periodic[static_cast<std::size_t>(axis)]; }
  bool anyPeriodic() const { return m_periodic[0] || m_periodic[1] || m_periodic[2]; }
  Dimension dimension() const { return m_dim; }
  int dims() const { return toInt(m_dim); }

  /// r_a − r_b with the minimum-image convention on periodic axes [m].
  Vec3 separation(const Vec3& xa, const Vec3& xb) const {
    Vec3 d = xa - xb;
    if (anyPeriodic()) {
      for (int k = 0; k < 3; ++k) {
        if (!m_periodic[static_cast<std::size_t>(k)]) continue;
        const Real L = m_hi[k] - m_lo[k];
        if (d[k] > 0.5 * L) d[k] -= L;
        else if (d[k] < -0.5 * L) d[k] += L;
      }
    }
    return d;
  }

  /// Maps a position back into [lo, hi) along the periodic axes (others untouched).
  void wrap(Vec3& x) const {
    for (int k = 0; k < 3; ++k) {
      if (!m_periodic[static_cast<std::size_t>(k)]) continue;
      const Real L = m_hi[k] - m_lo[k];
      if (x[k] < m_lo[k] || x[k] >= m_hi[k]) {
        x[k] -= L * std::floor((x[k] - m_lo[k]) / L);
        if (x[k] >= m_hi[k]) x[k] = m_lo[k];  // round-off guard
      }
    }
  }

  /// True when x lies inside the box on every non-periodic axis.
  bool contains(const Vec3& x) const {
    for (int k = 0; k < dims(); ++k) {
      if (m_periodic[static_cast<std::size_t>(k)]) continue;
      if (!(x[k] >= m_lo[k] && x[k] <= m_hi[k])) return false;
    }
    return true;
  }

 private:
  Vec3 m_lo = Vec3::Zero();
  Vec3 m_hi = Vec3::Ones();
  std::array<bool, 3> m_periodic{false, false, false};
  Dimension m_dim = Dimension::Three;
};

}  // namespace sph
