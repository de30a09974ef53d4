#pragma once
/// @file Domain: the box particles live in, with optional periodic axes.
#include <array>
#include <cmath>

#include "sph/core/types.hpp"

namespace sph {

/// The computational box [lo, hi]. On a periodic axis positions wrap into [lo, hi) and pair
/// separations use the minimum image; on the other axes a particle outside is an error,
/// except past an *open* upper side (`openHi`): there the flow goes on, and the box only
/// sizes the neighbour grid, whose last layer of cells holds whatever passed it (cells clamp,
/// NeighbourSearch::CellGrid::cellOf), so pairs beyond the side are still found. That is the
/// open sky above an impact: a secondary droplet faster than the box was sized for flies on
/// instead of ending the run (ImpactCase).
class Domain {
 public:
  Domain() = default;
  Domain(const Vec3& lo, const Vec3& hi, std::array<bool, 3> periodic, Dimension dim,
         std::array<bool, 3> openHi = {false, false, false})
      : m_lo(lo), m_hi(hi), m_periodic(periodic), m_openHi(openHi), m_dim(dim) {
    if (dim == Dimension::Two) m_periodic[2] = m_openHi[2] = false;
    for (std::size_t k = 0; k < 3; ++k) m_openHi[k] = m_openHi[k] && !m_periodic[k];
  }

  const Vec3& lo() const { return m_lo; }
  const Vec3& hi() const { return m_hi; }
  Vec3 length() const { return m_hi - m_lo; }
  bool periodic(int axis) const { return m_periodic[static_cast<std::size_t>(axis)]; }
  bool anyPeriodic() const { return m_periodic[0] || m_periodic[1] || m_periodic[2]; }
  /// True when particles may pass the side x[axis] = hi[axis] (never on a periodic axis).
  bool openHi(int axis) const { return m_openHi[static_cast<std::size_t>(axis)]; }
  const std::array<bool, 3>& openHiSides() const { return m_openHi; }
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

  /// True when x lies inside the box on every non-periodic axis (past an open upper side
  /// counts as inside).
  bool contains(const Vec3& x) const {
    for (int k = 0; k < dims(); ++k) {
      const auto ku = static_cast<std::size_t>(k);
      if (m_periodic[ku]) continue;
      if (!(x[k] >= m_lo[k] && (m_openHi[ku] || x[k] <= m_hi[k]))) return false;
    }
    return true;
  }

 private:
  Vec3 m_lo = Vec3::Zero();
  Vec3 m_hi = Vec3::Ones();
  std::array<bool, 3> m_periodic{false, false, false};
  std::array<bool, 3> m_openHi{false, false, false};
  Dimension m_dim = Dimension::Three;
};

}  // namespace sph
