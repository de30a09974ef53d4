#include "sph/neighbours/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sph/core/error.hpp"

namespace sph {

namespace {

// Sorts v[0, n) ascending. A row holds ~70 (kernel support) to ~600 (pair-force range H =
// 5 Δx) candidates in 27 cell runs; std::sort on the long rows was 8–10 % of a wet-impact
// profile, its comparisons mispredicting. Long rows take a least-significant-digit radix
// sort on the index's `bytes` bytes (8-bit digits, no comparison); short rows std::sort.
void sortIndices(std::uint32_t* v, std::size_t n, int bytes) {
  if (n < 128) {
    std::sort(v, v + n);
    return;
  }
  thread_local std::vector<std::uint32_t> scratch;
  if (scratch.size() < n) scratch.resize(n);
  std::uint32_t count[4][256] = {};
  for (std::size_t i = 0; i < n; ++i) {
    for (int b = 0; b < bytes; ++b) ++count[b][(v[i] >> (8 * b)) & 0xffu];
  }
  std::uint32_t* src = v;
  std::uint32_t* dst = scratch.data();
  for (int b = 0; b < bytes; ++b) {
    std::uint32_t* c = count[b];
    if (c[src[0] >> (8 * b) & 0xffu] == n) continue;  // one digit value: this pass is the identity
    std::uint32_t start = 0;
    for (int d = 0; d < 256; ++d) {
      const std::uint32_t k = c[d];
      c[d] = start;
      start += k;
    }
    for (std::size_t i = 0; i < n; ++i) dst[c[(src[i] >> (8 * b)) & 0xffu]++] = src[i];
    std::swap(src, dst);
  }
  if (src != v) std::copy(src, src + n, v);
}

// Builds `list` for rows [0, n), appendRow(i, out) appending the candidates of row i to out.
// One pass per row: rows are made in chunks of 512, in parallel, each chunk into its own
// buffer of `chunkRows`, then copied into place once the offsets are known.
template <class AppendRow>
void assembleRows(std::size_t n, std::vector<UninitialisedVector<std::uint32_t>>& chunkRows, NeighbourList& list,
                  AppendRow&& appendRow) {
  constexpr std::size_t kChunk = 512;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  if (chunkRows.size() < chunks) chunkRows.resize(chunks);
  list.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < chunks; ++k) {
    UninitialisedVector<std::uint32_t>& rows = chunkRows[k];
    rows.clear();
    const std::size_t end = std::min(n, (k + 1) * kChunk);
    for (std::size_t i = k * kChunk; i < end; ++i) {
      const std::size_t before = rows.size();
      appendRow(i, rows);
      list.offsets[i + 1] = rows.size() - before;
    }
  }
  for (std::size_t i = 0; i < n; ++i) list.offsets[i + 1] += list.offsets[i];
  list.indices.resize(list.offsets[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < chunks; ++k) {
    const UninitialisedVector<std::uint32_t>& rows = chunkRows[k];
    std::copy(rows.begin(), rows.end(), list.indices.begin() + static_cast<std::ptrdiff_t>(list.offsets[k * kChunk]));
  }
}

}  // namespace

NeighbourSearch::NeighbourSearch(const Domain& domain, Real cutoff, Real skin)
    : m_domain(domain), m_cutoff(cutoff), m_skin(skin), m_oneSidedCutoff(cutoff) {
  if (!(cutoff > 0.0) || !(skin >= 0.0)) {
    throw ConfigError("numerics", "neighbour cutoff must be > 0 and skin >= 0 [m]");
  }
  const Real reach = cutoff + skin;
  static const char* kAxis[3] = {"x", "y", "z"};
  for (int k = 0; k < domain.dims(); ++k) {
    if (domain.periodic(k) && std::floor(domain.length()[k] / reach) < 3.0) {
      throw ConfigError("/domain/periodic",
                        std::string("periodic axis ") + kAxis[k] + " is " + std::to_string(domain.length()[k]) +
                            " m long; it must be at least 3 × (kernel support + skin) = " +
                            std::to_string(3.0 * reach) + " m");
    }
  }
  m_all.grid = gridFor(reach);
  m_all.reach2 = reach * reach;
}

void NeighbourSearch::setOneSidedRowsFrom(std::size_t first, Real oneSidedCutoff) {
  if (oneSidedCutoff == 0.0) oneSidedCutoff = m_cutoff;
  if (!(oneSidedCutoff > 0.0) || oneSidedCutoff > m_cutoff) {
    throw ConfigError("numerics", "one-sided neighbour rows: reach must lie in (0, " + std::to_string(m_cutoff) +
                                      "] m (the cutoff), got " + std::to_string(oneSidedCutoff));
  }
  m_oneSidedFrom = first;
  m_oneSidedCutoff = oneSidedCutoff;
  const Real reach = oneSidedCutoff + m_skin;
  m_low.grid = gridFor(reach);
  m_low.reach2 = reach * reach;
  m_reference.clear();
}

void NeighbourSearch::setInnerCutoff(Real innerCutoff) {
  if (!(innerCutoff >= 0.0) || innerCutoff > m_cutoff) {
    throw ConfigError("numerics", "inner neighbour lists: cutoff must lie in [0, " + std::to_string(m_cutoff) +
                                      "] m (the cutoff; 0 = none), got " + std::to_string(innerCutoff));
  }
  if (innerCutoff == m_cutoff) innerCutoff = 0.0;  // the inner lists would be the lists
  if (innerCutoff != m_innerCutoff) m_reference.clear();
  m_innerCutoff = innerCutoff;
  if (m_innerCutoff == 0.0) m_inner = NeighbourList{};
}

NeighbourSearch::CellGrid NeighbourSearch::gridFor(Real reach) const {
  CellGrid g;
  for (int k = 0; k < 3; ++k) {
    g.lo[k] = m_domain.lo()[k];
    if (k >= m_domain.dims()) {
      g.cells[k] = 1;
      g.cellSize[k] = reach;
      continue;
    }
    const Real length = m_domain.length()[k];
    if (m_domain.periodic(k)) {
      // The constructor checked length ≥ 3 (cutoff + skin) ≥ 3 reach.
      const int n = static_cast<int>(std::floor(length / reach));
      g.cells[k] = n;
      g.cellSize[k] = length / n;
    } else {
      g.cells[k] = std::max(1, static_cast<int>(std::ceil(length / reach)));
      g.cellSize[k] = reach;
    }
  }
  return g;
}

Int3 NeighbourSearch::CellGrid::cellOf(const Vec3& x) const {
  Int3 c;
  for (int k = 0; k < 3; ++k) {
    const int ck = static_cast<int>(std::floor((x[k] - lo[k]) / cellSize[k]));
    c[k] = std::clamp(ck, 0, cells[k] - 1);
  }
  return c;
}

// Counting sort of particles [0, count) by cell of bins.grid (stable: ascending index inside a
// cell), with their positions in cell order, one array per axis: the candidate test in build()
// reads them as contiguous runs (the three cells adjacent along x are adjacent in this order).
void NeighbourSearch::bin(std::span<const Vec3> x, std::size_t count, CellBins& bins) {
  const CellGrid& g = bins.grid;
  const std::size_t cellCount = g.count();
  m_cellOfParticle.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Int3 c = g.cellOf(x[i]);
    m_cellOfParticle[i] = static_cast<std::uint32_t>(g.linear(c.x(), c.y(), c.z()));
  }
  bins.cellStart.assign(cellCount + 1, 0);
  for (std::size_t i = 0; i < count; ++i) ++bins.cellStart[m_cellOfParticle[i] + 1];
  for (std::size_t c = 0; c < cellCount; ++c) bins.cellStart[c + 1] += bins.cellStart[c];
  bins.sorted.resize(count);
  std::vector<std::size_t> fill(bins.cellStart.begin(), bins.cellStart.end() - 1);
  for (std::size_t i = 0; i < count; ++i) bins.sorted[fill[m_cellOfParticle[i]]++] = static_cast<std::uint32_t>(i);
  bins.sortedX.resize(3 * count);
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3& p = x[bins.sorted[k]];
    bins.sortedX[k] = p.x();
    bins.sortedX[count + k] = p.y();
    bins.sortedX[2 * count + k] = p.z();
  }
}

bool NeighbourSearch::stale(std::span<const Vec3> x) const {
  if (m_reference.size() != x.size()) return true;
  const Real limit2 = 0.25 * m_skin * m_skin;
  const std::size_t n = x.size();
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
  for (std::size_t i = 0; i < n; ++i) {
    if (m_domain.separation(x[i], m_reference[i]).squaredNorm() > limit2) moved |= 1;
  }
  return moved != 0;
}

bool NeighbourSearch::update(std::span<const Vec3> x, bool force) {
  const bool needed = force || stale(x);
  if (needed) build(x);
  return needed;
}

void NeighbourSearch::build(std::span<const Vec3> x) {
  const std::size_t n = x.size();
  m_reference.assign(x.begin(), x.end());

  const std::size_t oneSided = m_oneSidedFrom;
  bin(x, n, m_all);
  // One-sided rows list only candidates below `oneSided` (the fluid) within their own reach:
  // they scan bins of those particles alone, on a grid of that reach, so a wall row far from
  // the fluid tests no candidate at all instead of the whole slab around it (walls are most
  // of an impact's particles, and the slab under a surface-tension case is H = 5 Δx deep).
  const bool oneSidedBins = oneSided < n;
  if (oneSidedBins) bin(x, oneSided, m_low);

  const int dz = m_domain.dims() == 3 ? 1 : 0;
  const bool periodicX = m_domain.periodic(0);
  int indexBytes = 1;  // bytes that hold an index below n
  while (indexBytes < 4 && (n - 1) >> (8 * indexBytes) != 0) ++indexBytes;

  // Appends to `out` the candidates of particle i (within cutoff + skin, j ≠ i; when i ≥
  // oneSided, j < oneSided within the one-sided cutoff + skin), in ascending index.
  auto scan = [&](std::size_t i, UninitialisedVector<std::uint32_t>& out) {
    if (i >= m_emptyBegin && i < m_emptyEnd) return;
    const std::size_t limit = i >= oneSided ? oneSided : n;
    const CellBins& bins = i >= oneSided && oneSidedBins ? m_low : m_all;
    const CellGrid& grid = bins.grid;
    const Int3 c = grid.cellOf(x[i]);
    const Real reach2 = bins.reach2;
    const std::size_t binned = bins.sorted.size();
    const std::uint32_t* sorted = bins.sorted.data();
    const std::size_t* cellStart = bins.cellStart.data();
    const Real* sx = bins.sortedX.data();
    const Real* sy = sx + binned;
    const Real* sz = sy + binned;
    const std::size_t first = out.size();
    const Vec3 xi = x[i];
    // Tests sorted positions [s0, s1) against particle i, appending the survivors without a
    // branch per candidate (the outcome of the distance test is unpredictable).
    auto run = [&](std::size_t s0, std::size_t s1) {
      const std::size_t at = out.size();
      out.resize(at + (s1 - s0));
      std::uint32_t* dst = out.data() + at;
      std::size_t kept = 0;
      if (!m_domain.anyPeriodic()) {
        for (std::size_t s = s0; s < s1; ++s) {
          const std::uint32_t j = sorted[s];
          const Real ddx = xi.x() - sx[s], ddy = xi.y() - sy[s], ddz = xi.z() - sz[s];
          const Real d2 = ddx * ddx + ddy * ddy + ddz * ddz;
          dst[kept] = j;
          kept += static_cast<std::size_t>((d2 < reach2) & (j != i) & (j < limit));
        }
      } else {
        for (std::size_t s = s0; s < s1; ++s) {
          const std::uint32_t j = sorted[s];
          const Real d2 = m_domain.separation(xi, Vec3(sx[s], sy[s], sz[s])).squaredNorm();
          dst[kept] = j;
          kept += static_cast<std::size_t>((d2 < reach2) & (j != i) & (j < limit));
        }
      }
      out.resize(at + kept);
    };
    for (int oz = -dz; oz <= dz; ++oz) {
      int cz = c.z() + oz;
      if (cz < 0 || cz >= grid.cells.z()) {
        if (!m_domain.periodic(2)) continue;
        cz = (cz + grid.cells.z()) % grid.cells.z();
      }
      for (int oy = -1; oy <= 1; ++oy) {
        int cy = c.y() + oy;
        if (cy < 0 || cy >= grid.cells.y()) {
          if (!m_domain.periodic(1)) continue;
          cy = (cy + grid.cells.y()) % grid.cells.y();
        }
        if (!periodicX) {
          // Cells cx − 1 .. cx + 1 of this row are one contiguous run of sorted particles.
          const int lo = std::max(c.x() - 1, 0), hi = std::min(c.x() + 1, grid.cells.x() - 1);
          run(cellStart[grid.linear(lo, cy, cz)], cellStart[grid.linear(hi, cy, cz) + 1]);
          continue;
        }
        for (int ox = -1; ox <= 1; ++ox) {
          const int cx = (c.x() + ox + grid.cells.x()) % grid.cells.x();
          const std::size_t cell = grid.linear(cx, cy, cz);
          run(cellStart[cell], cellStart[cell + 1]);
        }
      }
    }
    // Canonical order: ascending index, whatever the cells (sums then do not depend on when
    // the list was built).
    sortIndices(out.data() + first, out.size() - first, indexBytes);
  };

  assembleRows(n, m_chunkRows, m_list, scan);
  if (m_innerCutoff > 0.0) buildInner(x);
  ++m_rebuilds;
}

void NeighbourSearch::buildInner(std::span<const Vec3> x) {
  const std::size_t n = x.size();
  const Real reach = m_innerCutoff + m_skin;
  const Real reach2 = reach * reach;
  const std::size_t oneSided = m_oneSidedFrom;
  // One-sided rows already at or inside the inner reach are copied as they are.
  const bool copyOneSided = m_oneSidedCutoff <= m_innerCutoff;
  const bool periodic = m_domain.anyPeriodic();
  assembleRows(n, m_chunkRows, m_inner, [&](std::size_t i, UninitialisedVector<std::uint32_t>& rows) {
    const auto row = m_list.of(i);
    if (i >= oneSided && copyOneSided) {
      rows.insert(rows.end(), row.begin(), row.end());
      return;
    }
    const std::size_t at = rows.size();
    rows.resize(at + row.size());
    std::uint32_t* dst = rows.data() + at;
    std::size_t kept = 0;
    const Vec3 xi = x[i];
    for (const std::uint32_t j : row) {
      const Real d2 = periodic ? m_domain.separation(xi, x[j]).squaredNorm() : (xi - x[j]).squaredNorm();
      dst[kept] = j;
      kept += static_cast<std::size_t>(d2 < reach2);
    }
    rows.resize(at + kept);
  });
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
