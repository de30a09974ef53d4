#include "sph/diagnostics/secondary_droplets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "sph/core/error.hpp"

namespace sph::diagnostics {

DropletFrame secondaryDroplets(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                               const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  DropletFrame frame;
  const int vert = view.vertical();
  for (std::size_t b = 0; b < bodies.count(); ++b) {
    if (b == main.index) continue;
    const LiquidBody& body = bodies.bodies[b];
    // Liquid resting on the wall has not splashed (outcomes.md: a secondary droplet is a
    // detached body). On the coarse impacts the diagnostic otherwise counted the rims of torn
    // 2-D lamellae and, on a 3-D wet wall, the drop's own puddle in a crater whose film had
    // parted (d = 1.57 mm of D0 = 2 mm, 46 % of the drop, at rest) as splash.
    if (touchesWall(body, geometry, settings)) {
      ++frame.deposited;
      frame.depositedMass += body.mass;
      continue;
    }
    if (body.particles < settings.minDropletParticles) {
      ++frame.fragments;
      frame.fragmentMass += body.mass;
      continue;
    }
    SecondaryDroplet d;
    d.body = b;
    d.particles = body.particles;
    d.mass = body.mass;
    d.dropMass = body.dropMass;
    d.filmMass = body.filmMass;
    d.volume = body.volume;
    d.diameter = equivalentDiameter(body.volume, view.dimension);
    d.centroid = body.centroid;
    d.velocity = body.velocity;
    d.normalSpeed = body.velocity[vert];
    Vec3 tangential = body.velocity;
    tangential[vert] = 0.0;
    d.tangentialSpeed = tangential.norm();
    Vec3 outward = view.separation(body.centroid, geometry.axis);
    outward[vert] = 0.0;
    if (view.dims() == 2) outward.z() = 0.0;
    const Real rc = outward.norm();
    d.radialSpeed = rc > 0.0 ? tangential.dot(outward) / rc : 0.0;
    d.ejectionAngle = std::atan2(d.normalSpeed, d.tangentialSpeed);
    frame.splashedMass += d.mass;
    frame.splashedDropMass += d.dropMass;
    frame.splashedFilmMass += d.filmMass;
    frame.droplets.push_back(d);
  }
  return frame;
}

DropletStatistics dropletStatistics(const std::vector<SecondaryDroplet>& droplets) {
  DropletStatistics s;
  s.count = droplets.size();
  if (droplets.empty()) return s;
  Real sum1 = 0.0, sum2 = 0.0, sum3 = 0.0, sumVn = 0.0, sumVt = 0.0;
  for (const auto& d : droplets) {
    sum1 += d.diameter;
    sum2 += d.diameter * d.diameter;
    sum3 += d.diameter * d.diameter * d.diameter;
    sumVn += d.normalSpeed;
    sumVt += d.tangentialSpeed;
    s.dMax = std::max(s.dMax, d.diameter);
  }
  const auto n = static_cast<Real>(droplets.size());
  s.d10 = sum1 / n;
  s.d32 = sum2 > 0.0 ? sum3 / sum2 : 0.0;
  s.meanNormalSpeed = sumVn / n;
  s.meanTangentialSpeed = sumVt / n;
  return s;
}

DropletTracker::DropletTracker(Real overlapFraction) : m_overlapFraction(overlapFraction) {
  if (!(overlapFraction > 0.0 && overlapFraction <= 1.0)) {
    std::ostringstream s;
    s << "must be in (0, 1], got " << overlapFraction;
    throw ConfigError("/outcomes/tracker_overlap_fraction", s.str());
  }
}

DropletTracker::State DropletTracker::state() const {
  State s{m_overlapFraction, m_droplets, {m_owner.begin(), m_owner.end()}, m_frames, m_lastTime};
  std::sort(s.owner.begin(), s.owner.end());  // a stable order: the map's is not
  return s;
}

DropletTracker DropletTracker::fromState(State state) {
  DropletTracker t(state.overlapFraction);
  for (const auto& [id, serial] : state.owner) {
    if (serial >= state.droplets.size()) {
      std::ostringstream s;
      s << "particle " << id << " is owned by droplet " << serial << " of " << state.droplets.size();
      throw ConfigError("/outcomes/tracker/owner", s.str());
    }
  }
  t.m_droplets = std::move(state.droplets);
  t.m_owner.insert(state.owner.begin(), state.owner.end());
  t.m_frames = state.frames;
  t.m_lastTime = state.lastTime;
  return t;
}

std::vector<std::size_t> DropletTracker::addFrame(Real t, const SnapshotView& view, const LiquidBodies& bodies,
                                                  const DropletFrame& frame) {
  if (!std::isfinite(t) || (m_frames > 0 && !(t > m_lastTime))) {
    std::ostringstream s;
    s << "frame times must be finite and increasing; got " << t << " s after " << m_lastTime << " s";
    throw ConfigError("/outcomes/time", s.str());
  }
  std::vector<std::size_t> created;
  std::map<std::size_t, std::size_t> bestOverlapThisFrame;  // serial -> overlap of its lastSeen
  std::vector<std::int64_t> unowned;
  for (const auto& d : frame.droplets) {
    std::map<std::size_t, std::size_t> overlap;  // serial -> particles owned by it
    std::size_t owned = 0;
    unowned.clear();
    for (const auto i : bodies.membersOf(d.body)) {
      const std::int64_t pid = view.idOf(i);
      const auto it = m_owner.find(pid);
      if (it == m_owner.end()) {
        unowned.push_back(pid);
      } else {
        ++overlap[it->second];
        ++owned;
      }
    }
    std::size_t serial = 0;
    if (static_cast<Real>(owned) >= m_overlapFraction * static_cast<Real>(d.particles) && owned > 0) {
      // Continues the counted droplet owning most of it (lowest serial on ties: std::map order).
      std::size_t best = 0;
      for (const auto& [s, count] : overlap) {
        if (count > best) {
          best = count;
          serial = s;
        }
      }
      auto& record = bestOverlapThisFrame[serial];
      if (best > record) {
        record = best;
        m_droplets[serial].lastSeen = d;
        m_droplets[serial].lastSeenTime = t;
      }
    } else {
      serial = m_droplets.size();
      TrackedDroplet tracked;
      tracked.serial = serial;
      tracked.detachmentTime = t;
      tracked.atDetachment = d;
      tracked.lastSeenTime = t;
      tracked.lastSeen = d;
      m_droplets.push_back(tracked);
      bestOverlapThisFrame[serial] = d.particles;
      created.push_back(serial);
    }
    for (const auto pid : unowned) m_owner.emplace(pid, serial);
  }
  ++m_frames;
  m_lastTime = t;
  return created;
}

}  // namespace sph::diagnostics
