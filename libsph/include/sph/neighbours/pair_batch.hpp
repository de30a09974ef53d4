#pragma once
/// @file A particle's neighbour row as a batch: the pairs inside the cutoff gathered into
/// contiguous arrays (separation, r, kernel gradient factor F), so that the square roots and
/// kernel evaluations run lane-wise (2, 4 or 8 at a time: sph/neighbours/simd.hpp) and the
/// pair sums that follow run without a branch per candidate.
///
/// The batch keeps the row's order and evaluates every pair with the same IEEE operations
/// in the same order as the scalar pair loop (forEachNeighbour + Kernel::gradFactor), so
/// sums over a batch are bit-identical to sums over the row.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/core/types.hpp"
#include "sph/kernel/cubic_spline.hpp"
#include "sph/neighbours/domain.hpp"
#include "sph/neighbours/simd.hpp"

namespace sph {

/// Per-thread scratch of one neighbour row: entries [0, size) are the pairs inside the
/// cutoff, in row order.
struct PairBatch {
  std::vector<std::uint32_t> j;  ///< neighbour index
  std::vector<Vec3> xab;         ///< r_a − r_b (minimum image) [m]
  std::vector<Real> r2;          ///< |r_ab|² [m²]
  std::vector<Real> r;           ///< |r_ab| [m]
  std::vector<Real> F;           ///< (dW/dr)/r [1/m^(d+2)]
  std::size_t size = 0;

  /// Room for a row of n candidates (plus the padding slots of the lane-wise evaluation).
  void reserve(std::size_t n) {
    const std::size_t room = n + simd::kMaxLanes;
    if (j.size() >= room) return;
    j.resize(room);
    xab.resize(room);
    r2.resize(room);
    r.resize(room);
    F.resize(room);
  }

  /// Fills the padding slots after entries [0, size) with the last entry's r² (a positive
  /// value, so the ignored lanes stay finite).
  void padLanes() {
    if (size == 0) return;
    for (std::size_t k = size; k < size + simd::kMaxLanes - 1; ++k) r2[k] = r2[size - 1];
  }


  /// Appends the candidates row[begin, end) of a particle at `xa` that lie closer than the
  /// cutoff (and not on top of it), as forEachNeighbour selects them.
  template <bool kPeriodic>
  void gather(const Vec3& xa, std::span<const std::uint32_t> row, std::size_t begin, std::size_t end,
              const std::vector<Vec3>& x, const Domain& domain, Real cutoff2) {
    std::size_t m = size;
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t b = row[k];
      const Vec3 d = kPeriodic ? domain.separation(xa, x[b]) : Vec3(xa - x[b]);
      const Real d2 = d.squaredNorm();
      j[m] = b;
      xab[m] = d;
      r2[m] = d2;
      m += static_cast<std::size_t>(!(d2 >= cutoff2 || d2 == 0.0));
    }
    size = m;
  }

  /// Fills r and F for entries [0, size) with kernel W.
  template <class Kernel>
  void evaluate(const Kernel& W) {
    for (std::size_t k = 0; k < size; ++k) {
      r[k] = std::sqrt(r2[k]);
      F[k] = W.gradFactor(r[k]);
    }
  }
  /// The cubic spline lane-wise: CubicSpline::gradFactor's operations (simd.hpp).
  void evaluate(const kernel::CubicSpline& W) {
    padLanes();
    // 1/h as CubicSpline stores it, and σ_d from W(0) = 4 σ_d (exact).
    simd::cubicSplineGradFactors(r2.data(), r.data(), F.data(), size, 1.0 / W.h(), 0.25 * W.W(0.0));
  }
};

}  // namespace sph
