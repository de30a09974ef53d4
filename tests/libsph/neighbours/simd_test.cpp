// The lane-wise batch kernels (sph/neighbours/simd.hpp) against the scalar formulas: every
// vector width this CPU runs must give the scalar digits exactly, since the solver's results
// are promised independent of the width (and of the thread count).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sph/core/error.hpp"
#include "sph/kernel/cubic_spline.hpp"
#include "sph/neighbours/pair_batch.hpp"
#include "sph/neighbours/simd.hpp"
#include "sph/physics/surface_tension.hpp"

namespace {

using sph::simd::Level;

// r² of n pairs spread over [0.01 h, 2.2 h] (both kernel branches and beyond the support),
// plus the s = 1 and s = 2 edges exactly, with the padding a batch gives.
std::vector<double> squaredDistances(std::size_t n, double h) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.01 * h, 2.2 * h);
  std::vector<double> r2(n + sph::simd::kMaxLanes, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = u(rng);
    r2[k] = r * r;
  }
  r2[0] = h * h;
  if (n > 1) r2[1] = 4.0 * h * h;
  for (std::size_t k = n; k < r2.size(); ++k) r2[k] = r2[n - 1];
  return r2;
}

std::uint64_t bitsOf(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(SimdKernels, ScalarAndSse2AreAlwaysAvailable) {
  EXPECT_TRUE(sph::simd::supported(Level::Scalar));
#if defined(__x86_64__)
  EXPECT_TRUE(sph::simd::supported(Level::Sse2));
#endif
  EXPECT_TRUE(sph::simd::supported(sph::simd::active()));
}

TEST(SimdKernels, CubicSplineGradientIsBitIdenticalToTheScalarKernelAtEveryWidth) {
  const double h = 1.3e-4;
  const sph::kernel::CubicSpline W(h, sph::Dimension::Three);
  for (const std::size_t n : {std::size_t{2}, std::size_t{7}, std::size_t{61}, std::size_t{590}}) {
    const auto r2 = squaredDistances(n, h);
    for (const Level level : sph::simd::supportedLevels()) {
      std::vector<double> r(r2.size()), F(r2.size());
      sph::simd::cubicSplineGradFactors(r2.data(), r.data(), F.data(), n, 1.0 / W.h(), 0.25 * W.W(0.0), level);
      for (std::size_t k = 0; k < n; ++k) {
        const double rk = std::sqrt(r2[k]);
        ASSERT_EQ(bitsOf(r[k]), bitsOf(rk)) << sph::simd::name(level) << " pair " << k;
        ASSERT_EQ(bitsOf(F[k]), bitsOf(W.gradFactor(rk)))
            << sph::simd::name(level) << " pair " << k << " r/h = " << rk / h << ": " << F[k] << " vs "
            << W.gradFactor(rk);
      }
    }
  }
}

TEST(SimdKernels, PairForceShapeIsBitIdenticalToTheScalarPolynomialAtEveryWidth) {
  const double range = 5.0e-4;
  const auto& c = sph::physics::detail::kTartakovskyMeakinShape;
  for (const std::size_t n : {std::size_t{1}, std::size_t{9}, std::size_t{590}}) {
    auto r2 = squaredDistances(n, range / 2.0);  // r over [0.005 H, 1.1 H]
    for (const Level level : sph::simd::supportedLevels()) {
      std::vector<double> r(r2.size()), f(r2.size());
      sph::simd::polynomialShapeOverDistance(r2.data(), r.data(), f.data(), n, 1.0 / range, c.data(), level);
      for (std::size_t k = 0; k < n; ++k) {
        const double rk = std::sqrt(r2[k]);
        ASSERT_EQ(bitsOf(f[k]), bitsOf(sph::physics::tartakovskyMeakinShape(rk * (1.0 / range)) / rk))
            << sph::simd::name(level) << " pair " << k << " r/H = " << rk / range;
      }
    }
  }
}

TEST(SimdKernels, PairBatchUsesTheActiveWidthWithTheSameResult) {
  // A batch evaluated at each width through PairBatch::evaluate: the same F bit for bit.
  const double h = 1.0;
  const sph::kernel::CubicSpline W(h, sph::Dimension::Two);
  const Level before = sph::simd::active();
  std::vector<double> reference;
  for (const Level level : sph::simd::supportedLevels()) {
    sph::simd::setActive(level);
    sph::PairBatch batch;
    batch.reserve(13);
    const auto r2 = squaredDistances(13, h);
    for (std::size_t k = 0; k < 13; ++k) batch.r2[k] = r2[k];
    batch.size = 13;
    batch.evaluate(W);
    std::vector<double> F(batch.F.begin(), batch.F.begin() + 13);
    if (reference.empty()) reference = F;
    for (std::size_t k = 0; k < 13; ++k) EXPECT_EQ(bitsOf(F[k]), bitsOf(reference[k])) << sph::simd::name(level);
  }
  sph::simd::setActive(before);
}

TEST(SimdKernels, UnknownLevelNameIsRefusedWithTheAllowedNames) {
  try {
    (void)sph::simd::parse("avx1024");
    FAIL() << "no error";
  } catch (const sph::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("avx1024"), std::string::npos) << what;
    EXPECT_NE(what.find("scalar, sse2, avx2, avx512"), std::string::npos) << what;
  }
  for (const Level level : {Level::Scalar, Level::Sse2, Level::Avx2, Level::Avx512}) {
    EXPECT_EQ(sph::simd::parse(sph::simd::name(level)), level);
  }
}

TEST(SimdKernels, AnUnsupportedLevelIsRefused) {
  for (const Level level : {Level::Scalar, Level::Sse2, Level::Avx2, Level::Avx512}) {
    if (sph::simd::supported(level)) continue;
    EXPECT_THROW(sph::simd::setActive(level), sph::Error) << sph::simd::name(level);
  }
  EXPECT_NO_THROW(sph::simd::setActive(sph::simd::active()));
}

}  // namespace
