#pragma once
/// @file Scalar and vector types of the solver. SI units everywhere.
#include <Eigen/Core>
#include <cstdint>

namespace sph {

/// Floating-point type of every physical quantity (double: the accuracy tests are set for it).
using Real = double;
/// Position, velocity, acceleration [m, m/s, m/s²]. 2-D runs keep the z component at 0.
using Vec3 = Eigen::Matrix<Real, 3, 1>;
/// Integer 3-vector (cell coordinates, lattice counts).
using Int3 = Eigen::Matrix<int, 3, 1>;

/// Spatial dimension of a run: 2 (x–y plane) or 3.
enum class Dimension : int { Two = 2, Three = 3 };

inline constexpr Real kPi = 3.14159265358979323846;

inline int toInt(Dimension d) { return static_cast<int>(d); }

}  // namespace sph
