#include "sph/kernel/lattice_sums.hpp"

#include <cmath>
#include <vector>

namespace sph::kernel {

LatticeSums latticeSums(const Kernel& k, Dimension dim, bool onLatticeOnly) {
  const bool threeD = dim == Dimension::Three;
  const int reach = static_cast<int>(std::ceil(supportRadius(k))) + 1;
  const int kz = threeD ? reach : 0;
  const Real h = smoothingLength(k);
  std::vector<Vec3> probes{Vec3(0, 0, 0)};
  if (!onLatticeOnly) probes.insert(probes.end(), {Vec3(0.31, 0.17, 0.43), Vec3(0.5, 0.5, 0.5), Vec3(0.25, 0, 0)});
  LatticeSums worst;
  for (const Vec3& offset : probes) {
    Real sum = 0.0;
    Vec3 grad = Vec3::Zero();
    std::visit(
        [&](const auto& W) {
          for (int i = -reach; i <= reach; ++i)
            for (int j = -reach; j <= reach; ++j)
              for (int l = -kz; l <= kz; ++l) {
                const Vec3 xab(offset.x() - i, offset.y() - j, threeD ? offset.z() - l : 0.0);
                const Real r = xab.norm();
                sum += W.W(r);
                grad += W.gradFactor(r) * xab;
              }
        },
        k);
    worst.sum = std::max(worst.sum, std::abs(sum - 1.0));
    worst.gradient = std::max(worst.gradient, h * grad.norm());
  }
  return worst;
}

}  // namespace sph::kernel
