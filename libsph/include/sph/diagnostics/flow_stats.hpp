#pragma once
/// @file Whole-flow numbers from one particle snapshot (pure functions).
#include "sph/particles/particle_set.hpp"

namespace sph::diagnostics {

/// Bulk quantities of the fluid particles.
struct FlowStats {
  std::size_t fluidParticles = 0;
  Real fluidMass = 0.0;          ///< Σ m [kg]
  Vec3 momentum = Vec3::Zero();  ///< Σ m u [kg m/s]
  Real kineticEnergy = 0.0;      ///< Σ ½ m |u|² [J]
  Real maxSpeed = 0.0;           ///< max |u| [m/s]
  Real maxDensityError = 0.0;    ///< max |ρ/ρ0 − 1| [-]
};

/// Computes FlowStats of the fluid particles; `rho0` [kg/m³] is the reference density.
FlowStats flowStats(const ParticleSet& particles, Real rho0);

}  // namespace sph::diagnostics
