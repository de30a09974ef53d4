#include "sph/diagnostics/liquid_bodies.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>

#include "sph/core/error.hpp"

namespace sph::diagnostics {

namespace {

constexpr std::int64_t kMaxCells = (std::int64_t{1} << 21) - 2;  // per axis, so keys fit 3 × 21 bits

/// The hashed cell grid: cell size ≥ ℓ per axis, wrapped on periodic axes.
struct CellGrid {
  int dims = 3;
  std::array<bool, 3> periodic{false, false, false};
  std::array<std::int64_t, 3> cells{1, 1, 1};  // number of cells on periodic axes
  Vec3 lo = Vec3::Zero();
  Vec3 size = Vec3::Ones();

  std::array<std::int64_t, 3> coord(const Vec3& x) const {
    std::array<std::int64_t, 3> c{0, 0, 0};
    for (int k = 0; k < dims; ++k) {
      auto ck = static_cast<std::int64_t>(std::floor((x[k] - lo[k]) / size[k]));
      if (periodic[static_cast<std::size_t>(k)]) {
        const std::int64_t n = cells[static_cast<std::size_t>(k)];
        ck = ((ck % n) + n) % n;
      }
      c[static_cast<std::size_t>(k)] = ck;
    }
    return c;
  }

  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    return static_cast<std::uint64_t>(c[0]) | static_cast<std::uint64_t>(c[1]) << 21 |
           static_cast<std::uint64_t>(c[2]) << 42;
  }
};

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t a) {
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];  // path halving
    a = parent[a];
  }
  return a;
}

void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a == b) return;
  // The smaller index becomes the root, so every root is its component's lowest index.
  if (a < b) parent[b] = a;
  else parent[a] = b;
}

}  // namespace

LiquidBodies findLiquidBodies(const SnapshotView& view, Real linkLength) {
  if (!(linkLength > 0.0) || !std::isfinite(linkLength)) {
    std::ostringstream s;
    s << "must be > 0 and finite [m], got " << linkLength;
    throw ConfigError("/outcomes/link_length", s.str());
  }
  view.validate();
  const std::size_t n = view.size();
  if (n >= std::numeric_limits<std::uint32_t>::max()) {
    throw ConfigError("/snapshot/x", "too many particles for 32-bit indices: " + std::to_string(n));
  }

  LiquidBodies out;
  out.linkLength = linkLength;
  out.bodyOf.assign(n, LiquidBodies::kNotLiquid);

  std::vector<std::uint32_t> liquid;
  liquid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (view.isLiquid(i)) liquid.push_back(static_cast<std::uint32_t>(i));
  }
  out.memberOffsets.assign(1, 0);
  if (liquid.empty()) return out;

  // Grid: open axes start at the liquid's lower corner with cells of size ℓ; periodic axes
  // split the box length into floor(L/ℓ) cells (≥ ℓ each) and wrap.
  CellGrid grid;
  grid.dims = view.dims();
  Vec3 lo = view.x[liquid.front()];
  Vec3 hi = lo;
  for (const auto i : liquid) {
    lo = lo.cwiseMin(view.x[i]);
    hi = hi.cwiseMax(view.x[i]);
  }
  for (int k = 0; k < grid.dims; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const bool periodic = view.domain != nullptr && view.domain->periodic(k);
    grid.periodic[ku] = periodic;
    if (periodic) {
      const Real length = view.domain->length()[k];
      const auto cells = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(length / linkLength)));
      if (cells > kMaxCells) {
        throw ConfigError("/outcomes/link_length", "periodic axis holds more than 2^21 link lengths");
      }
      grid.cells[ku] = cells;
      grid.lo[k] = view.domain->lo()[k];
      grid.size[k] = length / static_cast<Real>(cells);
    } else {
      if ((hi[k] - lo[k]) / linkLength >= static_cast<Real>(kMaxCells)) {
        std::ostringstream s;
        s << "the liquid spans " << hi[k] - lo[k] << " m on axis " << k << ", more than 2^21 link lengths ("
          << linkLength << " m); a particle has probably left the flow";
        throw ConfigError("/snapshot/x", s.str());
      }
      grid.lo[k] = lo[k];
      grid.size[k] = linkLength;
    }
  }

  // Bin the liquid particles: cell id per distinct key, then a counting sort by cell.
  const std::size_t nl = liquid.size();
  std::unordered_map<std::uint64_t, std::uint32_t> cellIndex;
  cellIndex.reserve(nl);
  std::vector<std::uint32_t> cellOf(nl);
  std::vector<std::array<std::int64_t, 3>> cellCoord;
  for (std::size_t a = 0; a < nl; ++a) {
    const auto c = grid.coord(view.x[liquid[a]]);
    const auto [it, inserted] = cellIndex.try_emplace(CellGrid::key(c), static_cast<std::uint32_t>(cellCoord.size()));
    if (inserted) cellCoord.push_back(c);
    cellOf[a] = it->second;
  }
  const std::size_t cellCount = cellCoord.size();
  std::vector<std::size_t> cellStart(cellCount + 1, 0);
  for (std::size_t a = 0; a < nl; ++a) ++cellStart[cellOf[a] + 1];
  for (std::size_t c = 0; c < cellCount; ++c) cellStart[c + 1] += cellStart[c];
  std::vector<std::uint32_t> sorted(nl);  // liquid-local indices, ascending inside a cell
  {
    std::vector<std::size_t> fill(cellStart.begin(), cellStart.end() - 1);
    for (std::size_t a = 0; a < nl; ++a) sorted[fill[cellOf[a]]++] = static_cast<std::uint32_t>(a);
  }

  // Union–find over the links. Each cell scans the 3^d cells around it; a pair is handled
  // from its lower-index particle only.
  std::vector<std::uint32_t> parent(nl);
  for (std::size_t a = 0; a < nl; ++a) parent[a] = static_cast<std::uint32_t>(a);
  const Real link2 = linkLength * linkLength;
  const int zReach = grid.dims == 3 ? 1 : 0;  // 2-D: one layer of cells
  for (std::size_t c = 0; c < cellCount; ++c) {
    const auto& base = cellCoord[c];
    for (int oz = -zReach; oz <= zReach; ++oz) {
      for (int oy = -1; oy <= 1; ++oy) {
        for (int ox = -1; ox <= 1; ++ox) {
          std::array<std::int64_t, 3> nc{base[0] + ox, base[1] + oy, base[2] + oz};
          bool outside = false;
          for (std::size_t k = 0; k < 3; ++k) {
            if (grid.periodic[k]) nc[k] = ((nc[k] % grid.cells[k]) + grid.cells[k]) % grid.cells[k];
            else if (nc[k] < 0) outside = true;
          }
          if (outside) continue;
          const auto it = cellIndex.find(CellGrid::key(nc));
          if (it == cellIndex.end()) continue;
          const std::size_t other = it->second;
          for (std::size_t s = cellStart[c]; s < cellStart[c + 1]; ++s) {
            const std::uint32_t a = sorted[s];
            const Vec3& xa = view.x[liquid[a]];
            for (std::size_t t = cellStart[other]; t < cellStart[other + 1]; ++t) {
              const std::uint32_t b = sorted[t];
              if (b <= a) continue;
              if (view.separation(xa, view.x[liquid[b]]).squaredNorm() < link2) unite(parent, a, b);
            }
          }
        }
      }
    }
  }

  // Number the bodies by their lowest particle index (each root is that index).
  std::vector<std::uint32_t> label(nl, LiquidBodies::kNotLiquid);
  std::size_t bodyCount = 0;
  for (std::size_t a = 0; a < nl; ++a) {
    const std::uint32_t r = findRoot(parent, static_cast<std::uint32_t>(a));
    if (label[r] == LiquidBodies::kNotLiquid) label[r] = static_cast<std::uint32_t>(bodyCount++);
    out.bodyOf[liquid[a]] = label[r];
  }

  // Members in CSR form, ascending particle index inside each body.
  out.memberOffsets.assign(bodyCount + 1, 0);
  for (const auto i : liquid) ++out.memberOffsets[out.bodyOf[i] + 1];
  for (std::size_t b = 0; b < bodyCount; ++b) out.memberOffsets[b + 1] += out.memberOffsets[b];
  out.members.resize(nl);
  {
    std::vector<std::size_t> fill(out.memberOffsets.begin(), out.memberOffsets.end() - 1);
    for (const auto i : liquid) out.members[fill[out.bodyOf[i]]++] = i;
  }

  // Body properties. Positions are unwrapped around the body's first particle so a body
  // straddling a periodic boundary gets the right centre of mass.
  const bool wraps = view.domain != nullptr && view.domain->anyPeriodic();
  const int vert = view.vertical();
  out.bodies.resize(bodyCount);
  for (std::size_t b = 0; b < bodyCount; ++b) {
    LiquidBody& body = out.bodies[b];
    const auto mem = out.membersOf(b);
    const Vec3 ref = view.x[mem.front()];
    Vec3 moment = Vec3::Zero();
    Vec3 momentum = Vec3::Zero();
    body.minVertical = ref[vert];
    body.maxVertical = ref[vert];
    for (const auto i : mem) {
      const Real mi = view.m[i];
      body.particles += 1;
      body.mass += mi;
      if (view.originOf(i) == LiquidOrigin::Film) body.filmMass += mi;
      else body.dropMass += mi;
      body.volume += mi / view.rho[i];
      moment += mi * view.separation(view.x[i], ref);
      momentum += mi * view.v[i];
      body.minVertical = std::min(body.minVertical, view.x[i][vert]);
      body.maxVertical = std::max(body.maxVertical, view.x[i][vert]);
    }
    body.centroid = ref + moment / body.mass;
    if (wraps) view.domain->wrap(body.centroid);
    body.velocity = momentum / body.mass;
  }
  return out;
}

std::optional<MainBody> findMainBody(const LiquidBodies& bodies, Real wallHeight, Real touchDistance) {
  if (bodies.bodies.empty()) return std::nullopt;
  std::optional<std::size_t> best;
  for (std::size_t b = 0; b < bodies.count(); ++b) {
    if (bodies.bodies[b].minVertical - wallHeight > touchDistance) continue;
    if (!best || bodies.bodies[b].mass > bodies.bodies[*best].mass) best = b;
  }
  if (best) return MainBody{*best, true};
  std::size_t heaviest = 0;
  for (std::size_t b = 1; b < bodies.count(); ++b) {
    if (bodies.bodies[b].mass > bodies.bodies[heaviest].mass) heaviest = b;
  }
  return MainBody{heaviest, false};
}

namespace {
Real wallTouchDistance(const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  return (settings.wallContactFactor + kBandRoundOff) * geometry.dx;
}
}  // namespace

std::optional<MainBody> findMainBody(const LiquidBodies& bodies, const ImpactGeometry& geometry,
                                     const OutcomeSettings& settings) {
  return findMainBody(bodies, geometry.wallHeight, wallTouchDistance(geometry, settings));
}

bool touchesWall(const LiquidBody& body, const ImpactGeometry& geometry, const OutcomeSettings& settings) {
  return body.minVertical - geometry.wallHeight <= wallTouchDistance(geometry, settings);
}

}  // namespace sph::diagnostics
