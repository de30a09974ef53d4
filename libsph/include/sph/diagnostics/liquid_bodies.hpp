#pragma once
/// @file Liquid bodies: connected components of the liquid particles under a link length.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sph/core/types.hpp"
#include "sph/diagnostics/outcome_settings.hpp"
#include "sph/diagnostics/snapshot_view.hpp"

namespace sph::diagnostics {

/// One connected component of liquid particles.
struct LiquidBody {
  std::size_t particles = 0;       ///< number of particles
  Real mass = 0.0;                 ///< Σ m [kg]
  Real dropMass = 0.0;             ///< Σ m of drop-origin particles [kg]
  Real filmMass = 0.0;             ///< Σ m of film-origin particles [kg]
  Real volume = 0.0;               ///< Σ m/ρ [m³] (3-D) or [m²] (2-D, per unit depth)
  Vec3 centroid = Vec3::Zero();    ///< centre of mass [m] (unwrapped across periodic axes, then wrapped)
  Vec3 velocity = Vec3::Zero();    ///< centre-of-mass velocity Σ m u / Σ m [m/s]
  Real minVertical = 0.0;          ///< lowest vertical coordinate of its particles [m]
  Real maxVertical = 0.0;          ///< highest vertical coordinate of its particles [m]
};

/// All liquid bodies of a snapshot. Bodies are numbered in the order of their lowest particle
/// index, and each body's members are in ascending index order, so the result does not
/// depend on hashing or thread order.
struct LiquidBodies {
  Real linkLength = 0.0;                   ///< ℓ [m] used
  std::vector<LiquidBody> bodies;
  /// body of particle i; kNotLiquid for non-liquid particles
  std::vector<std::uint32_t> bodyOf;
  std::vector<std::size_t> memberOffsets;  ///< size bodies + 1
  std::vector<std::uint32_t> members;      ///< particle indices, body b at [offsets[b], offsets[b+1])

  static constexpr std::uint32_t kNotLiquid = 0xffffffffu;

  std::size_t count() const { return bodies.size(); }
  std::span<const std::uint32_t> membersOf(std::size_t b) const {
    return {members.data() + memberOffsets[b], memberOffsets[b + 1] - memberOffsets[b]};
  }
};

/// Connected components of the liquid particles: i and j are linked when |x_i − x_j| < ℓ
/// (minimum image on the view's periodic axes). Uses a hashed cell grid of cell size ≥ ℓ
/// and union–find, O(N) expected for N particles; serial, so the result is deterministic.
/// @param linkLength ℓ [m], > 0
/// @throws ConfigError when ℓ is not > 0 or the view is inconsistent (SnapshotView::validate).
LiquidBodies findLiquidBodies(const SnapshotView& view, Real linkLength);

/// The main body and whether it touches the wall.
struct MainBody {
  std::size_t index = 0;     ///< into LiquidBodies::bodies
  bool touchesWall = false;  ///< some particle within `touchDistance` of the wall
};

/// The main body per outcomes.md: of the bodies that touch the wall (lowest particle at most
/// `touchDistance` [m] above `wallHeight` [m]), the one with the most mass. When no body
/// touches the wall (a rebound, or before contact), the heaviest body overall, with
/// touchesWall = false. Ties go to the lower body number. Empty when there is no liquid.
std::optional<MainBody> findMainBody(const LiquidBodies& bodies, Real wallHeight, Real touchDistance);
/// As above with the settings' rule: touchDistance = (wallContactFactor + kBandRoundOff) Δx.
std::optional<MainBody> findMainBody(const LiquidBodies& bodies, const ImpactGeometry& geometry,
                                     const OutcomeSettings& settings);

/// Whether `body` touches the wall by the settings' rule: its lowest particle at most
/// (wallContactFactor + kBandRoundOff) Δx above the wall surface.
bool touchesWall(const LiquidBody& body, const ImpactGeometry& geometry, const OutcomeSettings& settings);

}  // namespace sph::diagnostics
