// Lattice samplers and the particle builder: counts, spacing, volumes.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/core/error.hpp"
#include "sph/particles/lattice.hpp"
#include "sph/particles/particle_set.hpp"

namespace sph {
namespace {

TEST(Lattice, BoxFillsItsCellsExactly) {
  const auto p3 = lattice::box(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3), 0.01, Dimension::Three);
  EXPECT_EQ(p3.size(), 10u * 20u * 30u);
  EXPECT_NEAR(p3.front().x(), 0.005, 1e-15);
  const auto p2 = lattice::box(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3), 0.01, Dimension::Two);
  EXPECT_EQ(p2.size(), 10u * 20u);
  for (const auto& p : p2) EXPECT_EQ(p.z(), 0.0);
}

TEST(Lattice, SphereVolumeConvergesToFourThirdsPiRCubed) {
  // The particle count fixes the effective diameter (sph-method.md §8): N Δx³ → 4πR³/3.
  for (int across : {10, 20, 40}) {
    const Real R = 1.0, dx = 2 * R / across;
    const auto p = lattice::sphere(Vec3::Zero(), R, dx);
    const Real volume = static_cast<Real>(p.size()) * dx * dx * dx;
    EXPECT_NEAR(volume / (4.0 / 3.0 * kPi), 1.0, 6.0 / across) << across;
    for (const auto& x : p) EXPECT_LE(x.norm(), R);
  }
}

TEST(Lattice, DiscAreaConvergesToPiRSquared) {
  for (int across : {10, 40}) {
    const Real R = 0.5, dx = 2 * R / across;
    const auto p = lattice::disc(Vec3(1, 2, 7), R, dx);
    const Real area = static_cast<Real>(p.size()) * dx * dx;
    EXPECT_NEAR(area / (kPi * R * R), 1.0, 4.0 / across) << across;
    for (const auto& x : p) EXPECT_EQ(x.z(), 0.0);
  }
}

TEST(Lattice, ShellContinuesTheInteriorLatticeOnTheFlaggedFaces) {
  const bool faces[6] = {true, true, true, false, false, false};  // open top in 2-D
  const auto wall = lattice::shell(Vec3(0, 0, 0), Vec3(1, 1, 0), 0.3, 0.1, Dimension::Two, faces);
  // 3 layers: left/right columns 3 × 10 each, floor 3 × 16.
  EXPECT_EQ(wall.size(), 2u * 30u + 48u);
  for (const auto& p : wall) {
    const Real fx = p.x() / 0.1 - 0.5, fy = p.y() / 0.1 - 0.5;
    EXPECT_NEAR(fx, std::round(fx), 1e-9);
    EXPECT_NEAR(fy, std::round(fy), 1e-9);
    EXPECT_FALSE(p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1);
  }
}

TEST(ParticleSet, KeepsFluidBeforeWallsAndStableIds) {
  ParticleSet ps;
  ps.addFluid(Vec3(0, 0, 0), Vec3::Zero(), 1.0, 1000.0);
  ps.addWall(Vec3(1, 0, 0), 1.0, 1000.0);
  EXPECT_THROW(ps.addFluid(Vec3(0, 1, 0), Vec3::Zero(), 1.0, 1000.0), Error);
  EXPECT_EQ(ps.fluidCount(), 1u);
  EXPECT_EQ(ps.wallCount(), 1u);
  EXPECT_EQ(ps.id()[1], 1);
  EXPECT_EQ(ps.kind()[1], ParticleKind::Wall);
  EXPECT_DOUBLE_EQ(ps.fluidMass(), 1.0);
}

}  // namespace
}  // namespace sph

namespace sph {
namespace {

TEST(ParticleSet, PermuteMovesEveryFieldAndKeepsIds) {
  ParticleSet ps;
  for (int i = 0; i < 3; ++i) ps.addFluid(Vec3(i, 0, 0), Vec3(0, i, 0), 1.0 + i, 1000.0 + i);
  ps.addWall(Vec3(9, 0, 0), 5.0, 1000.0);
  ps.permute({2, 0, 1, 3});
  EXPECT_EQ(ps.x()[0].x(), 2.0);
  EXPECT_EQ(ps.v()[0].y(), 2.0);
  EXPECT_EQ(ps.m()[0], 3.0);
  EXPECT_EQ(ps.rho()[1], 1000.0);
  EXPECT_EQ(ps.id()[0], 2);
  EXPECT_THROW(ps.permute({3, 0, 1, 2}), Error);  // a wall may not move into the fluid range
  EXPECT_THROW(ps.permute({0, 0, 1, 3}), Error);  // not a permutation
}

}  // namespace
}  // namespace sph
