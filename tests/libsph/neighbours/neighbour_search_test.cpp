// The neighbour search against brute force on random clouds, with and without periodic
// axes, in 2-D and 3-D, and the skin's promise: lists stay complete until a particle has
// moved skin/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sph/core/error.hpp"
#include "sph/neighbours/neighbour_search.hpp"

namespace sph {
namespace {

std::vector<Vec3> randomCloud(std::size_t n, const Domain& domain, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x) {
    for (int k = 0; k < 3; ++k) p[k] = domain.lo()[k] + u(rng) * domain.length()[k];
    if (domain.dims() == 2) p.z() = 0.0;
  }
  return x;
}

// Every pair closer than `cutoff` (minimum image) must be in the list, and the list must be
// sorted and free of self-pairs and duplicates.
void expectMatchesBruteForce(const std::vector<Vec3>& x, const Domain& domain, const NeighbourList& list,
                             Real cutoff) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::set<std::uint32_t> expected;
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (j != i && domain.separation(x[i], x[j]).norm() < cutoff) expected.insert(static_cast<std::uint32_t>(j));
    }
    std::set<std::uint32_t> found;
    auto candidates = list.of(i);
    ASSERT_TRUE(std::is_sorted(candidates.begin(), candidates.end()));
    for (auto j : candidates) {
      ASSERT_NE(j, i);
      ASSERT_TRUE(found.insert(j).second) << "duplicate neighbour";
    }
    std::set<std::uint32_t> foundWithin;
    for (auto j : found) {
      if (domain.separation(x[i], x[j]).norm() < cutoff) foundWithin.insert(j);
    }
    ASSERT_EQ(foundWithin, expected) << "particle " << i;
  }
}

struct CloudCase {
  Dimension dim;
  std::array<bool, 3> periodic;
};

class RandomCloud : public ::testing::TestWithParam<CloudCase> {};

TEST_P(RandomCloud, ListsEqualBruteForce) {
  const auto param = GetParam();
  const Domain domain(Vec3(-0.3, 0.1, 0.0), Vec3(0.7, 0.9, 0.6), param.periodic, param.dim);
  const std::size_t n = param.dim == Dimension::Three ? 3000 : 1500;
  const auto x = randomCloud(n, domain, 42);
  const Real cutoff = 0.1;
  NeighbourSearch search(domain, cutoff, 0.0);
  search.update(x, true);
  expectMatchesBruteForce(x, domain, search.list(), cutoff);
  EXPECT_EQ(search.rebuilds(), 1);
}

TEST_P(RandomCloud, SkinKeepsListsCompleteUntilHalfSkinDisplacement) {
  const auto param = GetParam();
  const Domain domain(Vec3(0, 0, 0), Vec3(1, 1, 1), param.periodic, param.dim);
  auto x = randomCloud(param.dim == Dimension::Three ? 2000 : 1000, domain, 7);
  const Real cutoff = 0.12, skin = 0.04;
  NeighbourSearch search(domain, cutoff, skin);
  search.update(x, true);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  long rebuilds = search.rebuilds();
  for (int step = 0; step < 30; ++step) {
    for (auto& p : x) {
      Vec3 d(u(rng), u(rng), param.dim == Dimension::Three ? u(rng) : 0.0);
      p += 0.004 * d;  // at most 0.0069 per step
      for (int k = 0; k < domain.dims(); ++k) {
        if (domain.periodic(k)) continue;
        p[k] = std::clamp(p[k], 0.0, 1.0);
      }
      domain.wrap(p);
    }
    search.update(x);
    expectMatchesBruteForce(x, domain, search.list(), cutoff);
  }
  rebuilds = search.rebuilds() - rebuilds;
  // The skin must save work: far fewer rebuilds than steps, but at least one.
  EXPECT_GE(rebuilds, 1);
  EXPECT_LE(rebuilds, 15);
}

// One-sided rows (fixed walls after the fluid) at a reach shorter than the cutoff: the rows
// below the split stay complete at the cutoff; a row at or above it holds exactly the
// particles below the split within its own reach + skin, in ascending order, on a grid of
// that reach (its own cells, not the cutoff's).
TEST_P(RandomCloud, OneSidedRowsHoldTheLowParticlesWithinTheirOwnReach) {
  const auto param = GetParam();
  const Domain domain(Vec3(-0.3, 0.1, 0.0), Vec3(0.7, 0.9, 0.6), param.periodic, param.dim);
  const std::size_t n = param.dim == Dimension::Three ? 3000 : 1500;
  const auto x = randomCloud(n, domain, 11);
  const Real cutoff = 0.1, skin = 0.01, wallReach = 0.045;
  const std::size_t split = n / 3;
  NeighbourSearch search(domain, cutoff, skin);
  search.setOneSidedRowsFrom(split, wallReach);
  EXPECT_EQ(search.oneSidedCutoff(), wallReach);
  search.update(x);
  const NeighbourList& list = search.list();
  const Real reach = wallReach + skin;
  for (std::size_t i = split; i < n; ++i) {
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < split; ++j) {
      if (domain.separation(x[i], x[j]).squaredNorm() < reach * reach) expected.push_back(static_cast<std::uint32_t>(j));
    }
    const auto row = list.of(i);
    ASSERT_EQ(std::vector<std::uint32_t>(row.begin(), row.end()), expected) << "row " << i;
  }
  for (std::size_t i = 0; i < split; ++i) {
    std::set<std::uint32_t> expected, found;
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && domain.separation(x[i], x[j]).norm() < cutoff) expected.insert(static_cast<std::uint32_t>(j));
    }
    const auto row = list.of(i);
    ASSERT_TRUE(std::is_sorted(row.begin(), row.end()));
    for (auto j : row) {
      if (domain.separation(x[i], x[j]).norm() < cutoff) found.insert(j);
    }
    ASSERT_EQ(found, expected) << "row " << i;
  }
}

// Inner lists (the kernel support inside a longer pair-force range) are the lists a search
// at the inner cutoff builds: the same candidates in the same order, for complete and
// one-sided rows, and they follow every rebuild.
TEST_P(RandomCloud, InnerListsEqualTheListsOfASearchAtTheInnerCutoff) {
  const auto param = GetParam();
  const Domain domain(Vec3(-0.3, 0.1, 0.0), Vec3(0.7, 0.9, 0.6), param.periodic, param.dim);
  const std::size_t n = param.dim == Dimension::Three ? 3000 : 1500;
  auto x = randomCloud(n, domain, 5);
  const Real cutoff = 0.12, inner = 0.05, skin = 0.01;
  const std::size_t split = 2 * n / 3;
  NeighbourSearch longRange(domain, cutoff, skin), kernelRange(domain, inner, skin);
  longRange.setOneSidedRowsFrom(split, inner);
  kernelRange.setOneSidedRowsFrom(split);
  longRange.setInnerCutoff(inner);
  for (int build = 0; build < 2; ++build) {
    longRange.update(x, true);
    kernelRange.update(x, true);
    const NeighbourList& got = longRange.innerList();
    const NeighbourList& want = kernelRange.list();
    ASSERT_EQ(got.offsets, want.offsets) << "build " << build;
    ASSERT_EQ(got.indices, want.indices) << "build " << build;
    EXPECT_GT(longRange.list().pairCount(), 3 * got.pairCount());  // the long lists are longer
    for (auto& p : x) {
      p += Vec3(0.003, -0.002, param.dim == Dimension::Three ? 0.001 : 0.0);
      domain.wrap(p);
    }
  }
  longRange.setInnerCutoff(0.0);
  longRange.update(x, true);
  EXPECT_EQ(&longRange.innerList(), &longRange.list());
  EXPECT_THROW(longRange.setInnerCutoff(0.2), ConfigError);
}

TEST(NeighbourSearch, RejectsAOneSidedReachBeyondTheCutoff) {
  const Domain domain(Vec3(0, 0, 0), Vec3(1, 1, 1), {false, false, false}, Dimension::Three);
  NeighbourSearch search(domain, 0.1, 0.01);
  EXPECT_THROW(search.setOneSidedRowsFrom(10, 0.11), ConfigError);
  EXPECT_THROW(search.setOneSidedRowsFrom(10, -0.05), ConfigError);
  search.setOneSidedRowsFrom(10);
  EXPECT_EQ(search.oneSidedCutoff(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Clouds, RandomCloud,
                         ::testing::Values(CloudCase{Dimension::Three, {false, false, false}},
                                           CloudCase{Dimension::Three, {true, false, false}},
                                           CloudCase{Dimension::Three, {true, true, true}},
                                           CloudCase{Dimension::Two, {false, false, false}},
                                           CloudCase{Dimension::Two, {true, true, false}}));

TEST(NeighbourSearch, RejectsPeriodicAxesShorterThanThreeCells) {
  const Domain domain(Vec3(0, 0, 0), Vec3(0.25, 1, 1), {true, false, false}, Dimension::Three);
  EXPECT_THROW(NeighbourSearch(domain, 0.1, 0.0), ConfigError);
}

TEST(Domain, MinimumImageAndWrapAgree) {
  const Domain domain(Vec3(0, 0, 0), Vec3(1, 2, 1), {true, true, false}, Dimension::Three);
  const Vec3 d = domain.separation(Vec3(0.95, 0.05, 0.5), Vec3(0.05, 1.95, 0.2));
  EXPECT_NEAR(d.x(), -0.1, 1e-14);
  EXPECT_NEAR(d.y(), 0.1, 1e-14);
  EXPECT_NEAR(d.z(), 0.3, 1e-14);
  Vec3 x(1.2, -0.5, 0.5);
  domain.wrap(x);
  EXPECT_NEAR(x.x(), 0.2, 1e-14);
  EXPECT_NEAR(x.y(), 1.5, 1e-14);
}

}  // namespace
}  // namespace sph
