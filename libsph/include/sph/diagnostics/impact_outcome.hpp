#pragma once
/// @file One impact reduced to outcomes: every definition applied to one frame
/// (analyseFrame), and the accumulator that turns frames into time series, maxima, the
/// droplet count and the regime label. Definitions: docs/outcome_definitions.md.
#include <optional>
#include <string_view>
#include <vector>

#include "sph/diagnostics/energies.hpp"
#include "sph/diagnostics/liquid_bodies.hpp"
#include "sph/diagnostics/outcome_settings.hpp"
#include "sph/diagnostics/secondary_droplets.hpp"
#include "sph/diagnostics/snapshot_view.hpp"
#include "sph/diagnostics/spread_and_crown.hpp"

namespace sph::diagnostics {

/// Every outcome of one frame. Lengths [m], times [s], masses [kg], energies [J] (2-D: per
/// unit depth). Optional values are empty where the definition does not apply (no liquid on
/// the axis, no crown, …); the time-series writer stores them as NaN.
struct FrameOutcome {
  Real time = 0.0;                   ///< t [s]
  Real timeStar = 0.0;               ///< t* = t U / D0 [-]
  std::size_t bodies = 0;            ///< number of liquid bodies
  bool mainTouchesWall = false;      ///< the main body touches the wall
  Real mainDropMass = 0.0;           ///< drop-origin mass in the main body [kg]
  /// Set by the accumulator: the drop has reached the wall or film by this frame (some frame
  /// so far had a main body touching the wall and holding drop-origin liquid). Before
  /// contact, detached bodies are the incoming drop, not secondary droplets: the accumulator
  /// empties `droplets` and does not feed them to the tracker. analyseFrame() leaves it false.
  bool afterContact = false;
  /// Set by the accumulator: distinct secondary droplets counted up to this frame (tracker).
  std::size_t dropletsCounted = 0;
  Real mainMass = 0.0;               ///< [kg]
  Vec3 mainVelocity = Vec3::Zero();  ///< centre-of-mass velocity of the main body [m/s]
  Real contactDiameter = 0.0;        ///< D_c [m]
  Real beta = 0.0;                   ///< β = D_c / D0 [-]
  std::optional<Real> apexHeight;    ///< H_apex [m]
  std::optional<Crown> crown;        ///< H_c, D_top, D_base
  DropletFrame droplets;             ///< this frame's secondary droplets and fragments
  Energies energies;                 ///< kinetic, potential, liquid mass
};

/// Applies every frame definition to one snapshot (finds the bodies itself).
/// @throws ConfigError on a bad view, geometry or settings.
FrameOutcome analyseFrame(Real t, const SnapshotView& view, const ImpactGeometry& geometry,
                          const OutcomeSettings& settings);
/// As above, with bodies already found (they must come from `view`).
FrameOutcome analyseFrame(Real t, const SnapshotView& view, const LiquidBodies& bodies,
                          const ImpactGeometry& geometry, const OutcomeSettings& settings);

/// The regime label of one impact (outcomes.md, "Regimes").
enum class Regime { Deposition, Crown, Splash, Rebound };
/// Subtype of a splash: by the time of the first detachment.
enum class SplashKind { None, Prompt, Crown };

/// "deposition", "crown", "splash", "rebound".
std::string_view regimeName(Regime regime);
/// "none", "prompt", "crown".
std::string_view splashKindName(SplashKind kind);

/// The summary row of one impact.
struct ImpactSummary {
  std::size_t frames = 0;
  Real betaMax = 0.0;              ///< max β over the frames [-]
  Real betaMaxTime = 0.0;          ///< t at β_max (first frame reaching it) [s]
  Real betaMaxTimeStar = 0.0;      ///< t*_max [-]
  /// False when β_max is at the last frame: the run may have ended before maximum spread.
  bool betaMaxReached = false;
  Real crownHeightMax = 0.0;       ///< H_c,max [m] (0 when no crown was ever seen; NaN on a dry wall)
  Real crownHeightMaxTime = 0.0;   ///< [s]
  Real crownHeightMaxTimeStar = 0.0;  ///< t*_Hmax [-]
  bool crownFormed = false;        ///< H_c,max > crownHeightFraction × D0
  bool touchedWall = false;        ///< contact was made in some frame (see FrameOutcome::afterContact)
  std::optional<Real> contactTime;       ///< first frame time with contact [s]
  std::optional<Real> reboundTime;       ///< first frame after contact with the main body off the wall [s]
  std::optional<Real> reboundVelocity;   ///< its centre-of-mass vertical velocity then [m/s]
  std::size_t dropletsCounted = 0;       ///< distinct secondary droplets over the run (tracker)
  std::optional<Real> firstDetachmentTime;  ///< [s]
  DropletFrame finalDroplets;            ///< secondary droplets of the last frame
  DropletStatistics finalStatistics;     ///< their size and speed moments
  Real dropMass = 0.0;                   ///< drop-origin liquid mass of the first frame [kg]
  Real splashedMassFraction = 0.0;       ///< final splashed mass / dropMass [-] (can exceed 1 on a wet wall)
  Real massError = 0.0;                  ///< last frame's liquid mass / first frame's − 1 [-]
  Regime regime = Regime::Deposition;
  SplashKind splashKind = SplashKind::None;
};

/// Fed frame after frame (increasing t), keeps the time series, tracks droplets and decides
/// the regime. A value type: one per case.
class ImpactOutcomeAccumulator {
 public:
  /// @throws ConfigError on bad geometry or settings.
  ImpactOutcomeAccumulator(const ImpactGeometry& geometry, const OutcomeSettings& settings = {});

  /// Analyses the frame at time `t` [s] and appends it; returns the stored outcome (the
  /// reference is valid until the next addFrame).
  /// @throws ConfigError on a bad view or a time not after the previous frame's.
  const FrameOutcome& addFrame(Real t, const SnapshotView& view);

  const std::vector<FrameOutcome>& series() const { return m_series; }
  const DropletTracker& tracker() const { return m_tracker; }
  const ImpactGeometry& geometry() const { return m_geometry; }
  const OutcomeSettings& settings() const { return m_settings; }
  /// The summary of the frames so far, with the regime decided from them.
  ImpactSummary summary() const;

  /// What the accumulator has gathered (its geometry and settings come from the case), for a
  /// checkpoint of a run in progress: restore() with the same geometry and settings continues
  /// exactly as this accumulator would (sph-batch's case checkpoints, sph::io::outcome_state).
  struct State {
    std::vector<FrameOutcome> series;
    DropletTracker::State tracker;
    Real dropMass = 0.0;
    bool touched = false;
    std::optional<Real> contactTime;
    std::optional<Real> reboundTime;
    std::optional<Real> reboundVelocity;
  };
  State state() const;
  /// @throws ConfigError on bad geometry or settings, or a state whose tracker does not match
  ///   settings.trackerOverlapFraction.
  static ImpactOutcomeAccumulator restore(const ImpactGeometry& geometry, const OutcomeSettings& settings,
                                          State state);

 private:
  ImpactGeometry m_geometry;
  OutcomeSettings m_settings;
  std::vector<FrameOutcome> m_series;
  DropletTracker m_tracker;
  Real m_dropMass = 0.0;
  bool m_touched = false;
  std::optional<Real> m_contactTime;
  std::optional<Real> m_reboundTime;
  std::optional<Real> m_reboundVelocity;
};

}  // namespace sph::diagnostics
