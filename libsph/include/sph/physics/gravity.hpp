#pragma once
/// @file Uniform body force.
#include "sph/physics/term.hpp"

namespace sph::physics {

/// Uniform gravity g [m/s²] on every fluid particle.
class Gravity final : public AccelerationTerm {
 public:
  explicit Gravity(const Vec3& g) : m_g(g) {}
  std::string name() const override { return "gravity"; }
  void addAcceleration(const PairContext& ctx, std::span<Vec3> acc) const override;
  const Vec3& g() const { return m_g; }

 private:
  Vec3 m_g;
};

}  // namespace sph::physics
