#pragma once
/// @file Lays down the initial particles of a geometry.
#include "sph/particles/particle_set.hpp"
#include "sph/physics/tait_eos.hpp"
#include "sph/scenario/geometry.hpp"

namespace sph::scenario {

/// How to discretise a geometry.
struct LatticeSpec {
  Dimension dimension = Dimension::Three;
  Real spacing = 0.0;        ///< Δx [m]
  Real wallThickness = 0.0;  ///< depth of tank walls [m] (≥ kernel support)
};

/// Fluid blocks and walls on a lattice of spacing Δx, mass ρ0 Δx^d each (sph-method.md §8).
/// Fluid particles inside a solid wall box are dropped; hydrostatic blocks get the Tait
/// density of p = ρ0 |g| (top − height). Checks that every particle lies in the domain.
/// @throws ConfigError naming the block (e.g. "/walls/0") when a block leaves the domain,
///   or "/fluid_blocks" when no fluid particle results.
ParticleSet buildParticles(const GeometryConfig& geometry, const LatticeSpec& lattice,
                           const physics::TaitEos& eos, const Vec3& gravity);

}  // namespace sph::scenario
