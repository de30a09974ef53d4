#include "sph/particles/lattice.hpp"

#include <cmath>

namespace sph::lattice {
namespace {

// Number of lattice cells of size dx that fit in a length L, robust to round-off
// (L = 0.1, dx = 0.01 gives 10, not 9).
long cellsIn(Real length, Real dx) { return std::max(0L, std::lround(std::floor(length / dx + 1e-9))); }

}  // namespace

std::vector<Vec3> box(const Vec3& lo, const Vec3& hi, Real dx, Dimension dim) {
  const long nx = cellsIn(hi.x() - lo.x(), dx);
  const long ny = cellsIn(hi.y() - lo.y(), dx);
  const long nz = dim == Dimension::Three ? cellsIn(hi.z() - lo.z(), dx) : 1;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(nx * ny * nz));
  for (long k = 0; k < nz; ++k) {
    for (long j = 0; j < ny; ++j) {
      for (long i = 0; i < nx; ++i) {
        const Real z = dim == Dimension::Three ? lo.z() + (static_cast<Real>(k) + 0.5) * dx : 0.0;
        points.emplace_back(lo.x() + (static_cast<Real>(i) + 0.5) * dx,
                            lo.y() + (static_cast<Real>(j) + 0.5) * dx, z);
      }
    }
  }
  return points;
}

std::vector<Vec3> sphere(const Vec3& center, Real radius, Real dx) {
  const long n = static_cast<long>(std::ceil(radius / dx)) + 1;
  std::vector<Vec3> points;
  for (long k = -n; k < n; ++k) {
    for (long j = -n; j < n; ++j) {
      for (long i = -n; i < n; ++i) {
        const Vec3 p = center + dx * Vec3(static_cast<Real>(i) + 0.5, static_cast<Real>(j) + 0.5,
                                          static_cast<Real>(k) + 0.5);
        if ((p - center).norm() <= radius) points.push_back(p);
      }
    }
  }
  return points;
}

std::vector<Vec3> disc(const Vec3& center, Real radius, Real dx) {
  const long n = static_cast<long>(std::ceil(radius / dx)) + 1;
  std::vector<Vec3> points;
  for (long j = -n; j < n; ++j) {
    for (long i = -n; i < n; ++i) {
      const Vec3 p(center.x() + dx * (static_cast<Real>(i) + 0.5),
                   center.y() + dx * (static_cast<Real>(j) + 0.5), 0.0);
      if ((p - Vec3(center.x(), center.y(), 0.0)).norm() <= radius) points.push_back(p);
    }
  }
  return points;
}

std::vector<Vec3> shell(const Vec3& lo, const Vec3& hi, Real thickness, Real dx, Dimension dim,
                        const bool faces[6]) {
  const int dims = toInt(dim);
  const long layers = static_cast<long>(std::ceil(thickness / dx - 1e-9));
  Vec3 glo = lo, ghi = hi;
  for (int d = 0; d < dims; ++d) {
    if (faces[2 * d]) glo[d] -= static_cast<Real>(layers) * dx;
    if (faces[2 * d + 1]) ghi[d] += static_cast<Real>(layers) * dx;
  }
  std::vector<Vec3> points;
  for (const Vec3& p : box(glo, ghi, dx, dim)) {
    bool inside = true;
    for (int d = 0; d < dims; ++d) inside = inside && p[d] > lo[d] && p[d] < hi[d];
    if (!inside) points.push_back(p);
  }
  return points;
}

}  // namespace sph::lattice
