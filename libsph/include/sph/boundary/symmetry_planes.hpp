#pragma once
/// @file Mirror symmetry planes by ghost particles: a normal drop impact is symmetric about
/// two vertical planes through its axis, so a quarter of it (a half in 2-D) plus its mirror
/// images gives the whole flow at a fraction of the cost (issue 6).
///
/// Method (Libersky et al. 1993, J. Comput. Phys. 109, 67, §3 "ghost particles"; the same
/// construction as the mirror boundaries of Colagrossi & Landrini 2003): every owned fluid
/// particle closer to a plane than the ghost margin gets a ghost, its mirror image, with the
/// position reflected, the velocity's normal component reversed and ρ, p, m copied; near an
/// edge or corner where planes on different axes meet, the images across both (all three)
/// planes too. Ghosts are fluid to every neighbour sum, so a particle next to the plane sees
/// exactly the neighbourhood it would see in the whole flow: pressure, viscous and
/// surface-tension forces normal to the plane cancel in the symmetric pairs, and no fluid
/// crosses. Ghosts are not integrated: their state is copied from their sources after every
/// drift and every acceleration evaluation.
///
/// Margin. A fluid particle's sums reach one interaction radius r_c; a wall particle's
/// state (Adami extrapolation, dynamic boundary continuity) reads fluid within r_c of itself,
/// and the walls that real fluid sees reach r_c past the plane. The ghost layer is therefore
/// 2 r_c + skin deep, so every wall particle a real particle sees has its full mirrored
/// neighbourhood, and the set stays valid for as long as the neighbour list (skin/2 of
/// travel per particle). The set is rebuilt whenever the neighbour list is.
#include <cstdint>
#include <span>
#include <vector>

#include "sph/core/types.hpp"
#include "sph/neighbours/domain.hpp"
#include "sph/particles/particle_set.hpp"
#include "sph/scenario/geometry.hpp"

namespace sph::boundary {

/// Removes the fluid particles that lie on or behind any plane (their images stand in for
/// them); walls are kept. Ids are renumbered 0.. in the old order. A no-op without planes.
void removeFluidBehindPlanes(ParticleSet& particles, const std::vector<scenario::SymmetryPlane>& planes);

class SymmetryPlanes {
 public:
  SymmetryPlanes() = default;
  /// @param margin ghost-layer depth [m] (2 r_c + skin, see the file comment)
  /// @throws ConfigError ("/symmetry_planes/<k>/...", the case-file key) when a plane's axis is not a
  ///   non-periodic axis of the domain, its side is not ±1, two planes share an axis and a
  ///   side, the owned region between two planes on one axis is narrower than 2 × margin, or
  ///   the domain does not reach `margin` past the plane on the mirrored side (the ghosts
  ///   must lie inside it).
  SymmetryPlanes(std::vector<scenario::SymmetryPlane> planes, const Domain& domain, Real margin);

  bool empty() const { return m_planes.empty(); }
  const std::vector<scenario::SymmetryPlane>& planes() const { return m_planes; }
  Real margin() const { return m_margin; }

  /// Mirrors back any owned fluid particle that crossed a plane in a drift (position
  /// reflected, normal velocity reversed): the exact flow never crosses, a discrete one can
  /// by round-off or a shifting correction.
  void reflectStrays(ParticleSet& particles) const;
  /// Replaces the ghost range by the images of every owned fluid particle within the margin
  /// of the planes, ordered by image then by source index, and sets their state (refresh()).
  void rebuildGhosts(ParticleSet& particles);
  /// Copies position, velocity, acceleration, ρ, dρ/dt and p from each ghost's source, reflected.
  void refresh(ParticleSet& particles) const;
  /// Sets each ghost's entry of a per-fluid-particle vector field (indexed like the fluid,
  /// ghosts at [ownedFluidCount, ownedFluidCount + ghosts)) to its source's, reflected.
  void mirrorToGhosts(std::span<Vec3> field, std::size_t ownedFluidCount) const;
  /// Copies only the acceleration (after an acceleration evaluation, which skips ghost rows).
  void refreshAcceleration(ParticleSet& particles) const;

  /// The whole flow as fluid particles: the owned fluid and its images across the first
  /// plane listed on each axis (2 copies per plane axis), for diagnostics and output that
  /// must see the full drop. Image k of a particle with id q gets id q + k × (max id + 1), so
  /// ids stay unique and stable across frames. Walls are left out.
  ParticleSet unfold(const ParticleSet& particles) const;
  /// The domain of unfold(): on each plane axis the box mirrored across the first plane;
  /// periodic along an axis with planes at both ends (a mirror at both ends of [a, b] is the
  /// periodic continuation with period 2 (b − a)).
  Domain unfoldedDomain(const Domain& domain) const;

  /// Mirror image of a point and of a vector across the planes of image mask `image`
  /// (bit k = plane k).
  Vec3 reflectPoint(const Vec3& x, std::uint32_t image) const;
  Vec3 reflectVector(const Vec3& v, std::uint32_t image) const;

 private:
  std::vector<scenario::SymmetryPlane> m_planes;
  Real m_margin = 0.0;
  std::vector<std::uint32_t> m_source;  // per ghost: index of its owned source particle
  std::vector<std::uint32_t> m_image;   // per ghost: bit mask of the planes it is mirrored across
};

}  // namespace sph::boundary
