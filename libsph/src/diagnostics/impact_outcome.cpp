#include "sph/diagnostics/impact_outcome.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sph/core/error.hpp"

namespace sph::diagnostics {

FrameOutcome analyseFrame(Real t, const SnapshotView& view, const ImpactGeometry& geometry,
                          const OutcomeSettings& settings) {
  validate(geometry);
  settings.validate();
  const LiquidBodies bodies = findLiquidBodies(view, settings.linkLengthFactor * geometry.dx);
  return analyseFrame(t, view, bodies, geometry, settings);
}

FrameOutcome analyseFrame(Real t, const SnapshotView& view, const LiquidBodies& bodies,
                          const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  validate(geometry);
  settings.validate();
  FrameOutcome out;
  out.time = t;
  out.timeStar = t * geometry.impactSpeed / geometry.d0;
  out.bodies = bodies.count();
  out.energies = liquidEnergies(view, geometry, settings);
  const auto main = findMainBody(bodies, geometry, settings);
  if (!main) return out;
  const LiquidBody& body = bodies.bodies[main->index];
  out.mainTouchesWall = main->touchesWall;
  out.mainMass = body.mass;
  out.mainVelocity = body.velocity;
  out.mainDropMass = body.dropMass;
  // The spread factor is a dry-wall outcome (outcomes.md): on a film the main body is drop and
  // film together and its contact diameter would be the film's width, so it is not defined.
  if (geometry.wetWall()) {
    out.contactDiameter = out.beta = std::numeric_limits<Real>::quiet_NaN();
  } else {
    out.contactDiameter = contactDiameter(view, bodies, *main, geometry, settings);
    out.beta = out.contactDiameter / geometry.d0;
  }
  out.apexHeight = apexHeight(view, bodies, *main, geometry, settings);
  // The crown is a wet-wall outcome (outcomes.md "Wet wall"): on a dry wall the same rule
  // would report the spreading rim, so it is left empty there.
  if (geometry.wetWall()) out.crown = crownGeometry(view, bodies, *main, geometry, settings);
  out.droplets = secondaryDroplets(view, bodies, *main, geometry, settings);
  return out;
}

std::string_view regimeName(Regime regime) {
  switch (regime) {
    case Regime::Deposition: return "deposition";
    case Regime::Crown: return "crown";
    case Regime::Splash: return "splash";
    case Regime::Rebound: return "rebound";
  }
  return "unknown";
}

std::string_view splashKindName(SplashKind kind) {
  switch (kind) {
    case SplashKind::None: return "none";
    case SplashKind::Prompt: return "prompt";
    case SplashKind::Crown: return "crown";
  }
  return "unknown";
}

ImpactOutcomeAccumulator::ImpactOutcomeAccumulator(const ImpactGeometry& geometry, const OutcomeSettings& settings)
    : m_geometry(geometry), m_settings(settings), m_tracker(settings.trackerOverlapFraction) {
  validate(m_geometry);
  m_settings.validate();
}

ImpactOutcomeAccumulator::State ImpactOutcomeAccumulator::state() const {
  return {m_series, m_tracker.state(), m_dropMass, m_touched, m_contactTime, m_reboundTime, m_reboundVelocity};
}

ImpactOutcomeAccumulator ImpactOutcomeAccumulator::restore(const ImpactGeometry& geometry,
                                                           const OutcomeSettings& settings, State state) {
  ImpactOutcomeAccumulator a(geometry, settings);
  if (state.tracker.overlapFraction != a.m_settings.trackerOverlapFraction) {
    std::ostringstream msg;
    msg << "the saved tracker's overlap fraction " << state.tracker.overlapFraction << " differs from the case's "
        << a.m_settings.trackerOverlapFraction;
    throw ConfigError("/outcomes/tracker_overlap_fraction", msg.str());
  }
  a.m_series = std::move(state.series);
  a.m_tracker = DropletTracker::fromState(std::move(state.tracker));
  a.m_dropMass = state.dropMass;
  a.m_touched = state.touched;
  a.m_contactTime = state.contactTime;
  a.m_reboundTime = state.reboundTime;
  a.m_reboundVelocity = state.reboundVelocity;
  return a;
}

const FrameOutcome& ImpactOutcomeAccumulator::addFrame(Real t, const SnapshotView& view) {
  if (!std::isfinite(t) || (!m_series.empty() && !(t > m_series.back().time))) {
    std::ostringstream msg;
    msg << "frame times must be finite and increasing; got " << t << " s";
    if (!m_series.empty()) msg << " after " << m_series.back().time << " s";
    throw ConfigError("/outcomes/time", msg.str());
  }
  const LiquidBodies bodies = findLiquidBodies(view, m_settings.linkLengthFactor * m_geometry.dx);
  FrameOutcome frame = analyseFrame(t, view, bodies, m_geometry, m_settings);
  const bool contactNow = frame.mainTouchesWall && frame.mainDropMass > 0.0;
  if (contactNow && !m_touched) {
    m_touched = true;
    m_contactTime = t;
  }
  frame.afterContact = m_touched;
  if (!m_touched) frame.droplets = DropletFrame{};
  m_tracker.addFrame(t, view, bodies, frame.droplets);
  frame.dropletsCounted = m_tracker.count();
  if (m_series.empty()) {
    for (const auto& b : bodies.bodies) m_dropMass += b.dropMass;
  }
  if (m_touched && !frame.mainTouchesWall && frame.mainMass > 0.0 && !m_reboundTime) {
    m_reboundTime = t;
    m_reboundVelocity = frame.mainVelocity[view.vertical()];
  }
  m_series.push_back(std::move(frame));
  return m_series.back();
}

ImpactSummary ImpactOutcomeAccumulator::summary() const {
  ImpactSummary s;
  s.frames = m_series.size();
  if (m_series.empty()) return s;
  const Real toStar = m_geometry.impactSpeed / m_geometry.d0;

  std::size_t betaAt = 0;
  for (std::size_t k = 0; k < m_series.size(); ++k) {
    const FrameOutcome& f = m_series[k];
    if (f.beta > s.betaMax) {
      s.betaMax = f.beta;
      betaAt = k;
    }
    if (f.crown && f.crown->height > s.crownHeightMax) {
      s.crownHeightMax = f.crown->height;
      s.crownHeightMaxTime = f.time;
    }
  }
  s.betaMaxTime = m_series[betaAt].time;
  s.betaMaxTimeStar = s.betaMaxTime * toStar;
  s.betaMaxReached = s.betaMax > 0.0 && betaAt + 1 < m_series.size();
  if (m_geometry.wetWall()) {  // no spread factor on a film (see evaluateFrame)
    s.betaMax = s.betaMaxTime = s.betaMaxTimeStar = std::numeric_limits<Real>::quiet_NaN();
    s.betaMaxReached = false;
  }
  s.crownHeightMaxTimeStar = s.crownHeightMaxTime * toStar;
  s.crownFormed = s.crownHeightMax > m_settings.crownHeightFraction * m_geometry.d0;
  if (!m_geometry.wetWall()) {  // no crown on a dry wall (see evaluateFrame)
    s.crownHeightMax = s.crownHeightMaxTime = s.crownHeightMaxTimeStar = std::numeric_limits<Real>::quiet_NaN();
    s.crownFormed = false;
  }

  s.touchedWall = m_touched;
  s.contactTime = m_contactTime;
  s.reboundTime = m_reboundTime;
  s.reboundVelocity = m_reboundVelocity;

  s.dropletsCounted = m_tracker.count();
  for (const auto& d : m_tracker.droplets()) {
    if (!s.firstDetachmentTime || d.detachmentTime < *s.firstDetachmentTime) s.firstDetachmentTime = d.detachmentTime;
  }
  const FrameOutcome& last = m_series.back();
  s.finalDroplets = last.droplets;
  s.finalStatistics = dropletStatistics(last.droplets.droplets);
  s.dropMass = m_dropMass;
  s.splashedMassFraction = m_dropMass > 0.0 ? last.droplets.splashedMass / m_dropMass : 0.0;
  const Real firstMass = m_series.front().energies.liquidMass;
  s.massError = firstMass > 0.0 ? last.energies.liquidMass / firstMass - 1.0 : 0.0;

  // Regime, in this order: any counted droplet is a splash (both walls); a dry-wall main body
  // that left the wall after contact is a rebound; a wet-wall crown above the threshold is a
  // crown; anything else is deposition.
  if (s.dropletsCounted > 0) {
    s.regime = Regime::Splash;
    s.splashKind = *s.firstDetachmentTime * toStar < m_settings.promptSplashTimeStar ? SplashKind::Prompt
                                                                                      : SplashKind::Crown;
  } else if (!m_geometry.wetWall() && s.reboundTime) {
    s.regime = Regime::Rebound;
  } else if (m_geometry.wetWall() && s.crownFormed) {
    s.regime = Regime::Crown;
  } else {
    s.regime = Regime::Deposition;
  }
  return s;
}

}  // namespace sph::diagnostics
