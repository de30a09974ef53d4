#pragma once
/// @file The impact's geometry and the parameters of the outcome definitions, with defaults.
///
/// Every number a definition depends on lives here, with the default from
/// shared/physics/outcomes.md; docs/outcome_definitions.md lists them. Lengths given as
/// multiples of the lattice spacing Δx are dimensionless factors (suffix `Factor`).
#include <cmath>
#include <cstddef>

#include "sph/core/types.hpp"
#include "sph/diagnostics/snapshot_view.hpp"

namespace sph::diagnostics {

/// Round-off allowance [in units of Δx] on the inclusive band limits (contact layer, wall
/// contact, crown top band): a particle exactly on a limit, computed along another path,
/// stays in.
inline constexpr Real kBandRoundOff = 1.0e-9;

/// Where the impact happens and its reference scales.
struct ImpactGeometry {
  Real dx = 0.0;             ///< lattice spacing Δx [m], > 0
  Real d0 = 0.0;             ///< effective drop diameter D0 [m], > 0 (from its particle volume)
  Real impactSpeed = 0.0;    ///< impact speed U [m/s], > 0 (sets t* = t U / D0)
  Real filmThickness = 0.0;  ///< undisturbed film thickness h_f [m], ≥ 0; 0 = dry wall
  Real wallHeight = 0.0;     ///< position of the wall surface on the vertical axis [m]
  /// A point of the impact axis [m]; only its horizontal components are used
  /// (x0, y0 in 3-D; x0 in 2-D).
  Vec3 axis = Vec3::Zero();

  bool wetWall() const { return filmThickness > 0.0; }
};

/// Parameters of the definitions. Defaults are those of outcomes.md.
struct OutcomeSettings {
  Real linkLengthFactor = 1.5;     ///< ℓ/Δx: particles closer than ℓ are linked
  Real wallContactFactor = 1.5;    ///< a body touches the wall when a particle is within this × Δx
  Real contactLayerFactor = 1.5;   ///< contact diameter uses main-body particles with z ≤ this × Δx
  /// 2-D: quantile of |x − x0| over the contact layer taken as the contact radius, in (0, 1];
  /// 1 = max.
  Real contactQuantile = 0.99;
  /// 3-D: the contact radius is where the share of the wall covered by the contact layer,
  /// per annulus of width Δx, falls through this value for the last time; in (0, 1].
  Real contactCoverage = 0.5;
  Real apexRadiusFactor = 1.0;     ///< apex height uses main-body particles with r < this × Δx
  Real crownClearanceFactor = 1.0; ///< crown particles have z > h_f + this × Δx (and r > D0/2)
  Real crownTopBandFactor = 1.0;   ///< D_top averages crown particles within this × Δx of the top
  Real crownBaseBandFactor = 2.0;  ///< D_base looks at z in (h_f, h_f + this × Δx)
  Real lamellaBinFactor = 2.0;     ///< D_lamella: radial velocity in annuli this × Δx wide
  /// D_lamella: the annuli start at this fraction of R = D_base/2 (inside it the drop's
  /// stagnation region, where the lamella has not yet sped up); in [0, 1).
  Real lamellaSearchFrom = 0.2;
  /// D_lamella: every annulus out to the edge must hold at least this × Δx of liquid (its
  /// particles' volume over its area), or the lamella has broken and has no edge.
  Real lamellaLayerFactor = 1.0;
  std::size_t minDropletParticles = 8;  ///< N_min: smaller detached bodies are "unresolved fragments"
  Real crownHeightFraction = 0.1;  ///< a crown "forms" when H_c,max > this × D0
  Real promptSplashTimeStar = 0.5; ///< splash before this t* is "prompt", after it "crown"
  /// A droplet in a frame continues an already counted one when at least this fraction of its
  /// particles belonged to counted droplets before; otherwise it is a new droplet. In (0, 1].
  Real trackerOverlapFraction = 0.5;
  Real gravity = 9.81;             ///< |g| [m/s²] ≥ 0 for the potential energy (g points to the wall)

  /// @throws ConfigError ("/outcomes/<field>") when a factor is out of range.
  void validate() const;
};

/// @throws ConfigError ("/outcomes/geometry/<field>") when Δx, D0 or U is not > 0 or h_f < 0.
void validate(const ImpactGeometry& geometry);

/// Height above the wall surface [m] of a position.
inline Real heightAboveWall(const SnapshotView& view, const ImpactGeometry& g, const Vec3& x) {
  return x[view.vertical()] - g.wallHeight;
}

/// Horizontal distance r [m] from the impact axis (minimum image on periodic axes).
inline Real radialDistance(const SnapshotView& view, const ImpactGeometry& g, const Vec3& x) {
  Vec3 d = view.separation(x, g.axis);
  d[view.vertical()] = 0.0;
  if (view.dims() == 2) d.z() = 0.0;
  return d.norm();
}

}  // namespace sph::diagnostics
