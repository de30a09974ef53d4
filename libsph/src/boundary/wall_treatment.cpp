#include "sph/boundary/wall_treatment.hpp"

#include "sph/boundary/adami_wall.hpp"
#include "sph/boundary/dynamic_boundary.hpp"
#include "sph/core/error.hpp"

namespace sph::boundary {

std::vector<std::string> wallTreatmentNames() { return {"adami-2012", "dynamic-boundary"}; }

std::unique_ptr<WallTreatment> makeWallTreatment(const std::string& name, const physics::TaitEos& eos,
                                                 const Vec3& gravity) {
  if (name == "adami-2012") return std::make_unique<AdamiWall>(eos, gravity);
  if (name == "dynamic-boundary") return std::make_unique<DynamicBoundary>(eos, gravity);
  std::string known;
  for (const auto& n : wallTreatmentNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("/numerics/wall_treatment", "unknown wall treatment \"" + name + "\"; known: " + known);
}

}  // namespace sph::boundary
