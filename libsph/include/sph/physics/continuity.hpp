#pragma once
/// @file Continuity equation.
#include "sph/physics/term.hpp"

namespace sph::physics {

/// Continuity equation, Yang, Dai & Kong (2017) eq. 5 @cite Yang2017 (Monaghan 1992
/// @cite Monaghan1992): dρ_a/dt = Σ_b m_b (u_a − u_b)·∇_a W_ab, summed over fluid and wall
/// neighbours (walls contribute with their prescribed velocity).
class Continuity final : public DensityRateTerm {
 public:
  std::string name() const override { return "continuity"; }
  void addDensityRate(const PairContext& ctx, std::size_t count, std::span<Real> drho) const override;
};

}  // namespace sph::physics
