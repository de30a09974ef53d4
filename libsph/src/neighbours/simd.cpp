#include "sph/neighbours/simd.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "sph/core/error.hpp"

#if defined(__x86_64__) || defined(__i386__)
#define SPH_SIMD_X86 1
#include <immintrin.h>
#endif

namespace sph::simd {

namespace scalar_lanes {
// One double per "vector": the portable path, the same operations as the wide ones.
struct L {
  static constexpr std::size_t kWidth = 1;
  using V = double;
  static V set1(double a) { return a; }
  static V load(const double* p) { return *p; }
  static void store(double* p, V a) { *p = a; }
  static V add(V a, V b) { return a + b; }
  static V sub(V a, V b) { return a - b; }
  static V mul(V a, V b) { return a * b; }
  static V div(V a, V b) { return a / b; }
  static V sqrt(V a) { return std::sqrt(a); }
  static std::uint64_t bits(V a) {
    std::uint64_t u;
    std::memcpy(&u, &a, sizeof u);
    return u;
  }
  static V value(std::uint64_t u) {
    V a;
    std::memcpy(&a, &u, sizeof a);
    return a;
  }
  static V lessThan(V a, V b) { return value(a < b ? ~std::uint64_t{0} : 0); }
  static V bitAnd(V a, V b) { return value(bits(a) & bits(b)); }
  static V bitOr(V a, V b) { return value(bits(a) | bits(b)); }
  static V bitAndNot(V a, V b) { return value(~bits(a) & bits(b)); }
};
using V = L::V;
#include "simd_lanes.inc"
}  // namespace scalar_lanes

#if SPH_SIMD_X86
// Each region compiles its copy of the kernels for one instruction set only. No fused
// multiply-add is enabled in any of them, so no product is contracted into an FMA.
#pragma GCC push_options
#pragma GCC target("sse2")
namespace sse2_lanes {
struct L {
  static constexpr std::size_t kWidth = 2;
  using V = __m128d;
  static V set1(double a) { return _mm_set1_pd(a); }
  static V load(const double* p) { return _mm_loadu_pd(p); }
  static void store(double* p, V a) { _mm_storeu_pd(p, a); }
  static V add(V a, V b) { return _mm_add_pd(a, b); }
  static V sub(V a, V b) { return _mm_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm_mul_pd(a, b); }
  static V div(V a, V b) { return _mm_div_pd(a, b); }
  static V sqrt(V a) { return _mm_sqrt_pd(a); }
  static V lessThan(V a, V b) { return _mm_cmplt_pd(a, b); }
  static V bitAnd(V a, V b) { return _mm_and_pd(a, b); }
  static V bitOr(V a, V b) { return _mm_or_pd(a, b); }
  static V bitAndNot(V a, V b) { return _mm_andnot_pd(a, b); }
};
using V = L::V;
#include "simd_lanes.inc"
}  // namespace sse2_lanes
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2_lanes {
struct L {
  static constexpr std::size_t kWidth = 4;
  using V = __m256d;
  static V set1(double a) { return _mm256_set1_pd(a); }
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, V a) { _mm256_storeu_pd(p, a); }
  static V add(V a, V b) { return _mm256_add_pd(a, b); }
  static V sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V div(V a, V b) { return _mm256_div_pd(a, b); }
  static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V lessThan(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static V bitAnd(V a, V b) { return _mm256_and_pd(a, b); }
  static V bitOr(V a, V b) { return _mm256_or_pd(a, b); }
  static V bitAndNot(V a, V b) { return _mm256_andnot_pd(a, b); }
};
using V = L::V;
#include "simd_lanes.inc"
}  // namespace avx2_lanes
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
namespace avx512_lanes {
struct L {
  static constexpr std::size_t kWidth = 8;
  using V = __m512d;
  static V set1(double a) { return _mm512_set1_pd(a); }
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, V a) { _mm512_storeu_pd(p, a); }
  static V add(V a, V b) { return _mm512_add_pd(a, b); }
  static V sub(V a, V b) { return _mm512_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V div(V a, V b) { return _mm512_div_pd(a, b); }
  // All lanes, with `a` as the (unused) source: _mm512_sqrt_pd's undefined source trips
  // GCC 12's -Wmaybe-uninitialized.
  static V sqrt(V a) { return _mm512_mask_sqrt_pd(a, static_cast<__mmask8>(0xFF), a); }
  // The compare gives a mask register; widened to all-ones lanes to keep the blend as bit
  // logic, like the narrower paths.
  static V lessThan(V a, V b) {
    return _mm512_castsi512_pd(_mm512_movm_epi64(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ)));
  }
  static V bitAnd(V a, V b) { return _mm512_and_pd(a, b); }
  static V bitOr(V a, V b) { return _mm512_or_pd(a, b); }
  static V bitAndNot(V a, V b) { return _mm512_andnot_pd(a, b); }
};
using V = L::V;
#include "simd_lanes.inc"
}  // namespace avx512_lanes
#pragma GCC pop_options
#endif  // SPH_SIMD_X86

namespace {

bool cpuHas(Level level) {
  switch (level) {
    case Level::Scalar:
      return true;
#if SPH_SIMD_X86
    case Level::Sse2:
      return __builtin_cpu_supports("sse2");
    // __builtin_cpu_supports reports AVX / AVX-512 only when the OS saves their registers (XCR0).
    case Level::Avx2:
      return __builtin_cpu_supports("avx2");
    case Level::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#endif
    default:
      return false;
  }
}

Level widestSupported() {
  Level best = Level::Scalar;
  for (Level l : {Level::Sse2, Level::Avx2, Level::Avx512}) {
    if (cpuHas(l)) best = l;
  }
  return best;
}

std::atomic<int>& activeLevel() {
  static std::atomic<int> level{static_cast<int>(widestSupported())};
  return level;
}

}  // namespace

std::size_t lanes(Level level) {
  switch (level) {
    case Level::Scalar: return 1;
    case Level::Sse2: return 2;
    case Level::Avx2: return 4;
    case Level::Avx512: return 8;
  }
  return 1;
}

std::string name(Level level) {
  switch (level) {
    case Level::Scalar: return "scalar";
    case Level::Sse2: return "sse2";
    case Level::Avx2: return "avx2";
    case Level::Avx512: return "avx512";
  }
  return "unknown";
}

Level parse(const std::string& text) {
  for (Level l : {Level::Scalar, Level::Sse2, Level::Avx2, Level::Avx512}) {
    if (text == name(l)) return l;
  }
  throw Error("SIMD level: must be one of scalar, sse2, avx2, avx512, got '" + text + "'");
}

bool supported(Level level) { return cpuHas(level); }

std::vector<Level> supportedLevels() {
  std::vector<Level> out;
  for (Level l : {Level::Scalar, Level::Sse2, Level::Avx2, Level::Avx512}) {
    if (supported(l)) out.push_back(l);
  }
  return out;
}

Level active() { return static_cast<Level>(activeLevel().load(std::memory_order_relaxed)); }

void setActive(Level level) {
  if (!supported(level)) {
    std::string have;
    for (Level l : supportedLevels()) have += (have.empty() ? "" : ", ") + name(l);
    throw Error("SIMD level '" + name(level) + "' is not supported by this build and CPU (supported: " + have + ")");
  }
  activeLevel().store(static_cast<int>(level), std::memory_order_relaxed);
}

void cubicSplineGradFactors(const double* r2, double* r, double* F, std::size_t n, double invH, double sigma,
                            Level level) {
  switch (level) {
#if SPH_SIMD_X86
    case Level::Avx512: return avx512_lanes::cubicSplineGradFactors(r2, r, F, n, invH, sigma);
    case Level::Avx2: return avx2_lanes::cubicSplineGradFactors(r2, r, F, n, invH, sigma);
    case Level::Sse2: return sse2_lanes::cubicSplineGradFactors(r2, r, F, n, invH, sigma);
#endif
    default: return scalar_lanes::cubicSplineGradFactors(r2, r, F, n, invH, sigma);
  }
}

void polynomialShapeOverDistance(const double* r2, double* r, double* f, std::size_t n, double inverseRange,
                                 const double* c, Level level) {
  switch (level) {
#if SPH_SIMD_X86
    case Level::Avx512: return avx512_lanes::polynomialShapeOverDistance(r2, r, f, n, inverseRange, c);
    case Level::Avx2: return avx2_lanes::polynomialShapeOverDistance(r2, r, f, n, inverseRange, c);
    case Level::Sse2: return sse2_lanes::polynomialShapeOverDistance(r2, r, f, n, inverseRange, c);
#endif
    default: return scalar_lanes::polynomialShapeOverDistance(r2, r, f, n, inverseRange, c);
  }
}

}  // namespace sph::simd
