#pragma once
/// @file The per-pair kernels of a neighbour batch, lane-wise, at the widest vector
/// instruction set the CPU has (SSE2: 2 doubles, AVX2: 4, AVX-512: 8), chosen at run time.
///
/// Every lane performs the scalar formula's IEEE operations (√, +, −, ×, ÷, compare) in the
/// scalar order, without fused multiply-adds, so all widths give bit-identical results: the
/// width changes the speed, never a digit (tested by SimdKernels.* against the scalar
/// Kernel::gradFactor and tartakovskyMeakinShape). The release build targets plain x86-64,
/// so the wider paths are compiled for their instruction set function by function and taken
/// only where the CPU reports it (and, for AVX, the operating system saves its registers).
#include <cstddef>
#include <string>
#include <vector>

namespace sph::simd {

/// Vector instruction sets the batch kernels have a path for, narrowest first. `Scalar` is
/// the portable loop (non-x86 builds, and for comparison).
enum class Level : int { Scalar = 0, Sse2 = 1, Avx2 = 2, Avx512 = 3 };

/// Lanes (doubles) of a level: 1, 2, 4, 8.
std::size_t lanes(Level level);
/// Name of a level: "scalar", "sse2", "avx2", "avx512".
std::string name(Level level);
/// The level named `text` (one of name()'s values); throws sph::Error naming the allowed names.
Level parse(const std::string& text);
/// True when this build has the level's path and this CPU (and OS) can run it.
bool supported(Level level);
/// The levels supported() accepts, narrowest first.
std::vector<Level> supportedLevels();
/// The level the kernels use: by default the widest supported one.
Level active();
/// Selects the level the kernels use (benchmarks' A/B, tests). Not to be called while a
/// sweep runs. @throws sph::Error when the level is not supported() here.
void setActive(Level level);

/// The most lanes any level uses: a batch keeps this many padding slots after its entries.
inline constexpr std::size_t kMaxLanes = 8;

/// r[k] = √r2[k] and F[k] = the cubic spline's (dW/dr)/r at r[k] (CubicSpline::gradFactor's
/// operations) for k < n, with h = 1/invH and σ_d = sigma. Reads and writes up to
/// kMaxLanes − 1 slots past n; the caller pads r2 there with a positive value.
void cubicSplineGradFactors(const double* r2, double* r, double* F, std::size_t n, double invH, double sigma,
                            Level level = active());

/// r[k] = √r2[k] and f[k] = P(2 r/H − 1)/r, where P(u) = Σ_i c[i] uⁱ (26 coefficients) is
/// evaluated as even(u²) + u·odd(u²) by Horner's rule: the Tartakovsky–Meakin shape over
/// the distance (surface_tension.hpp). Same padding contract as cubicSplineGradFactors.
void polynomialShapeOverDistance(const double* r2, double* r, double* f, std::size_t n, double inverseRange,
                                 const double* c, Level level = active());

}  // namespace sph::simd
