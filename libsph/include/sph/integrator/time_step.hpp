#pragma once
/// @file The stable time-step limits of weakly-compressible SPH.
#include <limits>

#include "sph/particles/particle_set.hpp"

namespace sph::integrator {

/// Inputs of the Δt limits (sph-method.md §7).
struct TimeStepParameters {
  Real h = 0.0;            ///< smoothing length [m]
  Real c0 = 0.0;           ///< sound speed [m/s]
  Real rho0 = 0.0;         ///< reference density [kg/m³]
  Real mu = 0.0;           ///< dynamic viscosity [Pa s]
  Real cfl = 0.2;          ///< acoustic Courant number C_a [-]
  Real sigma = 0.0;        ///< surface tension σ [N/m]; 0 = no capillary limit
};

/// Each limit [s] and the one that applies.
struct TimeStepLimits {
  Real acoustic = std::numeric_limits<Real>::infinity();  ///< C_a h/(c0 + |u|max)
  Real viscous = std::numeric_limits<Real>::infinity();   ///< 0.125 h² ρ0/μ
  Real force = std::numeric_limits<Real>::infinity();     ///< 0.25 √(h/|a|max)
  Real capillary = std::numeric_limits<Real>::infinity(); ///< 0.25 √(ρ0 h³/(2πσ))
  Real maxSpeed = 0.0;  ///< the |u|max the limits were computed with [m/s]
  Real dt() const;
  /// Name of the binding limit ("acoustic", "viscous", "force", "capillary").
  const char* binding() const;
};

/// Δt limits of Monaghan (1992) and Morris, Fox & Zhu (1997) @cite Morris1997 from the
/// fluid particles' current speeds and accelerations, and the capillary limit of Brackbill,
/// Kothe & Zemach (1992) when σ > 0 (sph-method.md §7).
TimeStepLimits timeStepLimits(const ParticleSet& particles, const TimeStepParameters& params);

}  // namespace sph::integrator
