#pragma once
/// @file Dynamic boundary particles.
#include "sph/boundary/wall_treatment.hpp"

namespace sph::boundary {

/// Dynamic boundary particles of Crespo, Gómez-Gesteira & Dalrymple (2007) @cite Crespo2007,
/// as in DualSPHysics: wall particles evolve their density with the continuity equation and
/// take their pressure from the EOS, so fluid approaching a wall compresses it and is pushed
/// back. Wall density is kept ≥ ρ0 (as DualSPHysics does) so a wall never attracts fluid.
/// The viscous term sees the prescribed wall velocity.
class DynamicBoundary final : public WallTreatment {
 public:
  explicit DynamicBoundary(const physics::TaitEos& eos) : m_eos(eos) {}
  std::string name() const override { return "dynamic-boundary"; }
  bool evolvesWallDensity() const override { return true; }
  void update(const physics::PairContext& ctx, ParticleSet& particles,
              std::vector<Vec3>& wallVelocity) const override;

 private:
  physics::TaitEos m_eos;
};

}  // namespace sph::boundary
