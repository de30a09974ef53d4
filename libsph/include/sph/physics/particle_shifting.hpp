#pragma once
/// @file Particle shifting: a small position correction that keeps the particle distribution
/// regular.
#include <memory>

#include "sph/physics/term.hpp"

namespace sph::physics {

/// Particle shifting of Sun et al. (2017), δ⁺-SPH @cite Sun2017, eq. 8, a Fickian shift
/// (Lind et al. 2012 @cite Lind2012) that moves particles down the gradient of particle
/// concentration:
///   δr_a = −CFL · Ma · (2h)² Σ_b [1 + R (W_ab / W(Δx))ⁿ] ∇_a W_ab V_b,   R = 0.2, n = 4,
/// written with the step actually taken, CFL · Ma · (2h)² = 4 h U_max Δt. The shift of one
/// step is capped at 0.1 Δx (Sun et al. cap it in the same spirit).
///
/// Without it, weakly-compressible SPH lets particles string along the streamlines of
/// stagnation points (the Taylor–Green vortex loses half its energy in 0.2 s at Re = 100).
/// This version has no free-surface treatment: use it in confined flows only.
class Sun2017ParticleShifting {
 public:
  /// @param h smoothing length [m]; @param dx particle spacing [m]
  Sun2017ParticleShifting(const kernel::Kernel& kernel, Real dx);
  /// Fills shift[a] [m] for the fluid particles, for a step of Δt [s] at speed scale
  /// uMax [m/s].
  void computeShift(const PairContext& ctx, Real dt, Real uMax, std::span<Vec3> shift) const;

 private:
  Real m_h;
  Real m_dx;
  Real m_wDx;  // W(Δx)
};

/// Names of the particle-shifting models ("none" first).
std::vector<std::string> particleShiftingNames();

/// Builds the shifting model registered under `name`; nullptr for "none".
/// @throws ConfigError (path "/numerics/particle_shifting") for an unknown name.
std::unique_ptr<Sun2017ParticleShifting> makeParticleShifting(const std::string& name, const kernel::Kernel& kernel,
                                                              Real dx);

}  // namespace sph::physics
