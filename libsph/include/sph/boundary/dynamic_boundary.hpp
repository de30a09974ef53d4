#pragma once
/// @file Dynamic boundary particles.
#include "sph/boundary/wall_treatment.hpp"

namespace sph::boundary {

/// Dynamic boundary particles of Crespo, Gómez-Gesteira & Dalrymple (2007) @cite Crespo2007,
/// as in DualSPHysics: wall particles evolve their density with the continuity equation and
/// take their pressure from the EOS, so fluid approaching a wall compresses it and is pushed
/// back. Wall density is kept ≥ ρ0 (as DualSPHysics does) so a wall never attracts fluid.
/// The viscous term sees the prescribed wall velocity.
///
/// At the start of a run the wall densities are set from the adjacent fluid by the Adami
/// extrapolation (pressure plus the hydrostatic term), so walls under a column at
/// hydrostatic rest start in equilibrium with it instead of at ρ0, where the column would
/// first sink into them.
class DynamicBoundary final : public WallTreatment {
 public:
  DynamicBoundary(const physics::TaitEos& eos, const Vec3& gravity) : m_eos(eos), m_g(gravity) {}
  std::string name() const override { return "dynamic-boundary"; }
  bool evolvesWallDensity() const override { return true; }
  void update(const physics::PairContext& ctx, ParticleSet& particles,
              std::vector<Vec3>& wallVelocity) const override;
  void initialise(const physics::PairContext& ctx, ParticleSet& particles) const override;

 private:
  physics::TaitEos m_eos;
  Vec3 m_g;
};

}  // namespace sph::boundary
