#pragma once
/// @file Lattice samplers: the initial particle positions of boxes, spheres and discs.
#include <vector>

#include "sph/core/types.hpp"

namespace sph::lattice {

/// Points of a square (2-D) or cubic (3-D) lattice of spacing `dx` [m] whose cells fill the
/// box [lo, hi]: points at lo + (i + ½) dx. In 2-D the z range is ignored and z = 0.
std::vector<Vec3> box(const Vec3& lo, const Vec3& hi, Real dx, Dimension dim);

/// Lattice points (cell centres of a lattice aligned on `center` ± ½dx) inside the sphere
/// |x − c| ≤ r [m] (3-D).
std::vector<Vec3> sphere(const Vec3& center, Real radius, Real dx);

/// Lattice points inside the disc |x − c| ≤ r in the x–y plane (2-D, z = 0).
std::vector<Vec3> disc(const Vec3& center, Real radius, Real dx);

/// Lattice points in the shell between the box [lo, hi] and the same box grown by `thickness`
/// on the faces flagged in `faces` (order: −x, +x, −y, +y, −z, +z). Used for tank walls; the
/// lattice continues the interior lattice of box(lo, hi, dx). In 2-D the z faces are ignored.
std::vector<Vec3> shell(const Vec3& lo, const Vec3& hi, Real thickness, Real dx, Dimension dim,
                        const bool faces[6]);

}  // namespace sph::lattice
