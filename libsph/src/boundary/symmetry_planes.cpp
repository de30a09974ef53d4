#include "sph/boundary/symmetry_planes.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <string>

#include "sph/core/error.hpp"
#include "sph/neighbours/pair_loop.hpp"

namespace sph::boundary {
namespace {

std::string planePath(std::size_t k, const char* field) {
  return "/symmetry_planes/" + std::to_string(k) + "/" + field;
}

std::string num(Real v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Signed distance of x from plane `p` into the owned side [m] (≥ 0 on the owned side).
Real ownedDistance(const scenario::SymmetryPlane& p, const Vec3& x) {
  return static_cast<Real>(p.side) * (x[p.axis] - p.position);
}

// Image masks of one plane per axis at most, non-empty, in ascending order.
std::vector<std::uint32_t> imageMasks(const std::vector<scenario::SymmetryPlane>& planes) {
  std::vector<std::uint32_t> masks;
  const std::uint32_t all = 1u << planes.size();
  for (std::uint32_t mask = 1; mask < all; ++mask) {
    std::array<int, 3> perAxis{0, 0, 0};
    bool ok = true;
    for (std::size_t k = 0; k < planes.size(); ++k) {
      if ((mask >> k) & 1u) ok = ok && ++perAxis[static_cast<std::size_t>(planes[k].axis)] == 1;
    }
    if (ok) masks.push_back(mask);
  }
  return masks;
}

// Index of the first plane listed on each axis, or −1.
std::array<int, 3> firstPlanePerAxis(const std::vector<scenario::SymmetryPlane>& planes) {
  std::array<int, 3> first{-1, -1, -1};
  for (std::size_t k = planes.size(); k-- > 0;) first[static_cast<std::size_t>(planes[k].axis)] = static_cast<int>(k);
  return first;
}

}  // namespace

void removeFluidBehindPlanes(ParticleSet& particles, const std::vector<scenario::SymmetryPlane>& planes) {
  if (planes.empty()) return;
  if (particles.ghostCount() != 0) throw Error("removeFluidBehindPlanes: the set already has mirror ghosts");
  std::vector<Vec3> x, v, a;
  std::vector<Real> rho, p, m;
  std::vector<ParticleKind> kind;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> block;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    bool keep = true;
    if (particles.isFluid(i)) {
      for (const scenario::SymmetryPlane& plane : planes) keep = keep && ownedDistance(plane, particles.x()[i]) > 0.0;
    }
    if (!keep) continue;
    x.push_back(particles.x()[i]);
    v.push_back(particles.v()[i]);
    a.push_back(particles.a()[i]);
    rho.push_back(particles.rho()[i]);
    p.push_back(particles.p()[i]);
    m.push_back(particles.m()[i]);
    kind.push_back(particles.kind()[i]);
    id.push_back(static_cast<std::int64_t>(id.size()));
    block.push_back(particles.block()[i]);
  }
  particles.assign(std::move(x), std::move(v), std::move(a), std::move(rho), std::move(p), std::move(m),
                   std::move(kind), std::move(id), std::move(block));
}

SymmetryPlanes::SymmetryPlanes(std::vector<scenario::SymmetryPlane> planes, const Domain& domain, Real margin)
    : m_planes(std::move(planes)), m_margin(margin) {
  if (m_planes.size() > 6) throw ConfigError("/symmetry_planes", "at most 6 planes (two per axis), got " + std::to_string(m_planes.size()));
  static const char* kAxis[3] = {"x", "y", "z"};
  for (std::size_t k = 0; k < m_planes.size(); ++k) {
    const scenario::SymmetryPlane& p = m_planes[k];
    if (p.axis < 0 || p.axis >= domain.dims()) {
      throw ConfigError(planePath(k, "axis"), "must be an axis of the " + std::to_string(domain.dims()) +
                                                  "-D domain, got " + std::to_string(p.axis));
    }
    if (domain.periodic(p.axis)) {
      throw ConfigError(planePath(k, "axis"), std::string("must not be periodic: axis ") + kAxis[p.axis] +
                                                  " is periodic in /domain/periodic");
    }
    if (p.side != 1 && p.side != -1) {
      throw ConfigError(planePath(k, "side"), "must be +1 (liquid above) or -1 (below), got " + std::to_string(p.side));
    }
    const Real room = p.side > 0 ? p.position - domain.lo()[p.axis] : domain.hi()[p.axis] - p.position;
    if (!(room >= margin * (1.0 - 1e-9))) {
      throw ConfigError(planePath(k, "position"),
                        "must leave " + num(margin) + " m of domain on its mirrored side for the ghost layer (2 × "
                        "interaction radius + skin), got " + num(room) + " m at position " + num(p.position) + " m");
    }
    for (std::size_t q = 0; q < k; ++q) {
      const scenario::SymmetryPlane& o = m_planes[q];
      if (o.axis != p.axis) continue;
      if (o.side == p.side) {
        throw ConfigError(planePath(k, "side"), "must differ from that of plane " + std::to_string(q) +
                                                    " on the same axis (the liquid lies between two planes)");
      }
      const Real width = static_cast<Real>(p.side) * (o.position - p.position);
      if (!(width >= 2.0 * margin)) {
        throw ConfigError(planePath(k, "position"), "must leave ≥ " + num(2.0 * margin) +
                                                        " m of liquid region to plane " + std::to_string(q) +
                                                        " (2 × ghost margin), got " + num(width) + " m");
      }
    }
  }
}

Vec3 SymmetryPlanes::reflectPoint(const Vec3& x, std::uint32_t image) const {
  Vec3 y = x;
  for (std::size_t k = 0; k < m_planes.size(); ++k) {
    if ((image >> k) & 1u) y[m_planes[k].axis] = 2.0 * m_planes[k].position - y[m_planes[k].axis];
  }
  return y;
}

Vec3 SymmetryPlanes::reflectVector(const Vec3& v, std::uint32_t image) const {
  Vec3 w = v;
  for (std::size_t k = 0; k < m_planes.size(); ++k) {
    if ((image >> k) & 1u) w[m_planes[k].axis] = -w[m_planes[k].axis];
  }
  return w;
}

void SymmetryPlanes::reflectStrays(ParticleSet& particles) const {
  if (empty()) return;
  auto& x = particles.x();
  auto& v = particles.v();
  parallelFor(0, particles.ownedFluidCount(), [&](std::size_t i) {
    for (const scenario::SymmetryPlane& p : m_planes) {
      if (ownedDistance(p, x[i]) < 0.0) {
        x[i][p.axis] = 2.0 * p.position - x[i][p.axis];
        v[i][p.axis] = -v[i][p.axis];
      }
    }
  });
}

void SymmetryPlanes::rebuildGhosts(ParticleSet& particles) {
  if (empty()) return;
  particles.replaceGhosts({});
  const std::size_t owned = particles.ownedFluidCount();
  const auto& x = particles.x();
  m_source.clear();
  m_image.clear();
  for (const std::uint32_t mask : imageMasks(m_planes)) {
    for (std::size_t i = 0; i < owned; ++i) {
      bool near = true;
      for (std::size_t k = 0; k < m_planes.size() && near; ++k) {
        if ((mask >> k) & 1u) near = ownedDistance(m_planes[k], x[i]) < m_margin;
      }
      if (near) {
        m_source.push_back(static_cast<std::uint32_t>(i));
        m_image.push_back(mask);
      }
    }
  }
  particles.replaceGhosts(m_source);
  refresh(particles);
}

void SymmetryPlanes::refresh(ParticleSet& particles) const {
  if (empty()) return;
  const std::size_t first = particles.ownedFluidCount();
  auto& x = particles.x();
  auto& v = particles.v();
  auto& a = particles.a();
  auto& rho = particles.rho();
  auto& drho = particles.drho();
  auto& p = particles.p();
  parallelFor(0, m_source.size(), [&](std::size_t g) {
    const std::size_t s = m_source[g], i = first + g;
    x[i] = reflectPoint(x[s], m_image[g]);
    v[i] = reflectVector(v[s], m_image[g]);
    a[i] = reflectVector(a[s], m_image[g]);
    rho[i] = rho[s];
    drho[i] = drho[s];
    p[i] = p[s];
  });
}

void SymmetryPlanes::mirrorToGhosts(std::span<Vec3> field, std::size_t ownedFluidCount) const {
  parallelFor(0, m_source.size(), [&](std::size_t g) {
    field[ownedFluidCount + g] = reflectVector(field[m_source[g]], m_image[g]);
  });
}

void SymmetryPlanes::refreshAcceleration(ParticleSet& particles) const {
  if (empty()) return;
  const std::size_t first = particles.ownedFluidCount();
  auto& a = particles.a();
  parallelFor(0, m_source.size(), [&](std::size_t g) { a[first + g] = reflectVector(a[m_source[g]], m_image[g]); });
}

ParticleSet SymmetryPlanes::unfold(const ParticleSet& particles) const {
  const std::size_t owned = particles.ownedFluidCount();
  const auto& ids = particles.id();
  std::int64_t stride = 1;
  for (const std::int64_t q : ids) stride = std::max(stride, q + 1);
  const std::array<int, 3> first = firstPlanePerAxis(m_planes);
  std::uint32_t unfoldMask = 0;
  for (const int k : first) {
    if (k >= 0) unfoldMask |= 1u << static_cast<unsigned>(k);
  }
  // Every sub-mask of the first planes, the identity first.
  std::vector<std::uint32_t> images;
  for (std::uint32_t mask = 0; mask <= unfoldMask; ++mask) {
    if ((mask & ~unfoldMask) == 0) images.push_back(mask);
  }
  const std::size_t n = owned * images.size();
  std::vector<Vec3> x(n), v(n), a(n);
  std::vector<Real> rho(n), p(n), m(n);
  std::vector<ParticleKind> kind(n, ParticleKind::Fluid);
  std::vector<std::int64_t> id(n);
  std::vector<std::int32_t> block(n);
  for (std::size_t k = 0; k < images.size(); ++k) {
    for (std::size_t i = 0; i < owned; ++i) {
      const std::size_t j = k * owned + i;
      x[j] = reflectPoint(particles.x()[i], images[k]);
      v[j] = reflectVector(particles.v()[i], images[k]);
      a[j] = reflectVector(particles.a()[i], images[k]);
      rho[j] = particles.rho()[i];
      p[j] = particles.p()[i];
      m[j] = particles.m()[i];
      id[j] = ids[i] + static_cast<std::int64_t>(k) * stride;
      block[j] = particles.block()[i];
    }
  }
  ParticleSet out;
  out.assign(std::move(x), std::move(v), std::move(a), std::move(rho), std::move(p), std::move(m), std::move(kind),
             std::move(id), std::move(block));
  return out;
}

Domain SymmetryPlanes::unfoldedDomain(const Domain& domain) const {
  Vec3 lo = domain.lo(), hi = domain.hi();
  std::array<bool, 3> periodic{domain.periodic(0), domain.periodic(1), domain.periodic(2)};
  std::array<bool, 3> open = domain.openHiSides();
  const std::array<int, 3> first = firstPlanePerAxis(m_planes);
  for (int axis = 0; axis < 3; ++axis) {
    const int k = first[static_cast<std::size_t>(axis)];
    if (k < 0) continue;
    const scenario::SymmetryPlane& p = m_planes[static_cast<std::size_t>(k)];
    const scenario::SymmetryPlane* other = nullptr;
    for (const scenario::SymmetryPlane& q : m_planes) {
      if (q.axis == axis && &q != &p) other = &q;
    }
    // The far end of the owned region: the other plane, or the domain's boundary.
    const Real far = other ? other->position : (p.side > 0 ? hi[axis] : lo[axis]);
    const Real mirrored = 2.0 * p.position - far;
    lo[axis] = std::min(far, mirrored);
    hi[axis] = std::max(far, mirrored);
    periodic[static_cast<std::size_t>(axis)] = other != nullptr;
    open[static_cast<std::size_t>(axis)] = false;  // the unfolded box has both ends mirrored: one open side has no image
  }
  return Domain(lo, hi, periodic, domain.dimension(), open);
}

}  // namespace sph::boundary
