#pragma once
/// @file Shape of the main liquid body: contact diameter and apex height (dry wall), crown
/// height and diameters (wet wall). Pure functions; definitions in docs/outcome_definitions.md.
#include <optional>

#include "sph/diagnostics/liquid_bodies.hpp"
#include "sph/diagnostics/outcome_settings.hpp"
#include "sph/diagnostics/snapshot_view.hpp"

namespace sph::diagnostics {

/// Contact (wetted) diameter D_c [m] of the contact layer: the main-body particles with
/// height ≤ contactLayerFactor·Δx. 0 when no main-body particle is that close to the wall.
/// - 3-D: the wetted front. Each contact-layer particle covers its Δx × Δx footprint on the
///   wall (rasterised on Δx/4 sub-cells, so the covered area does not depend on where the
///   particles sit relative to the axis). Annulus k is the ring k Δx ≤ r < (k + 1) Δx. The
///   covered share f_k of each annulus, linearly interpolated between the annuli's
///   mid-radii (k + ½) Δx, falls through `contactCoverage` for the last time at the front
///   radius; D_c is twice it. A lattice spoke or a stray particle beyond a lamella covers a
///   small share of its annulus and does not move the front; holes in a lamella and a dry
///   centre inside a rim do not pull it in while more than half of each annulus is wet.
/// - 2-D: the wetted length, 2 × the `contactQuantile` quantile (linear interpolation
///   between order statistics) of |x − x0|.
Real contactDiameter(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                     const ImpactGeometry& geometry, const OutcomeSettings& settings);

/// Apex height H_apex [m]: max height above the wall of the main-body particles on the axis
/// (r < apexRadiusFactor·Δx). Empty when no main-body particle is on the axis.
std::optional<Real> apexHeight(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                               const ImpactGeometry& geometry, const OutcomeSettings& settings);

/// The crown of one frame.
struct Crown {
  Real height = 0.0;        ///< H_c = max z of crown particles − h_f [m]
  Real topDiameter = 0.0;   ///< D_top = 2 × mean r of crown particles within the top band [m]
  /// D_base = 2 × outermost r of main-body particles with h_f < z < h_f + crownBaseBandFactor·Δx
  /// [m]; empty when no main-body particle lies in that band.
  std::optional<Real> baseDiameter;
  std::size_t particles = 0;  ///< number of crown particles
  /// D_lamella = 2 × the radius of the lamella's edge [m], on a wet wall: the inner end of the
  /// foot over which the film is drawn up into the crown wall, D_base being its outer end (the
  /// toe). The main body between lamellaSearchFrom·R and R = D_base/2 is cut into annuli of
  /// lamellaBinFactor·Δx; the edge is the centre of the annulus whose particles have the
  /// largest mean radial velocity (inside it the lamella still speeds outward, outside it the
  /// crown's foot slows it down: Yarin & Weiss, J. Fluid Mech. 283, 141 (1995), §2, the
  /// kinematic discontinuity where the lamella meets the film). Empty on a dry wall, without
  /// a base, when fewer than three annuli hold particles, when the peak is in the first
  /// annulus (no lamella inside it to have sped up), or when an annulus out to the peak holds
  /// less than lamellaLayerFactor·Δx of liquid (the lamella has broken: a layer thinner than a
  /// particle is stray particles, not a lamella).
  std::optional<Real> lamellaEdgeDiameter;
};

/// The crown: main-body particles with z > h_f + crownClearanceFactor·Δx and r > D0/2
/// (heights above the wall). Empty when there are none. Works on a dry wall too (h_f = 0:
/// a lifted lamella rim), there without the lamella's edge.
std::optional<Crown> crownGeometry(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                                   const ImpactGeometry& geometry, const OutcomeSettings& settings);

}  // namespace sph::diagnostics
