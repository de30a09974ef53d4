#include "sph/neighbours/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sph/core/error.hpp"

namespace sph {

NeighbourSearch::NeighbourSearch(const Domain& domain, Real cutoff, Real skin)
    : m_domain(domain), m_cutoff(cutoff), m_skin(skin) {
  if (!(cutoff > 0.0) || !(skin >= 0.0)) {
    throw ConfigError("numerics", "neighbour cutoff must be > 0 and skin >= 0 [m]");
  }
  const Real reach = cutoff + skin;
  static const char* kAxis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (k >= domain.dims()) {
      m_cells[k] = 1;
      m_cellSize[k] = reach;
      m_gridLo[k] = domain.lo()[k];
      continue;
    }
    const Real length = domain.length()[k];
    m_gridLo[k] = domain.lo()[k];
    if (domain.periodic(k)) {
      const int n = static_cast<int>(std::floor(length / reach));
      if (n < 3) {
        throw ConfigError("/domain/periodic",
                          std::string("periodic axis ") + kAxis[k] + " is " + std::to_string(length) +
                              " m long; it must be at least 3 × (kernel support + skin) = " +
                              std::to_string(3.0 * reach) + " m");
      }
      m_cells[k] = n;
      m_cellSize[k] = length / n;
    } else {
      m_cells[k] = std::max(1, static_cast<int>(std::ceil(length / reach)));
      m_cellSize[k] = reach;
    }
  }
}

Int3 NeighbourSearch::cellOf(const Vec3& x) const {
  Int3 c;
  for (int k = 0; k < 3; ++k) {
    const int ck = static_cast<int>(std::floor((x[k] - m_gridLo[k]) / m_cellSize[k]));
    c[k] = std::clamp(ck, 0, m_cells[k] - 1);
  }
  return c;
}

bool NeighbourSearch::update(std::span<const Vec3> x, bool force) {
  bool needed = force || m_reference.size() != x.size();
  if (!needed) {
    const Real limit2 = 0.25 * m_skin * m_skin;
    const std::size_t n = x.size();
    int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
    for (std::size_t i = 0; i < n; ++i) {
      if (m_domain.separation(x[i], m_reference[i]).squaredNorm() > limit2) moved |= 1;
    }
    needed = moved != 0;
  }
  if (needed) build(x);
  return needed;
}

void NeighbourSearch::build(std::span<const Vec3> x) {
  const std::size_t n = x.size();
  const std::size_t cellCount = static_cast<std::size_t>(m_cells.x()) *
                                static_cast<std::size_t>(m_cells.y()) *
                                static_cast<std::size_t>(m_cells.z());
  m_reference.assign(x.begin(), x.end());

  // Counting sort of particles by cell (stable: ascending index inside a cell).
  m_cellOfParticle.resize(n);
  m_cellStart.assign(cellCount + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Int3 c = cellOf(x[i]);
    const auto cell = static_cast<std::uint32_t>(linear(c.x(), c.y(), c.z()));
    m_cellOfParticle[i] = cell;
    ++m_cellStart[cell + 1];
  }
  for (std::size_t c = 0; c < cellCount; ++c) m_cellStart[c + 1] += m_cellStart[c];
  m_sorted.resize(n);
  {
    std::vector<std::size_t> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (std::size_t i = 0; i < n; ++i) m_sorted[fill[m_cellOfParticle[i]]++] = static_cast<std::uint32_t>(i);
  }

  const Real reach2 = (m_cutoff + m_skin) * (m_cutoff + m_skin);
  const int dz = m_domain.dims() == 3 ? 1 : 0;

  // Visits the candidates of particle i; `emit(j)` for each one within cutoff + skin.
  auto scan = [&](std::size_t i, auto&& emit) {
    const Int3 c = cellOf(x[i]);
    for (int oz = -dz; oz <= dz; ++oz) {
      int cz = c.z() + oz;
      if (cz < 0 || cz >= m_cells.z()) {
        if (!m_domain.periodic(2)) continue;
        cz = (cz + m_cells.z()) % m_cells.z();
      }
      for (int oy = -1; oy <= 1; ++oy) {
        int cy = c.y() + oy;
        if (cy < 0 || cy >= m_cells.y()) {
          if (!m_domain.periodic(1)) continue;
          cy = (cy + m_cells.y()) % m_cells.y();
        }
        for (int ox = -1; ox <= 1; ++ox) {
          int cx = c.x() + ox;
          if (cx < 0 || cx >= m_cells.x()) {
            if (!m_domain.periodic(0)) continue;
            cx = (cx + m_cells.x()) % m_cells.x();
          }
          const std::size_t cell = linear(cx, cy, cz);
          for (std::size_t s = m_cellStart[cell]; s < m_cellStart[cell + 1]; ++s) {
            const std::uint32_t j = m_sorted[s];
            if (j == i) continue;
            if (m_domain.separation(x[i], x[j]).squaredNorm() < reach2) emit(j);
          }
        }
      }
    }
  };

  m_list.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t count = 0;
    scan(i, [&](std::uint32_t) { ++count; });
    m_list.offsets[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) m_list.offsets[i + 1] += m_list.offsets[i];
  m_list.indices.resize(m_list.offsets[n]);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t* out = m_list.indices.data() + m_list.offsets[i];
    std::uint32_t* begin = out;
    scan(i, [&](std::uint32_t j) { *out++ = j; });
    std::sort(begin, out);
  }
  ++m_rebuilds;
}

Real NeighbourSearch::meanCandidates() const {
  const std::size_t n = m_list.offsets.empty() ? 0 : m_list.offsets.size() - 1;
  return n == 0 ? 0.0 : static_cast<Real>(m_list.pairCount()) / static_cast<Real>(n);
}

namespace {
// Spreads the low 21 bits of v so that two zero bits separate each (3-D Morton interleave).
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

std::vector<std::size_t> mortonOrder(std::span<const Vec3> x, const Vec3& lo, Real cellSize, std::size_t split) {
  const std::size_t n = x.size();
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const Real cell = std::floor((x[i][k] - lo[k]) / cellSize);
      c[k] = static_cast<std::uint64_t>(std::clamp(cell, 0.0, 2097151.0));
    }
    code[i] = spreadBits(c[0]) | spreadBits(c[1]) << 1 | spreadBits(c[2]) << 2;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  auto byCode = [&](std::size_t a, std::size_t b) { return code[a] < code[b]; };
  std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(split), byCode);
  std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(split), order.end(), byCode);
  return order;
}

}  // namespace sph
