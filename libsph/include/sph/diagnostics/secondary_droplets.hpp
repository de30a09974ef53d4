#pragma once
/// @file Secondary droplets: the detached liquid bodies of a frame, their statistics, and a
/// tracker that counts each droplet once across frames.
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sph/diagnostics/liquid_bodies.hpp"
#include "sph/diagnostics/outcome_settings.hpp"
#include "sph/diagnostics/snapshot_view.hpp"

namespace sph::diagnostics {

/// One secondary droplet in one frame.
struct SecondaryDroplet {
  std::size_t body = 0;          ///< index into LiquidBodies::bodies of the frame
  std::size_t particles = 0;
  Real mass = 0.0;               ///< [kg]
  Real dropMass = 0.0;           ///< drop-origin part [kg]
  Real filmMass = 0.0;           ///< film-origin part [kg]
  Real volume = 0.0;             ///< Σ m/ρ [m³] (2-D: [m²])
  Real diameter = 0.0;           ///< equivalent diameter d [m] (equivalentDiameter of volume)
  Vec3 centroid = Vec3::Zero();  ///< centre of mass [m]
  Vec3 velocity = Vec3::Zero();  ///< centre-of-mass velocity [m/s]
  Real normalSpeed = 0.0;        ///< velocity component away from the wall [m/s] (signed)
  Real tangentialSpeed = 0.0;    ///< |velocity parallel to the wall| [m/s]
  Real radialSpeed = 0.0;        ///< velocity along the outward horizontal direction from the axis [m/s] (signed)
  /// Ejection angle from the wall plane, atan2(normalSpeed, tangentialSpeed) [rad] in
  /// [−π/2, π/2]: +π/2 straight up, 0 parallel to the wall.
  Real ejectionAngle = 0.0;
};

/// The detached bodies of one frame, split at N_min particles.
struct DropletFrame {
  std::vector<SecondaryDroplet> droplets;  ///< detached bodies with ≥ N_min particles
  std::size_t fragments = 0;               ///< detached bodies with < N_min particles
  Real fragmentMass = 0.0;                 ///< their total mass [kg]
  std::size_t deposited = 0;               ///< bodies apart from the main one that touch the wall
  Real depositedMass = 0.0;                ///< their total mass [kg]
  Real splashedMass = 0.0;                 ///< Σ mass of the droplets [kg]
  Real splashedDropMass = 0.0;             ///< drop-origin part of splashedMass [kg]
  Real splashedFilmMass = 0.0;             ///< film-origin part of splashedMass [kg]
};

/// Every body except the main one is apart from it; of those, the ones that touch the wall
/// (touchesWall: liquid left on the wall, e.g. the rim of a torn lamella or the puddle of a
/// crater whose film has parted) are deposited, and the others are detached: secondary
/// droplets, or fragments below N_min particles. Droplets are listed in body order.
DropletFrame secondaryDroplets(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                               const ImpactGeometry& geometry, const OutcomeSettings& settings);

/// Size and speed moments of a set of droplets (number averages over droplets).
struct DropletStatistics {
  std::size_t count = 0;
  Real d10 = 0.0;               ///< Σ d / N [m]
  Real d32 = 0.0;               ///< Σ d³ / Σ d² (Sauter mean) [m]
  Real dMax = 0.0;              ///< [m]
  Real meanNormalSpeed = 0.0;   ///< [m/s]
  Real meanTangentialSpeed = 0.0;  ///< [m/s]
};

/// Moments of `droplets`; all zero when there are none.
DropletStatistics dropletStatistics(const std::vector<SecondaryDroplet>& droplets);

/// A droplet counted by the tracker.
struct TrackedDroplet {
  std::size_t serial = 0;        ///< 0, 1, 2, … in order of detachment
  Real detachmentTime = 0.0;     ///< first frame time it was seen detached [s]
  SecondaryDroplet atDetachment; ///< its state in that frame
  Real lastSeenTime = 0.0;       ///< last frame time a droplet continued it [s]
  SecondaryDroplet lastSeen;     ///< the (largest-overlap) continuing droplet in that frame
};

/// Counts secondary droplets once across frames, by the particle ids they hold.
///
/// Each id is owned by at most one counted droplet (the first that held it). A droplet of a
/// new frame continues the counted droplet that owns most of its particles when the owned
/// share is ≥ trackerOverlapFraction; otherwise it is a new droplet, counted with this frame's
/// time as its detachment time. Its unowned ids then pass to the droplet it was matched to or
/// created as. So a droplet that splits, merges with another or falls back into the main
/// body and leaves again is not counted twice. Frames must come in increasing time.
class DropletTracker {
 public:
  explicit DropletTracker(Real overlapFraction = 0.5);

  /// Feeds one frame at time `t` [s]; returns the serials of the droplets first counted in it.
  /// @throws ConfigError when t is not after the previous frame's time.
  std::vector<std::size_t> addFrame(Real t, const SnapshotView& view, const LiquidBodies& bodies,
                                    const DropletFrame& frame);

  const std::vector<TrackedDroplet>& droplets() const { return m_droplets; }
  std::size_t count() const { return m_droplets.size(); }
  std::size_t frames() const { return m_frames; }

  /// Everything the tracker holds, for a checkpoint of a run in progress (sph-batch): a
  /// tracker rebuilt by fromState() continues exactly as this one would.
  struct State {
    Real overlapFraction = 0.5;
    std::vector<TrackedDroplet> droplets;
    std::vector<std::pair<std::int64_t, std::size_t>> owner;  ///< particle id -> serial, sorted by id
    std::size_t frames = 0;
    Real lastTime = 0.0;
  };
  State state() const;
  /// @throws ConfigError on an overlap fraction outside (0, 1] or an owner serial out of range.
  static DropletTracker fromState(State state);

 private:
  Real m_overlapFraction;
  std::vector<TrackedDroplet> m_droplets;
  std::unordered_map<std::int64_t, std::size_t> m_owner;  // particle id -> serial
  std::size_t m_frames = 0;
  Real m_lastTime = 0.0;
};

}  // namespace sph::diagnostics
