// Contact diameter, apex height and crown geometry on clouds with a known answer: lattice
// discs and strips on the wall, a column on the axis, cylindrical and conical shells on a film.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph/diagnostics/liquid_bodies.hpp"
#include "sph/diagnostics/spread_and_crown.hpp"
#include "synthetic_clouds.hpp"

namespace sph::diagnostics {
namespace {

using testing::Cloud;
constexpr Real kDx = 1.0e-4;

struct Analysed {
  LiquidBodies bodies;
  MainBody main;
};

Analysed analyse(const Cloud& c, const OutcomeSettings& s = {}) {
  Analysed a;
  a.bodies = findLiquidBodies(c.view(), s.linkLengthFactor * c.dx);
  a.main = *findMainBody(a.bodies, 0.0, s.wallContactFactor * c.dx);
  return a;
}

ImpactGeometry geometry(Real d0, Real hf = 0.0, const Vec3& axis = Vec3::Zero()) {
  ImpactGeometry g;
  g.dx = kDx;
  g.d0 = d0;
  g.impactSpeed = 1.0;
  g.filmThickness = hf;
  g.axis = axis;
  return g;
}

// The 3-D contact diameter is the wetted front of the coverage rule (spread_and_crown.hpp).
// On a lattice disc of radius R it sits within half a cell of R: the last fully covered
// annulus ends at ⌊R⌋ and the interpolation places the front inside the next one. The
// bound asserted is ± Δx on D_c (± Δx/2 on the radius).
TEST(ContactDiameter3D, IsTheDiscDiameterWithinOneSpacing) {
  for (const Real radiusInDx : {4.0, 8.0, 12.0, 12.5, 20.0, 31.7}) {
    Cloud c(Dimension::Three, kDx);
    const Real R = radiusInDx * kDx;
    const Vec3 axis(3.0e-3, -2.0e-3, 0.0);
    c.disc(axis, R, 0.5 * kDx);
    c.disc(axis, R, 1.5 * kDx);
    c.disc(axis, 1.5 * R, 2.5 * kDx);  // wider, but above the contact layer (z > 1.5 dx)
    const Analysed a = analyse(c);
    const ImpactGeometry g = geometry(2.0 * R, 0.0, axis);
    const Real dc = contactDiameter(c.view(), a.bodies, a.main, g, OutcomeSettings{});
    std::printf("R = %.1f dx: D_c - 2R = %+.3f dx\n", radiusInDx, (dc - 2.0 * R) / kDx);
    EXPECT_NEAR(dc, 2.0 * R, kDx) << "R = " << radiusInDx << " dx";
  }
}

// What fooled the 99th percentile on a coarse 3-D impact: a radial chain of particles along
// a lattice axis (a "spoke", linked to the lamella, so part of the main body) holds a few
// per cent of the contact layer far out. It covers about one cell of the ~2π r/Δx of each
// annulus it crosses, so the front moves by a few hundredths of Δx (asserted: 0.05 Δx);
// so does a stray particle linked to the rim; a detached one does not count at all.
TEST(ContactDiameter3D, ASpokeOrAStrayParticleDoesNotMoveTheFront) {
  const Real R = 12.0 * kDx;
  Cloud bare(Dimension::Three, kDx);
  bare.disc(Vec3::Zero(), R, 0.5 * kDx);
  const Analysed ab = analyse(bare);
  const ImpactGeometry g = geometry(2.0 * R);
  const Real front = contactDiameter(bare.view(), ab.bodies, ab.main, g, OutcomeSettings{});

  Cloud c = bare;
  for (int k = 13; k <= 40; ++k) c.add(Vec3(k * kDx, 0.0, 0.5 * kDx));     // spoke, 28 particles
  for (int k = 9; k <= 30; ++k) c.add(Vec3(k * kDx, k * kDx, 0.5 * kDx));   // diagonal chain: 1.41 dx links
  c.add(Vec3(0.0, -R - 1.2 * kDx, 0.5 * kDx));                             // stray, linked to the rim
  c.add(Vec3(3.0 * R, -3.0 * R, 0.5 * kDx));                               // detached: not the main body
  const Analysed a = analyse(c);
  ASSERT_EQ(a.bodies.count(), 2u);
  EXPECT_NEAR(contactDiameter(c.view(), a.bodies, a.main, g, OutcomeSettings{}), front, 0.05 * kDx);
  EXPECT_NEAR(front, 2.0 * R, kDx);
}

// A lamella with holes (every third lattice point missing: two thirds covered) and a rim
// around a dry centre (a ring, R/2 ≤ r ≤ R) keep the front of the full disc: coverage
// above ½ in every annulus out to the edge.
TEST(ContactDiameter3D, AHoleyLamellaOrADryCentreKeepsTheFront) {
  const Real R = 15.0 * kDx;
  const ImpactGeometry g = geometry(2.0 * R);
  Cloud holey(Dimension::Three, kDx), ring(Dimension::Three, kDx);
  for (int i = -15; i <= 15; ++i) {
    for (int j = -15; j <= 15; ++j) {
      const Real r = std::hypot(i, j) * kDx;
      if (r > R * (1.0 + 1e-12)) continue;
      if ((i + 2 * j + 90) % 3 != 0) holey.add(Vec3(i * kDx, j * kDx, 0.5 * kDx));
      if (r >= 0.5 * R) ring.add(Vec3(i * kDx, j * kDx, 0.5 * kDx));
    }
  }
  for (const Cloud* c : {&holey, &ring}) {
    const Analysed a = analyse(*c);
    ASSERT_EQ(a.bodies.count(), 1u);
    EXPECT_NEAR(contactDiameter(c->view(), a.bodies, a.main, g, OutcomeSettings{}), 2.0 * R, kDx);
  }
}

// A checkerboard sheet (lattice points with i + j even, linked diagonally at 1.41 Δx) covers
// half of every annulus: wetted out to its edge at the default threshold ½, and with no
// front beyond the footprint of the particle on the axis at a threshold of 0.6.
TEST(ContactDiameter3D, TheThresholdDecidesWhetherAHalfCoveredSheetIsWetted) {
  Cloud c(Dimension::Three, kDx);
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      if ((i + j) % 2 == 0 && std::hypot(i, j) <= 20.0) c.add(Vec3(i * kDx, j * kDx, 0.5 * kDx));
    }
  }
  const Analysed a = analyse(c);
  ASSERT_EQ(a.bodies.count(), 1u);
  OutcomeSettings s;
  s.contactCoverage = 0.6;  // the checkerboard covers ½ of each annulus (± lattice)
  const Real dc = contactDiameter(c.view(), a.bodies, a.main, geometry(40 * kDx), s);
  EXPECT_LE(dc, kDx);
  // At the default ½ the checkerboard counts as wetted out to its edge.
  s.contactCoverage = 0.5;
  EXPECT_GT(contactDiameter(c.view(), a.bodies, a.main, geometry(40 * kDx), s), 30 * kDx);
}

TEST(ContactDiameter2D, IsTheWettedLengthOfAStripAboutTheAxis) {
  Cloud c(Dimension::Two, kDx);
  const Real R = 25.0 * kDx;
  const Vec3 axis(1.0e-3, 0.0, 0.0);
  c.disc(axis, R, 0.5 * kDx);  // in 2-D a strip x0 ± R at y = dx/2
  c.disc(axis, 0.5 * R, 1.5 * kDx);
  const Analysed a = analyse(c);
  OutcomeSettings maxRule;
  maxRule.contactQuantile = 1.0;
  const ImpactGeometry g = geometry(R, 0.0, axis);
  EXPECT_NEAR(contactDiameter(c.view(), a.bodies, a.main, g, maxRule), 2.0 * R, 1e-9 * kDx);
  // 99th percentile of the 51 + 26 values: within one lattice spacing of 2R.
  const Real dc = contactDiameter(c.view(), a.bodies, a.main, g, OutcomeSettings{});
  EXPECT_NEAR(dc, 2.0 * R, kDx);
}

TEST(SessileCap3D, HasTheFootprintOfTheContactLayerAndItsTopAsApex) {
  // Lattice points (i dx, j dx, dx/2 + k dx) inside a sphere of radius Rs centred c above the
  // wall (an obtuse cap). The contact layer's widest slice is its top layer, h = 1.5 dx, of
  // radius √(Rs² − (1.5 dx − c)²); the apex is the highest lattice point below c + Rs.
  const Real Rs = 10 * kDx, c0 = 4 * kDx;
  Cloud c(Dimension::Three, kDx);
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) {
      for (int k = 0; k <= 14; ++k) {
        const Vec3 p(i * kDx, j * kDx, 0.5 * kDx + k * kDx);
        if ((p - Vec3(0, 0, c0)).norm() <= Rs) c.add(p);
      }
    }
  }
  const Analysed a = analyse(c);
  ASSERT_EQ(a.bodies.count(), 1u);
  const Real slice = std::sqrt(Rs * Rs - (1.5 * kDx - c0) * (1.5 * kDx - c0));
  const Real dc = contactDiameter(c.view(), a.bodies, a.main, geometry(2 * Rs), OutcomeSettings{});
  EXPECT_NEAR(dc, 2.0 * slice, kDx);  // the front of the widest slice, as for a disc
  const auto apex = apexHeight(c.view(), a.bodies, a.main, geometry(2 * Rs), OutcomeSettings{});
  ASSERT_TRUE(apex);
  EXPECT_NEAR(*apex, 13.5 * kDx, 1e-12);
}

TEST(ContactDiameter, IsZeroWhenTheMainBodyIsOffTheWall) {
  Cloud c(Dimension::Three, kDx);
  c.blob(Vec3(0, 0, 10 * kDx), 4 * kDx);
  const LiquidBodies b = findLiquidBodies(c.view(), 1.5 * kDx);
  const MainBody main = *findMainBody(b, 0.0, 1.5 * kDx);
  EXPECT_FALSE(main.touchesWall);
  EXPECT_EQ(contactDiameter(c.view(), b, main, geometry(8 * kDx), OutcomeSettings{}), 0.0);
}

TEST(ApexHeight, IsTheTopOfTheMainBodyOnTheAxisAndEmptyWhenTheAxisIsDry) {
  for (const Dimension dim : {Dimension::Two, Dimension::Three}) {
    Cloud c(dim, kDx);
    const Real H = 9.5 * kDx;
    c.disc(Vec3::Zero(), 15 * kDx, 0.5 * kDx);
    for (int k = 1; 0.5 * kDx + k * kDx <= H + 1e-12; ++k) c.add(c.at(Vec3::Zero(), 0.5 * kDx + k * kDx));
    c.add(c.at(Vec3(5 * kDx, 0, 0), 0.5 * kDx + 30 * kDx));  // higher but off the axis, and detached
    const Analysed a = analyse(c);
    const auto apex = apexHeight(c.view(), a.bodies, a.main, geometry(20 * kDx), OutcomeSettings{});
    ASSERT_TRUE(apex);
    EXPECT_NEAR(*apex, H, 1e-12);

    Cloud ring(dim, kDx);  // a body with a dry axis
    ring.shell(6 * kDx, 0.0, 0.5 * kDx, 5.5 * kDx);
    const Analysed b = analyse(ring);
    EXPECT_FALSE(apexHeight(ring.view(), b.bodies, b.main, geometry(20 * kDx), OutcomeSettings{}));
  }
}

// A film of thickness hf, a crown wall from z = hf + dx/2 to hf + Hc, and a column on the
// axis (the sinking drop, r < D0/2) taller than the crown.
Cloud crownCloud(Dimension dim, Real R, Real slope, Real hf, Real Hc) {
  Cloud c(dim, kDx);
  c.film(40 * kDx, hf);
  c.shell(R, slope, hf + 0.5 * kDx, hf + Hc);
  for (int k = 0; hf + 0.5 * kDx + k * kDx <= hf + 2.0 * Hc; ++k) c.add(c.at(Vec3::Zero(), hf + 0.5 * kDx + k * kDx));
  return c;
}

TEST(Crown, OfACylindricalShellHasItsHeightAndBothDiametersExactly) {
  for (const Dimension dim : {Dimension::Two, Dimension::Three}) {
    const Real R = 20 * kDx, hf = 4 * kDx, Hc = 10.5 * kDx;
    const Cloud c = crownCloud(dim, R, 0.0, hf, Hc);
    const Analysed a = analyse(c);
    ASSERT_EQ(a.bodies.count(), 1u) << "film, shell and column are one body";
    const auto crown = crownGeometry(c.view(), a.bodies, a.main, geometry(20 * kDx, hf), OutcomeSettings{});
    ASSERT_TRUE(crown);
    EXPECT_NEAR(crown->height, Hc, 1e-12) << "dim " << toInt(dim);
    EXPECT_NEAR(crown->topDiameter, 2.0 * R, 1e-9 * kDx);
    ASSERT_TRUE(crown->baseDiameter);
    EXPECT_NEAR(*crown->baseDiameter, 2.0 * R, 1e-9 * kDx);
  }
}

TEST(Crown, OfAConicalShellHasTheTopAndBaseDiametersOfItsDefinition) {
  for (const Dimension dim : {Dimension::Two, Dimension::Three}) {
    const Real Rb = 15 * kDx, slope = 0.5, hf = 3 * kDx, Hc = 12.5 * kDx;
    const Cloud c = crownCloud(dim, Rb, slope, hf, Hc);
    const Analysed a = analyse(c);
    ASSERT_EQ(a.bodies.count(), 1u);
    const auto crown = crownGeometry(c.view(), a.bodies, a.main, geometry(20 * kDx, hf), OutcomeSettings{});
    ASSERT_TRUE(crown);
    // Layers at hf + dx/2 + k dx, r = Rb + k dx slope. Top layer: hf + 12.5 dx (k = 12).
    EXPECT_NEAR(crown->height, Hc, 1e-12);
    // Top band z ≥ top − dx: layers k = 11 and 12 (equal weight per layer in 2-D; in 3-D each
    // ring has round(2πr/dx) points).
    auto rOf = [&](int k) { return Rb + k * kDx * slope; };
    auto ptsOf = [&](int k) {
      return dim == Dimension::Two ? 2.0 : static_cast<Real>(std::lround(2.0 * kPi * rOf(k) / kDx));
    };
    const Real meanTop = (ptsOf(11) * rOf(11) + ptsOf(12) * rOf(12)) / (ptsOf(11) + ptsOf(12));
    EXPECT_NEAR(crown->topDiameter, 2.0 * meanTop, 1e-9 * kDx);
    // Base band hf < z < hf + 2 dx: layers k = 0, 1; outermost r is layer 1's.
    ASSERT_TRUE(crown->baseDiameter);
    EXPECT_NEAR(*crown->baseDiameter, 2.0 * rOf(1), 1e-9 * kDx);
  }
}

TEST(Crown, IsAbsentOnAnUndisturbedFilmAndWhenOnlyTheDropRisesAboveIt) {
  Cloud c(Dimension::Three, kDx);
  const Real hf = 4 * kDx;
  c.film(20 * kDx, hf);
  Analysed a = analyse(c);
  EXPECT_FALSE(crownGeometry(c.view(), a.bodies, a.main, geometry(16 * kDx, hf), OutcomeSettings{}));
  c.blob(Vec3(0, 0, hf + 5 * kDx), 5 * kDx);  // the sinking drop, r ≤ 5 dx < D0/2 = 8 dx
  a = analyse(c);
  ASSERT_EQ(a.bodies.count(), 1u);
  EXPECT_FALSE(crownGeometry(c.view(), a.bodies, a.main, geometry(16 * kDx, hf), OutcomeSettings{}));
}

// A crown (cylindrical shell of radius 20 dx on a film h_f = 4 dx) whose film moves radially
// at u(r): a lamella speeding up to its edge r_e, then a foot slowing down to rest at the base
// R = 20 dx, at rest beyond it (a tent, u = U r / r_e inside r_e and U (R − r) / (R − r_e)
// outside).
Cloud lamellaCloud(Dimension dim, Real edge, Real R = 20 * kDx, Real hf = 4 * kDx) {
  Cloud c = crownCloud(dim, R, 0.0, hf, 10.5 * kDx);
  const int up = dim == Dimension::Three ? 2 : 1;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (c.x[i][up] > hf) continue;  // the shell and the column on the axis stay at rest
    Vec3 d = c.x[i];
    d[up] = 0.0;
    const Real r = d.norm();
    if (!(r > 0.0) || r >= R) continue;
    const Real u = r < edge ? r / edge : (R - r) / (R - edge);
    c.v[i] = u * d / r;
  }
  return c;
}

TEST(Crown, TheLamellasEdgeIsWhereItsRadialVelocityPeaksInsideTheBase) {
  // Annuli of 2 dx from 0.2 R = 4 dx: [4, 6) dx, [6, 8) dx, …; an edge at an annulus' centre is
  // read exactly, one elsewhere within 1.5 dx: half an annulus from the binning, and up to a
  // further half spacing where the lattice samples the tent coarsely (2-D: two points per
  // annulus, so at 9.6 dx the annulus [10, 12) dx has the higher mean).
  for (const Dimension dim : {Dimension::Two, Dimension::Three}) {
    const Real hf = 4 * kDx;
    for (const Real edge : {11.0 * kDx, 15.0 * kDx, 12.4 * kDx, 9.6 * kDx}) {
      const Cloud c = lamellaCloud(dim, edge);
      const Analysed a = analyse(c);
      const auto crown = crownGeometry(c.view(), a.bodies, a.main, geometry(20 * kDx, hf), OutcomeSettings{});
      ASSERT_TRUE(crown && crown->baseDiameter);
      EXPECT_NEAR(*crown->baseDiameter, 40 * kDx, 1e-9 * kDx);
      ASSERT_TRUE(crown->lamellaEdgeDiameter) << "dim " << toInt(dim) << ", edge " << edge / kDx << " dx";
      const Real onCentre = std::fmod(edge / kDx - 4.0, 2.0) == 1.0 ? 1e-9 : 1.5;
      EXPECT_NEAR(0.5 * *crown->lamellaEdgeDiameter, edge, onCentre * kDx)
          << "dim " << toInt(dim) << ", edge " << edge / kDx << " dx";
    }
    // Wider annuli, starting further out: [6, 10), [10, 14), [14, 18) dx; the edge at 16 dx is
    // in the third, at its centre.
    OutcomeSettings wide;
    wide.lamellaBinFactor = 4.0;
    wide.lamellaSearchFrom = 0.3;
    const Cloud c = lamellaCloud(dim, 16 * kDx);
    const Analysed a = analyse(c, wide);
    const auto crown = crownGeometry(c.view(), a.bodies, a.main, geometry(20 * kDx, hf), wide);
    ASSERT_TRUE(crown && crown->lamellaEdgeDiameter);
    EXPECT_NEAR(*crown->lamellaEdgeDiameter, 32 * kDx, 1e-9 * kDx);
  }
}

TEST(Crown, HasNoLamellaEdgeWithoutAWholeLamellaThatSpeedsUpOrOnADryWall) {
  const Real hf = 4 * kDx;
  for (const Dimension dim : {Dimension::Two, Dimension::Three}) {
    // A film at rest: every annulus has the same mean velocity, so the peak is the first one.
    const Cloud rest = crownCloud(dim, 20 * kDx, 0.0, hf, 10.5 * kDx);
    Analysed a = analyse(rest);
    auto crown = crownGeometry(rest.view(), a.bodies, a.main, geometry(20 * kDx, hf), OutcomeSettings{});
    ASSERT_TRUE(crown && crown->baseDiameter);
    EXPECT_FALSE(crown->lamellaEdgeDiameter) << "dim " << toInt(dim);
    // The fastest annulus next to an empty one: no lamella inside it to have sped up. The
    // film is cut away from 4 to 8.5 dx (the first two annuli, and clear of the lattice points
    // on their edge at 8 dx), so its inner disc and the column on the axis are a body of their
    // own, and the main body (the film beyond and the crown) has nothing in those annuli; the
    // peak, at 9 dx, is in the third.
    const Cloud tent = lamellaCloud(dim, 9 * kDx);
    Cloud cut(dim, kDx);
    for (std::size_t i = 0; i < tent.x.size(); ++i) {
      Vec3 d = tent.x[i];
      d[dim == Dimension::Three ? 2 : 1] = 0.0;
      if (d.norm() < 4 * kDx || d.norm() >= 8.5 * kDx) cut.add(tent.x[i], tent.v[i]);
    }
    a = analyse(cut);
    crown = crownGeometry(cut.view(), a.bodies, a.main, geometry(20 * kDx, hf), OutcomeSettings{});
    ASSERT_TRUE(crown && crown->baseDiameter);
    EXPECT_NEAR(*crown->baseDiameter, 40 * kDx, 1e-9 * kDx);
    EXPECT_FALSE(crown->lamellaEdgeDiameter) << "dim " << toInt(dim);
    // A lamella thinned to its two lowest layers inside 12 dx (the film is 4): whole with the
    // default of one layer, broken when every annulus must hold three (lamellaLayerFactor).
    const Cloud full = lamellaCloud(dim, 15 * kDx);
    Cloud thin(dim, kDx);
    for (std::size_t i = 0; i < full.x.size(); ++i) {
      Vec3 h = full.x[i];
      const Real z = h[dim == Dimension::Three ? 2 : 1];
      h[dim == Dimension::Three ? 2 : 1] = 0.0;
      if (h.norm() >= 4 * kDx && h.norm() < 12 * kDx && z > 2 * kDx && z < hf) continue;
      thin.add(full.x[i], full.v[i]);
    }
    a = analyse(thin);
    crown = crownGeometry(thin.view(), a.bodies, a.main, geometry(20 * kDx, hf), OutcomeSettings{});
    ASSERT_TRUE(crown && crown->lamellaEdgeDiameter) << "dim " << toInt(dim);
    EXPECT_NEAR(*crown->lamellaEdgeDiameter, 30 * kDx, 1e-9 * kDx);
    OutcomeSettings thick;
    thick.lamellaLayerFactor = 3.0;
    crown = crownGeometry(thin.view(), a.bodies, a.main, geometry(20 * kDx, hf), thick);
    ASSERT_TRUE(crown && crown->baseDiameter);
    EXPECT_FALSE(crown->lamellaEdgeDiameter) << "dim " << toInt(dim);
  }
  // A dry wall: the lifted rim of a lamella has a base but no lamella edge.
  const Cloud dry = lamellaCloud(Dimension::Three, 11 * kDx, 20 * kDx, 0.0);
  const Analysed a = analyse(dry);
  const auto crown = crownGeometry(dry.view(), a.bodies, a.main, geometry(20 * kDx, 0.0), OutcomeSettings{});
  ASSERT_TRUE(crown);
  EXPECT_FALSE(crown->lamellaEdgeDiameter);
}

}  // namespace
}  // namespace sph::diagnostics
