#pragma once
/// @file Kick–drift–kick (Störmer–Verlet) time integration with the density drifted
/// together with the positions.
#include <vector>

#include "sph/particles/particle_set.hpp"

namespace sph::integrator {

/// The right-hand side the integrator advances; implemented by the simulation.
class RateModel {
 public:
  virtual ~RateModel() = default;
  /// Fills drho for every particle whose density evolves, at the current positions and
  /// velocities.
  virtual void computeDensityRate(ParticleSet& particles) = 0;
  /// After positions and densities moved: wrap/check positions, update neighbours, EOS, walls.
  virtual void afterDrift(ParticleSet& particles) = 0;
  /// Fills the fluid accelerations a at the current state.
  virtual void computeAcceleration(ParticleSet& particles) = 0;
  /// Number of particles whose density evolves ([0, n): fluid, or fluid + walls).
  virtual std::size_t evolvingDensityCount(const ParticleSet& particles) const = 0;
  /// Optional position correction δr [m] for a step of dt, added to the drift of each fluid
  /// particle (particle shifting). Returns false (and leaves `shift` alone) when there is none.
  virtual bool computeShift(const ParticleSet& particles, Real dt, std::vector<Vec3>& shift) = 0;
};

/// Störmer–Verlet, second order and symplectic for the conservative part (sph-method.md §7,
/// §4a): kick u by Δt/2 with a^n; evaluate dρ/dt at (x^n, u^{n+½}); drift x and ρ by Δt;
/// evaluate a^{n+1}; kick u by Δt/2. Kicking ρ like a velocity instead was found unstable.
/// The viscous force at n+1 uses u^{n+½} (first order in the viscous term only). A
/// particle-shifting correction, when the model has one, is evaluated at x^n and added to
/// the drift, so every later evaluation of the step sees the final positions.
class KickDriftKick {
 public:
  /// Advances fluid particles (and evolving wall densities) by dt [s]. Requires a to hold
  /// the acceleration of the current state.
  void step(ParticleSet& particles, Real dt, RateModel& model);

 private:
  std::vector<Vec3> m_shift;  // per-step scratch for the particle-shifting correction
};

}  // namespace sph::integrator
