#include "sph/physics/surface_tension.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "sph/core/error.hpp"
#include "sph/neighbours/pair_batch.hpp"
#include "sph/neighbours/pair_loop.hpp"

namespace sph::physics {

TartakovskyMeakin2005Force::TartakovskyMeakin2005Force(Real strength, Real range, std::vector<Real> wallRatioByBlock)
    : m_s(strength), m_range(range), m_inverseRange(1.0 / range), m_lambda(std::move(wallRatioByBlock)) {
  if (!(range > 0.0)) throw Error("TartakovskyMeakin2005Force: range H must be > 0 [m], got " + std::to_string(range));
  if (m_lambda.empty()) m_lambda.push_back(0.0);
}

void TartakovskyMeakin2005Force::addAcceleration(const PairContext& ctx, std::span<Vec3> acc) const {
  const auto& x = ctx.particles.x();
  const auto& m = ctx.particles.m();
  const auto& block = ctx.particles.block();
  const std::size_t fluid = ctx.particles.fluidCount();
  for (std::size_t w = fluid; w < ctx.particles.size(); ++w) {
    if (static_cast<std::size_t>(block[w]) >= m_lambda.size()) {
      throw Error("TartakovskyMeakin2005Force: wall particle of block " + std::to_string(block[w]) + " but only " +
                  std::to_string(m_lambda.size()) + " wall ratios given");
    }
  }
  // s_ab of a wall neighbour, by block: λ_k s.
  std::vector<Real> wallStrength(m_lambda.size());
  for (std::size_t k = 0; k < m_lambda.size(); ++k) wallStrength[k] = m_lambda[k] * m_s;
  const Real range2 = m_range * m_range;
  const Real inverseRange = m_inverseRange;
  // A row is gathered into a batch (the pairs inside H, fluid first, in row order), the shape
  // cos(1.5 π r/H)/r is evaluated over the batch two pairs at a time, and the sum runs in row
  // order: the same pairs and order as forEachNeighbour, without its branch per candidate.
  auto body = [&]<bool kPeriodic>(std::size_t a, PairBatch& batch) {
    const auto row = ctx.pairForceNeighbours.of(a);
    const auto split = static_cast<std::size_t>(std::lower_bound(row.begin(), row.end(), fluid) - row.begin());
    batch.reserve(row.size());
    batch.size = 0;
    batch.template gather<kPeriodic>(x[a], row, 0, split, x, ctx.domain, range2);
    const std::size_t fluidPairs = batch.size;
    batch.template gather<kPeriodic>(x[a], row, split, row.size(), x, ctx.domain, range2);
    evaluateShapeOverDistance(batch, inverseRange);
    const Vec3* X = batch.xab.data();
    const Real* f = batch.F.data();
    Vec3 fluidSum = Vec3::Zero(), wallSum = Vec3::Zero();
    std::size_t k = 0;
    for (; k < fluidPairs; ++k) fluidSum += f[k] * X[k];
    for (; k < batch.size; ++k) wallSum += (wallStrength[static_cast<std::size_t>(block[batch.j[k]])] * f[k]) * X[k];
    acc[a] += (m_s * fluidSum + wallSum) / m[a];
  };
  // Rows of owned fluid only: mirror ghosts get their acceleration from their sources.
  const std::size_t owned = ctx.particles.ownedFluidCount();
  if (ctx.domain.anyPeriodic()) {
    parallelForWithScratch<PairBatch>(0, owned, [&](std::size_t a, PairBatch& batch) { body.template operator()<true>(a, batch); });
  } else {
    parallelForWithScratch<PairBatch>(0, owned, [&](std::size_t a, PairBatch& batch) { body.template operator()<false>(a, batch); });
  }
}

void evaluateShapeOverDistance(PairBatch& batch, Real inverseRange) {
  // tartakovskyMeakinShape's polynomial lane-wise (simd.hpp).
  batch.padLanes();
  simd::polynomialShapeOverDistance(batch.r2.data(), batch.r.data(), batch.F.data(), batch.size, inverseRange,
                                    detail::kTartakovskyMeakinShape.data());
}

std::vector<std::string> surfaceTensionNames() { return {"tartakovsky-meakin-2005", "csf-free-surface"}; }

Real continuumPairStrength(Real sigma, Real dx, Real range, Dimension dim) {
  if (dim == Dimension::Three) {
    const Real n = 1.0 / (dx * dx * dx);
    return sigma / (0.042357 * n * n * std::pow(range, 5));
  }
  const Real n = 1.0 / (dx * dx);
  return sigma / (0.047568 * n * n * std::pow(range, 4));
}

}  // namespace sph::physics
