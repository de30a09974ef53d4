#include "sph/diagnostics/spread_and_crown.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace sph::diagnostics {

namespace {

/// Quantile q ∈ (0, 1] of `values` with linear interpolation between order statistics
/// (position q (n − 1) in the sorted list; q = 1 is the maximum). `values` is reordered.
Real quantile(std::vector<Real>& values, Real q) {
  std::sort(values.begin(), values.end());
  const Real pos = q * static_cast<Real>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const Real frac = pos - static_cast<Real>(lo);
  return values[lo] + frac * (values[hi] - values[lo]);
}

/// Sub-cells per Δx of the coverage raster: fine enough that the covered area of a particle
/// footprint does not depend on where it sits relative to the axis.
constexpr int kSubCells = 4;

/// Front radius [m] of the 3-D coverage rule (see contactDiameter) from the horizontal
/// offsets of the contact-layer particles from the axis, in units of Δx. Each particle
/// covers its Δx × Δx footprint, rasterised as the kSubCells² sub-cells whose centres are
/// nearest to it.
Real coverageFront(const std::vector<std::pair<Real, Real>>& offsets, Real dx, Real threshold) {
  using Cell = std::pair<std::int64_t, std::int64_t>;
  std::vector<Cell> cells;
  cells.reserve(offsets.size() * kSubCells * kSubCells);
  // First sub-cell of a footprint [p − ½, p + ½): the one whose centre (i + ½)/k is nearest
  // to p − ½ + 1/(2k), i.e. i = ⌊k (p − ½) + ½⌋.
  auto first = [](Real p) { return static_cast<std::int64_t>(std::floor(kSubCells * (p - 0.5) + 0.5)); };
  for (const auto& [px, py] : offsets) {
    const std::int64_t i0 = first(px), j0 = first(py);
    for (std::int64_t i = i0; i < i0 + kSubCells; ++i) {
      for (std::int64_t j = j0; j < j0 + kSubCells; ++j) cells.emplace_back(i, j);
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  // Annulus k of a sub-cell: k Δx ≤ (radius of its centre) < (k + 1) Δx.
  auto annulus = [](std::int64_t i, std::int64_t j) {
    return static_cast<std::size_t>(std::hypot(static_cast<Real>(i) + 0.5, static_cast<Real>(j) + 0.5) / kSubCells);
  };
  std::size_t outer = 0;
  for (const auto& [i, j] : cells) outer = std::max(outer, annulus(i, j));
  const std::size_t n = outer + 2;  // one empty annulus beyond the last covered one
  std::vector<Real> covered(n, 0.0), total(n, 0.0);
  for (const auto& [i, j] : cells) covered[annulus(i, j)] += 1.0;
  const auto reach = static_cast<std::int64_t>(n) * kSubCells;
  for (std::int64_t i = -reach; i < reach; ++i) {
    for (std::int64_t j = -reach; j < reach; ++j) {
      const std::size_t k = annulus(i, j);
      if (k < n) total[k] += 1.0;
    }
  }
  auto share = [&](std::size_t k) { return total[k] > 0.0 ? covered[k] / total[k] : 0.0; };
  // The last annulus at or above the threshold; the next one is below it by construction.
  std::optional<std::size_t> last;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (share(k) >= threshold) last = k;
  }
  if (!last) {
    // No annulus is covered that much (a first touch of a few particles): the front lies
    // inside the first annulus's mid-radius, in proportion to its coverage (continuous with
    // the rule below as f_0 reaches the threshold).
    return 0.5 * dx * share(0) / threshold;
  }
  const Real past = (share(*last) - threshold) / (share(*last) - share(*last + 1));  // in [0, 1]
  return (static_cast<Real>(*last) + 0.5 + past) * dx;
}

/// Radius [m] of the lamella's edge inside the crown base radius `base` (see
/// Crown::lamellaEdgeDiameter): the centre of the annulus of the main body's particles with the
/// largest mean radial velocity, over annuli [lo, lo + w) from lo = lamellaSearchFrom·base
/// that end at or inside `base`, when every annulus out to it holds a layer.
std::optional<Real> lamellaEdgeRadius(const SnapshotView& view, std::span<const std::uint32_t> members,
                                      const ImpactGeometry& geometry, const OutcomeSettings& settings, Real base) {
  const Real width = settings.lamellaBinFactor * geometry.dx;
  const Real from = settings.lamellaSearchFrom * base;
  if (!(base - from >= width)) return std::nullopt;  // not one whole annulus
  const auto bins = static_cast<std::size_t>(std::floor((base - from) / width * (1.0 + 1e-12)));
  std::vector<Real> sum(bins, 0.0), volume(bins, 0.0);
  std::vector<std::size_t> count(bins, 0);
  const int up = view.vertical();
  for (const auto i : members) {
    Vec3 d = view.separation(view.x[i], geometry.axis);
    d[up] = 0.0;
    if (view.dims() == 2) d.z() = 0.0;
    const Real r = d.norm();
    if (r < from || !(r > 0.0)) continue;
    const auto k = static_cast<std::size_t>(std::floor((r - from) / width));
    if (k >= bins) continue;
    sum[k] += view.v[i].dot(d) / r;  // the radial (horizontal, outward) velocity
    volume[k] += view.m[i] / view.rho[i];
    ++count[k];
  }
  std::optional<std::size_t> peak;
  std::size_t filled = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    if (count[k] == 0) continue;
    ++filled;
    const Real mean = sum[k] / static_cast<Real>(count[k]);
    if (!peak || mean > sum[*peak] / static_cast<Real>(count[*peak])) peak = k;
  }
  if (filled < 3 || *peak == 0) return std::nullopt;
  // The lamella is whole out to its edge: each annulus's liquid, spread over its area (in 2-D
  // over its two strips of the line, per unit depth), is at least lamellaLayerFactor·Δx thick.
  // A layer thinner than a particle is no longer a layer: it breaks into stray particles, and
  // the velocity peak of what is left, or of the foot, is not the edge of a lamella.
  for (std::size_t k = 0; k <= *peak; ++k) {
    const Real lo = from + static_cast<Real>(k) * width, hi = lo + width;
    const Real area = view.dims() == 3 ? kPi * (hi * hi - lo * lo) : 2.0 * width;
    if (volume[k] / area < settings.lamellaLayerFactor * geometry.dx * (1.0 - kBandRoundOff)) return std::nullopt;
  }
  return from + (static_cast<Real>(*peak) + 0.5) * width;
}

}  // namespace

Real contactDiameter(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                     const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  const Real layer = (settings.contactLayerFactor + kBandRoundOff) * geometry.dx;
  if (view.dims() == 3) {
    std::vector<std::pair<Real, Real>> offsets;
    for (const auto i : bodies.membersOf(main.index)) {
      if (heightAboveWall(view, geometry, view.x[i]) > layer) continue;
      const Vec3 d = view.separation(view.x[i], geometry.axis) / geometry.dx;
      offsets.emplace_back(d.x(), d.y());
    }
    if (offsets.empty()) return 0.0;
    return 2.0 * coverageFront(offsets, geometry.dx, settings.contactCoverage);
  }
  std::vector<Real> r;
  for (const auto i : bodies.membersOf(main.index)) {
    if (heightAboveWall(view, geometry, view.x[i]) <= layer) r.push_back(radialDistance(view, geometry, view.x[i]));
  }
  if (r.empty()) return 0.0;
  return 2.0 * quantile(r, settings.contactQuantile);
}

std::optional<Real> apexHeight(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                               const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  const Real radius = settings.apexRadiusFactor * geometry.dx;
  std::optional<Real> apex;
  for (const auto i : bodies.membersOf(main.index)) {
    if (radialDistance(view, geometry, view.x[i]) >= radius) continue;
    const Real z = heightAboveWall(view, geometry, view.x[i]);
    if (!apex || z > *apex) apex = z;
  }
  return apex;
}

std::optional<Crown> crownGeometry(const SnapshotView& view, const LiquidBodies& bodies, const MainBody& main,
                                   const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  const Real hf = geometry.filmThickness;
  const Real zMin = hf + settings.crownClearanceFactor * geometry.dx;
  const Real rMin = 0.5 * geometry.d0;
  const Real baseTop = hf + settings.crownBaseBandFactor * geometry.dx;
  const auto members = bodies.membersOf(main.index);

  Crown crown;
  Real zTop = 0.0;
  std::optional<Real> rBase;
  for (const auto i : members) {
    const Real z = heightAboveWall(view, geometry, view.x[i]);
    const Real r = radialDistance(view, geometry, view.x[i]);
    if (z > hf && z < baseTop && (!rBase || r > *rBase)) rBase = r;
    if (z > zMin && r > rMin) {
      zTop = crown.particles == 0 ? z : std::max(zTop, z);
      ++crown.particles;
    }
  }
  if (crown.particles == 0) return std::nullopt;

  // Second pass: the top band needs the top first.
  const Real topBand = zTop - (settings.crownTopBandFactor + kBandRoundOff) * geometry.dx;
  Real sumR = 0.0;
  std::size_t inBand = 0;
  for (const auto i : members) {
    const Real z = heightAboveWall(view, geometry, view.x[i]);
    if (z < topBand || z <= zMin) continue;
    const Real r = radialDistance(view, geometry, view.x[i]);
    if (r <= rMin) continue;
    sumR += r;
    ++inBand;
  }
  crown.height = zTop - hf;
  crown.topDiameter = 2.0 * sumR / static_cast<Real>(inBand);
  if (rBase) {
    crown.baseDiameter = 2.0 * *rBase;
    if (geometry.wetWall()) {
      if (const auto edge = lamellaEdgeRadius(view, members, geometry, settings, *rBase)) {
        crown.lamellaEdgeDiameter = 2.0 * *edge;
      }
    }
  }
  return crown;
}

}  // namespace sph::diagnostics
