#pragma once
/// @file The interfaces every physics term implements: set up once, then accumulate into
/// per-particle arrays each step (one virtual call per term per step; the pair loop inside
/// is a template on the kernel).
#include <span>
#include <string>
#include <vector>

#include "sph/kernel/kernel.hpp"
#include "sph/neighbours/domain.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/particle_set.hpp"

namespace sph::boundary {
class SymmetryPlanes;
}

namespace sph::physics {

/// What a term sees during one evaluation. `wallVelocity[w]` is the velocity a wall
/// particle (index fluidCount + w) presents to the viscous term: the prescribed wall velocity
/// or, with the Adami wall, the extrapolated no-slip velocity.
struct PairContext {
  const ParticleSet& particles;
  /// Candidates within the kernel support + skin: every kernel term reads these.
  const NeighbourList& neighbours;
  /// Candidates within the pair-force range H + skin (the Tartakovsky–Meakin force); the same
  /// object as `neighbours` when H does not exceed the kernel support.
  const NeighbourList& pairForceNeighbours;
  const Domain& domain;
  const kernel::Kernel& kernel;
  std::span<const Vec3> wallVelocity;
  /// The run's mirror planes (null or empty without), for a term whose per-particle scratch
  /// its ghosts must see (a ghost has no neighbour row of its own).
  const boundary::SymmetryPlanes* symmetry = nullptr;

  /// Velocity of particle j as the viscous term sees it [m/s].
  const Vec3& viscousVelocity(std::size_t j) const {
    return j < particles.fluidCount() ? particles.v()[j] : wallVelocity[j - particles.fluidCount()];
  }
};

/// A contribution to dρ/dt [kg/(m³ s)].
class DensityRateTerm {
 public:
  virtual ~DensityRateTerm() = default;
  /// Registry key of the term (e.g. "continuity").
  virtual std::string name() const = 0;
  /// Adds this term's dρ/dt to `drho` for particles [0, count).
  virtual void addDensityRate(const PairContext& ctx, std::size_t count, std::span<Real> drho) const = 0;
};

/// A contribution to the acceleration of fluid particles [m/s²].
class AccelerationTerm {
 public:
  virtual ~AccelerationTerm() = default;
  virtual std::string name() const = 0;
  /// Adds this term's acceleration to `acc` for the fluid particles.
  virtual void addAcceleration(const PairContext& ctx, std::span<Vec3> acc) const = 0;
};

}  // namespace sph::physics
