#pragma once
/// @file Plain descriptions of the initial geometry: fluid blocks, walls, the domain.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sph/core/types.hpp"

namespace sph::scenario {

/// Shape of a fluid block.
enum class FluidShape { Box, Sphere, Disc };

/// One block of fluid particles on a lattice of the case's spacing.
struct FluidBlock {
  FluidShape shape = FluidShape::Box;
  Vec3 min = Vec3::Zero();     ///< box lower corner [m]
  Vec3 max = Vec3::Zero();     ///< box upper corner [m]
  Vec3 center = Vec3::Zero();  ///< sphere/disc centre [m]
  Real radius = 0.0;           ///< sphere/disc radius [m]
  Vec3 velocity = Vec3::Zero();  ///< initial uniform velocity [m/s]
  /// Keep only the part above this height (z in 3-D, y in 2-D) [m]: a cap on a wall.
  std::optional<Real> cutBelow;
  /// Start from hydrostatic density (Tait EOS inverted for ρ0 |g| (top − z)), with the free
  /// surface at the block's top (max z in 3-D, max y in 2-D). Otherwise ρ = ρ0.
  bool hydrostatic = false;
};

/// Shape of a wall block.
enum class WallShape {
  Tank,  ///< layers of wall particles around the interior box [min, max]
  Box    ///< a solid box [min, max] filled with wall particles (obstacle, floor slab)
};

/// One block of fixed wall particles.
struct WallBlock {
  WallShape shape = WallShape::Tank;
  Vec3 min = Vec3::Zero();  ///< [m]
  Vec3 max = Vec3::Zero();  ///< [m]
  /// Tank only: faces that carry walls, order −x, +x, −y, +y, −z, +z (2-D: −y is the floor
  /// and +y the lid). Faces along periodic axes are ignored.
  std::array<bool, 6> faces{true, true, true, true, true, false};
  /// Static contact angle θ the liquid makes with this wall [rad], in (0, π); required when
  /// the liquid has surface tension. Turned into the adhesion ratio λ by the calibration.
  std::optional<Real> contactAngle;
  /// Calibration runs only (not part of the case format): the adhesion ratio λ = s_lw/s_ll
  /// itself, bypassing the contact-angle calibration.
  std::optional<Real> wallRatioOverride;
};

/// The computational domain. Particles must stay inside on non-periodic axes; on periodic
/// axes positions wrap and pairs interact through the minimum image.
struct DomainConfig {
  Vec3 min = Vec3::Zero();  ///< [m]
  Vec3 max = Vec3::Zero();  ///< [m]
  std::array<bool, 3> periodic{false, false, false};
  /// Open upper sides: particles may pass x[k] = max[k] and the flow goes on (sph::Domain);
  /// an impact's sky. Not on a periodic axis.
  std::array<bool, 3> openMax{false, false, false};
};

/// A mirror plane x[axis] = position. The simulated liquid lies on the side `side` of it
/// (+1: coordinates ≥ position, −1: ≤ position); the other side holds its mirror image
/// (boundary/symmetry_planes.hpp), so the flow is exactly symmetric about the plane.
struct SymmetryPlane {
  int axis = 0;         ///< 0 = x, 1 = y, 2 = z
  Real position = 0.0;  ///< [m]
  int side = +1;        ///< +1 or −1
};

/// Everything needed to lay down the initial particles.
struct GeometryConfig {
  DomainConfig domain;
  std::vector<FluidBlock> fluid;
  std::vector<WallBlock> walls;
  /// Mirror planes (none: the whole flow is simulated).
  std::vector<SymmetryPlane> symmetryPlanes;
};

}  // namespace sph::scenario
