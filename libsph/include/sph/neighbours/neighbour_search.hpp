#pragma once
/// @file Verlet neighbour lists built on a sorted cell grid, with a skin.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/core/default_init_allocator.hpp"
#include "sph/core/types.hpp"
#include "sph/neighbours/domain.hpp"

namespace sph {

/// Neighbour lists in compressed-row form: the candidates of particle i are
/// indices[offsets[i] .. offsets[i+1]), sorted ascending and excluding i itself. Candidates
/// lie within cutoff + skin at build time (one-sided rows: their own cutoff + skin), so every
/// pair closer than the cutoff is present until some particle has moved more than skin/2.
struct NeighbourList {
  std::vector<std::size_t> offsets;  ///< size n + 1
  UninitialisedVector<std::uint32_t> indices;  ///< every entry written by the build

  std::span<const std::uint32_t> of(std::size_t i) const {
    return {indices.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }
  std::size_t pairCount() const { return indices.size(); }
};

/// Builds and maintains neighbour lists for a fixed cutoff (the kernel support).
///
/// Particles are binned on a grid of cells at least cutoff + skin wide (counting sort,
/// O(N)); each particle scans the 27 (3-D) or 9 (2-D) surrounding cells. The list is rebuilt
/// only when the largest displacement since the last build exceeds skin/2 (Verlet 1967), so
/// the cost per step is O(N) with a small constant. Neighbour order is canonical (ascending
/// index), so sums do not depend on when the list was built: a restarted run reproduces an
/// uninterrupted one bit for bit.
class NeighbourSearch {
 public:
  /// @param cutoff interaction radius [m] (kernel support), > 0
  /// @param skin extra radius [m] ≥ 0 that lets a list live several steps
  /// @throws ConfigError when a periodic axis is shorter than 3 (cutoff + skin).
  NeighbourSearch(const Domain& domain, Real cutoff, Real skin);

  /// Rebuilds the lists if any particle moved more than skin/2 since the last build, or
  /// if `force`. Returns true when it rebuilt.
  bool update(std::span<const Vec3> x, bool force = false);
  /// True when update() would rebuild: the particle count changed or some particle moved
  /// more than skin/2 since the last build.
  bool stale(std::span<const Vec3> x) const;

  /// Rows of particles i ≥ `first` list only candidates j < `first` from the next build on
  /// (for fixed wall particles whose treatment reads only their fluid neighbours: the
  /// wall–wall pairs, most of a wall's candidates, are then never searched or stored).
  /// Rows below `first` are complete. Forces a rebuild at the next update().
  ///
  /// `oneSidedCutoff` [m] (at most the cutoff; default the cutoff) is the reach of those rows:
  /// an Adami wall reads its fluid neighbours within the kernel support only, while the
  /// cutoff may be the longer range of a pair force that fluid rows need (H = 5 Δx against a
  /// support of 2.6 Δx: the wall rows then hold ~1/8 of the candidates).
  /// @throws ConfigError when oneSidedCutoff is not in (0, cutoff].
  void setOneSidedRowsFrom(std::size_t first, Real oneSidedCutoff = 0.0);

  /// Rows of particles in [begin, end) are left empty from the next build on (mirror
  /// ghosts: they are neighbours of others but never sum over their own). Columns are not
  /// affected. Forces a rebuild at the next update().
  void setEmptyRows(std::size_t begin, std::size_t end) {
    m_emptyBegin = begin;
    m_emptyEnd = end;
    m_reference.clear();
  }

  /// Also keep inner lists at a shorter reach from the next build on: the rows of list()
  /// filtered to the candidates within `innerCutoff` + skin [m], in the same (ascending)
  /// order. For a pair force whose range H exceeds the kernel support (H = 5 Δx against
  /// 2.6 Δx): the kernel sweeps then read ~1/8 of the candidates. 0 turns them off (innerList()
  /// is list()). Derived by filtering, they cost no second cell search and no second sort.
  /// @throws ConfigError when innerCutoff is not in [0, cutoff].
  void setInnerCutoff(Real innerCutoff);

  /// Lists within the cutoff + skin (every interaction).
  const NeighbourList& list() const { return m_list; }
  /// Lists within the inner cutoff + skin (the kernel support), or list() when none is set.
  const NeighbourList& innerList() const { return m_innerCutoff > 0.0 ? m_inner : m_list; }
  /// Inner cutoff [m], 0 when none.
  Real innerCutoff() const { return m_innerCutoff; }
  Real cutoff() const { return m_cutoff; }
  /// Reach of the one-sided rows [m] (without the skin): the cutoff unless set lower.
  Real oneSidedCutoff() const { return m_oneSidedCutoff; }
  Real skin() const { return m_skin; }
  /// Number of rebuilds so far.
  long rebuilds() const { return m_rebuilds; }
  /// Mean candidates per particle in the current list.
  Real meanCandidates() const;

 private:
  // A grid of cells at least `reach` wide over the domain (an exact fraction of the length
  // along periodic axes).
  struct CellGrid {
    Int3 cells = Int3::Ones();  // cells per axis
    Vec3 cellSize = Vec3::Ones();
    Vec3 lo = Vec3::Zero();
    Int3 cellOf(const Vec3& x) const;
    std::size_t linear(int cx, int cy, int cz) const {
      return (static_cast<std::size_t>(cz) * static_cast<std::size_t>(cells.y()) + static_cast<std::size_t>(cy)) *
                 static_cast<std::size_t>(cells.x()) +
             static_cast<std::size_t>(cx);
    }
    std::size_t count() const {
      return static_cast<std::size_t>(cells.x()) * static_cast<std::size_t>(cells.y()) *
             static_cast<std::size_t>(cells.z());
    }
  };
  // Particles binned by cell (counting sort, ascending index inside a cell).
  struct CellBins {
    CellGrid grid;
    Real reach2 = 0.0;                   // squared reach (cutoff + skin) of the rows that scan these bins
    std::vector<std::uint32_t> sorted;   // particle indices sorted by cell
    std::vector<std::size_t> cellStart;  // size cells + 1
    std::vector<Real> sortedX;           // positions in cell order: x[0, n), y[n, 2n), z[2n, 3n)
  };

  void build(std::span<const Vec3> x);
  void buildInner(std::span<const Vec3> x);
  CellGrid gridFor(Real reach) const;
  void bin(std::span<const Vec3> x, std::size_t count, CellBins& bins);

  Domain m_domain;
  Real m_cutoff;
  Real m_skin;
  Real m_oneSidedCutoff;
  std::vector<Vec3> m_reference;  // positions at the last build
  std::vector<std::uint32_t> m_cellOfParticle;  // scratch of bin()
  CellBins m_all;  // every particle, for the complete rows
  CellBins m_low;  // particles below m_oneSidedFrom on a grid of the one-sided reach, for the one-sided rows
  std::vector<UninitialisedVector<std::uint32_t>> m_chunkRows;  // per-chunk scratch of build()
  NeighbourList m_list;
  NeighbourList m_inner;  // m_list filtered to m_innerCutoff + skin, when m_innerCutoff > 0
  Real m_innerCutoff = 0.0;
  std::size_t m_oneSidedFrom = static_cast<std::size_t>(-1);
  std::size_t m_emptyBegin = 0, m_emptyEnd = 0;
  long m_rebuilds = 0;
};

/// A permutation that sorts particles along a Morton (Z-order) curve of cells of size
/// `cellSize` [m] from `lo`, separately within [0, split) and [split, n), so that particles
/// close in space are close in memory (fewer cache misses in the pair loops). Within a cell
/// the original order is kept.
std::vector<std::size_t> mortonOrder(std::span<const Vec3> x, const Vec3& lo, Real cellSize, std::size_t split);

}  // namespace sph
