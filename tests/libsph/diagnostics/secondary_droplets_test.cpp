// Secondary droplets on clouds of separated lattice balls with known size and velocity, the
// N_min split into fragments, the origin split of splashed mass, the size moments, and the
// tracker counting each droplet once across frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sph/core/error.hpp"
#include "sph/diagnostics/liquid_bodies.hpp"
#include "sph/diagnostics/secondary_droplets.hpp"
#include "synthetic_clouds.hpp"

namespace sph::diagnostics {
namespace {

using testing::Cloud;
constexpr Real kDx = 1.0e-4;

ImpactGeometry geometry() {
  ImpactGeometry g;
  g.dx = kDx;
  g.d0 = 20 * kDx;
  g.impactSpeed = 1.0;
  return g;
}

struct Frame {
  LiquidBodies bodies;
  MainBody main;
  DropletFrame droplets;
};

Frame analyse(const Cloud& c, const OutcomeSettings& s = {}) {
  Frame f;
  const ImpactGeometry g = geometry();
  f.bodies = findLiquidBodies(c.view(), s.linkLengthFactor * kDx);
  f.main = *findMainBody(f.bodies, g, s);
  f.droplets = secondaryDroplets(c.view(), f.bodies, f.main, g, s);
  return f;
}

TEST(SecondaryDroplets3D, SeparatedBallsHaveTheirEquivalentDiameterVelocityAndEjectionAngle) {
  Cloud c(Dimension::Three, kDx);
  c.disc(Vec3::Zero(), 15 * kDx, 0.5 * kDx);  // the main body on the wall
  const std::vector<Real> radii{1.5 * kDx, 2.0 * kDx, 3.0 * kDx, 4.0 * kDx};
  const std::vector<Real> angles{0.1, 0.5, 1.0, -0.3};  // from the wall plane [rad]
  const std::vector<Real> azimuth{0.0, 1.0, 2.5, 4.0};  // direction of travel around the axis
  std::vector<std::size_t> counts;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const Real speed = 0.5 + 0.25 * static_cast<Real>(k);
    const Vec3 outward(std::cos(azimuth[k]), std::sin(azimuth[k]), 0.0);
    const Vec3 vel = speed * (std::cos(angles[k]) * outward + Vec3(0, 0, std::sin(angles[k])));
    const Vec3 centre = 25.0 * kDx * outward + Vec3(0, 0, 10 * kDx + 12.0 * kDx * static_cast<Real>(k));
    counts.push_back(c.blob(centre, radii[k], vel));
  }
  const Frame f = analyse(c);
  ASSERT_EQ(f.droplets.droplets.size(), radii.size());
  EXPECT_EQ(f.droplets.fragments, 0u);
  Real mass = 0.0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const SecondaryDroplet& d = f.droplets.droplets[k];
    const Real speed = 0.5 + 0.25 * static_cast<Real>(k);
    EXPECT_EQ(d.particles, counts[k]);
    // V = N dx³ exactly; d = (6V/π)^⅓; and a lattice ball's d is within dx of its 2R.
    EXPECT_NEAR(d.diameter, std::cbrt(6.0 * static_cast<Real>(counts[k]) * kDx * kDx * kDx / kPi), 1e-12 * kDx);
    EXPECT_NEAR(d.diameter, 2.0 * radii[k], kDx);
    EXPECT_NEAR(d.ejectionAngle, angles[k], 1e-12);
    EXPECT_NEAR(d.normalSpeed, speed * std::sin(angles[k]), 1e-12);
    EXPECT_NEAR(d.tangentialSpeed, speed * std::cos(angles[k]), 1e-12);
    EXPECT_NEAR(d.radialSpeed, speed * std::cos(angles[k]), 1e-12);  // moving straight outward
    mass += d.mass;
  }
  EXPECT_DOUBLE_EQ(f.droplets.splashedMass, mass);
  EXPECT_DOUBLE_EQ(f.droplets.splashedDropMass, mass);
  EXPECT_EQ(f.droplets.splashedFilmMass, 0.0);
}

TEST(SecondaryDroplets2D, DiameterIsThatOfTheDiscOfEqualArea) {
  Cloud c(Dimension::Two, kDx);
  c.disc(Vec3::Zero(), 30 * kDx, 0.5 * kDx);
  const std::size_t n = c.blob(Vec3(10 * kDx, 20 * kDx, 0), 4 * kDx, Vec3(-1.0, 1.0, 0.0));
  const Frame f = analyse(c);
  ASSERT_EQ(f.droplets.droplets.size(), 1u);
  const SecondaryDroplet& d = f.droplets.droplets[0];
  EXPECT_NEAR(d.diameter, std::sqrt(4.0 * static_cast<Real>(n) * kDx * kDx / kPi), 1e-12 * kDx);
  EXPECT_NEAR(d.diameter, 8.0 * kDx, kDx);
  EXPECT_NEAR(d.ejectionAngle, kPi / 4.0, 1e-12);
  EXPECT_NEAR(d.radialSpeed, -1.0, 1e-12);  // at x > x0 moving towards the axis
}

TEST(SecondaryDroplets, BodiesBelowNminAreUnresolvedFragmentsNotDroplets) {
  Cloud c(Dimension::Three, kDx);
  c.disc(Vec3::Zero(), 10 * kDx, 0.5 * kDx);
  Real fragmentMass = 0.0;
  for (int n = 1; n <= 9; ++n) {  // bodies of 1 … 9 particles in a row
    for (int k = 0; k < n; ++k) c.add(Vec3(k * kDx, 5.0 * kDx * n, 20 * kDx));
    if (n < 8) fragmentMass += n * c.particleMass();
  }
  const Frame f = analyse(c);
  EXPECT_EQ(f.droplets.droplets.size(), 2u);  // 8 and 9 particles
  EXPECT_EQ(f.droplets.fragments, 7u);
  EXPECT_NEAR(f.droplets.fragmentMass, fragmentMass, 1e-12 * fragmentMass);
  OutcomeSettings s;
  s.minDropletParticles = 1;
  EXPECT_EQ(analyse(c, s).droplets.droplets.size(), 9u);
}

// Liquid resting on the wall apart from the main body has not splashed: a puddle on the wall
// beside a larger film (a crater whose film has parted), a rim left by a torn lamella, and a
// small piece on the wall are deposited; the same shapes lifted off the wall are droplets.
TEST(SecondaryDroplets, BodiesOnTheWallApartFromTheMainBodyAreDepositedNotSplashed) {
  for (const Dimension dim : {Dimension::Three, Dimension::Two}) {
    Cloud c(dim, kDx);
    c.disc(Vec3::Zero(), 16 * kDx, 0.5 * kDx);  // the main body, on the wall, the heaviest
    const Vec3 side = dim == Dimension::Three ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
    const int up = dim == Dimension::Three ? 2 : 1;
    const auto at = [&](Real along, Real height) {
      Vec3 p = along * kDx * side;
      p[up] = height * kDx;
      return p;
    };
    // On the wall: lowest particle at 0.5 Δx and at 1.5 Δx (the touch rule's edge).
    const std::size_t puddle = c.blob(at(25, 3.5), 3 * kDx);
    const std::size_t rim = c.blob(at(-25, 3.5), 2 * kDx);
    // Lifted: lowest particle at 2.5 Δx.
    const std::size_t droplet = c.blob(at(40, 4.5), 2 * kDx);
    const std::size_t fragment = c.blob(at(-40, 1.5), 0.5 * kDx);  // 1 particle, 1.5 Δx up: on the wall
    const Frame f = analyse(c);
    ASSERT_EQ(f.droplets.droplets.size(), 1u) << (dim == Dimension::Three ? "3-D" : "2-D");
    EXPECT_EQ(f.droplets.droplets[0].particles, droplet);
    EXPECT_EQ(f.droplets.fragments, 0u);
    EXPECT_EQ(f.droplets.deposited, 3u);
    const Real mp = c.particleMass();
    EXPECT_NEAR(f.droplets.depositedMass, static_cast<Real>(puddle + rim + fragment) * mp, 1e-12 * mp)
        << (dim == Dimension::Three ? "3-D" : "2-D");
    EXPECT_NEAR(f.droplets.splashedMass, static_cast<Real>(droplet) * mp, 1e-12 * mp);
  }
}

TEST(SecondaryDroplets, SplashedMassSplitsIntoDropAndFilmOrigin) {
  Cloud c(Dimension::Three, kDx);
  c.film(15 * kDx, 2 * kDx);
  // A droplet of 3 drop-origin and 9 film-origin particles, and an all-film one.
  for (int k = 0; k < 12; ++k) {
    c.add(Vec3(k * kDx, 0, 20 * kDx), Vec3::Zero(), k < 3 ? LiquidOrigin::Drop : LiquidOrigin::Film);
  }
  for (int k = 0; k < 10; ++k) c.add(Vec3(k * kDx, 10 * kDx, 20 * kDx), Vec3::Zero(), LiquidOrigin::Film);
  const Frame f = analyse(c);
  ASSERT_EQ(f.droplets.droplets.size(), 2u);
  const Real mp = c.particleMass();
  EXPECT_NEAR(f.droplets.droplets[0].dropMass, 3 * mp, 1e-12 * mp);
  EXPECT_NEAR(f.droplets.droplets[0].filmMass, 9 * mp, 1e-12 * mp);
  EXPECT_NEAR(f.droplets.splashedDropMass, 3 * mp, 1e-12 * mp);
  EXPECT_NEAR(f.droplets.splashedFilmMass, 19 * mp, 1e-12 * mp);
  EXPECT_NEAR(f.droplets.splashedMass, 22 * mp, 1e-12 * mp);
}

TEST(DropletStatistics, GivesTheNumberMeanSauterMeanAndMaximum) {
  std::vector<SecondaryDroplet> d(3);
  d[0].diameter = 1.0;
  d[1].diameter = 2.0;
  d[2].diameter = 3.0;
  d[0].normalSpeed = 1.0;
  d[1].normalSpeed = 2.0;
  d[2].normalSpeed = -0.5;
  d[2].tangentialSpeed = 3.0;
  const DropletStatistics s = dropletStatistics(d);
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.d10, 2.0);
  EXPECT_DOUBLE_EQ(s.d32, 36.0 / 14.0);
  EXPECT_DOUBLE_EQ(s.dMax, 3.0);
  EXPECT_DOUBLE_EQ(s.meanNormalSpeed, 2.5 / 3.0);
  EXPECT_DOUBLE_EQ(s.meanTangentialSpeed, 1.0);
  EXPECT_EQ(dropletStatistics({}).count, 0u);
}

// Frames for the tracker. Ids: main body 0 … (disc), then droplet particles by fixed ids so
// a droplet is "the same particles" whatever order the frame lists them in.
class TrackerFrames {
 public:
  TrackerFrames() : m_cloud(Dimension::Three, kDx) { m_cloud.disc(Vec3::Zero(), 10 * kDx, 0.5 * kDx); m_base = m_cloud.x.size(); }

  /// A row of particles with ids [firstId, firstId + n) starting at `start`; rows touching
  /// (end to end) form one body.
  void row(std::int64_t firstId, int n, const Vec3& start) {
    for (int k = 0; k < n; ++k) {
      m_cloud.add(start + Vec3(k * kDx, 0, 0));
      m_cloud.id.back() = firstId + k;
    }
  }
  /// The frame, with the particle order shuffled.
  Cloud take(unsigned seed) {
    Cloud c = m_cloud;
    std::vector<std::size_t> order(c.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    Cloud s = c;
    for (std::size_t k = 0; k < order.size(); ++k) {
      s.x[k] = c.x[order[k]];
      s.id[k] = c.id[order[k]];
    }
    m_cloud.x.resize(m_base);
    m_cloud.v.resize(m_base);
    m_cloud.m.resize(m_base);
    m_cloud.rho.resize(m_base);
    m_cloud.kind.resize(m_base);
    m_cloud.id.resize(m_base);
    m_cloud.origin.resize(m_base);
    return s;
  }

 private:
  Cloud m_cloud;
  std::size_t m_base = 0;
};

std::vector<std::size_t> feed(DropletTracker& tracker, Real t, const Cloud& c) {
  const Frame f = analyse(c);
  return tracker.addFrame(t, c.view(), f.bodies, f.droplets);
}

TEST(DropletTracker, CountsEachDropletOnceThroughSplitsMergesAndReturnsToTheMainBody) {
  DropletTracker tracker;
  TrackerFrames frames;
  const Vec3 pA(0, 0, 30 * kDx), pB(0, 20 * kDx, 30 * kDx);
  // t1: only the main body.
  EXPECT_TRUE(feed(tracker, 1.0, frames.take(1)).empty());
  // t2: droplet A (ids 1000–1019) detaches.
  frames.row(1000, 20, pA);
  EXPECT_EQ(feed(tracker, 2.0, frames.take(2)), std::vector<std::size_t>{0});
  // t3: A splits in two (1000–1009, 1010–1019), and B (2000–2011) detaches.
  frames.row(1000, 10, pA);
  frames.row(1010, 10, pA + Vec3(15 * kDx, 0, 0));
  frames.row(2000, 12, pB);
  EXPECT_EQ(feed(tracker, 3.0, frames.take(3)), std::vector<std::size_t>{1});
  // t4: A's first half is back in the main body; its second half merges with B.
  frames.row(1010, 10, pB);
  frames.row(2000, 12, pB + Vec3(10 * kDx, 0, 0));
  EXPECT_TRUE(feed(tracker, 4.0, frames.take(4)).empty());
  // t5: A's first half leaves the main body again, with 4 particles never detached before
  // (10 of 14 counted before: a continuation of A, not a new droplet).
  frames.row(1000, 10, pA);
  frames.row(5000, 4, pA + Vec3(10 * kDx, 0, 0));
  EXPECT_TRUE(feed(tracker, 5.0, frames.take(5)).empty());
  // t6: a droplet of mostly new particles (8 new, 4 of A's): a new droplet.
  frames.row(1000, 4, pA);
  frames.row(6000, 8, pA + Vec3(4 * kDx, 0, 0));
  EXPECT_EQ(feed(tracker, 6.0, frames.take(6)), std::vector<std::size_t>{2});

  ASSERT_EQ(tracker.count(), 3u);
  EXPECT_EQ(tracker.frames(), 6u);
  EXPECT_DOUBLE_EQ(tracker.droplets()[0].detachmentTime, 2.0);
  EXPECT_EQ(tracker.droplets()[0].atDetachment.particles, 20u);
  EXPECT_DOUBLE_EQ(tracker.droplets()[0].lastSeenTime, 5.0);
  EXPECT_EQ(tracker.droplets()[0].lastSeen.particles, 14u);
  EXPECT_DOUBLE_EQ(tracker.droplets()[1].detachmentTime, 3.0);
  EXPECT_EQ(tracker.droplets()[1].atDetachment.particles, 12u);
  EXPECT_DOUBLE_EQ(tracker.droplets()[1].lastSeenTime, 4.0);  // merged 12 of B + 10 of A: B's
  EXPECT_DOUBLE_EQ(tracker.droplets()[2].detachmentTime, 6.0);
}

TEST(DropletTracker, RejectsFramesOutOfOrderAndABadOverlapFraction) {
  DropletTracker tracker;
  TrackerFrames frames;
  feed(tracker, 1.0, frames.take(1));
  EXPECT_THROW(feed(tracker, 1.0, frames.take(2)), ConfigError);
  EXPECT_THROW(DropletTracker(0.0), ConfigError);
  EXPECT_THROW(DropletTracker(1.5), ConfigError);
}

}  // namespace
}  // namespace sph::diagnostics
