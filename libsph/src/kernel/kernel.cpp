#include "sph/kernel/kernel.hpp"

#include <cmath>

#include "sph/core/error.hpp"

namespace sph::kernel {

std::vector<std::string> kernelNames() { return {CubicSpline::kName, WendlandC2::kName}; }

Kernel makeKernel(const std::string& name, Real h, Dimension dim) {
  if (!(std::isfinite(h) && h > 0.0)) {
    throw ConfigError("kernel", "smoothing length must be finite and > 0 [m], got " +
                                    std::to_string(h));
  }
  if (name == CubicSpline::kName) return CubicSpline{h, dim};
  if (name == WendlandC2::kName) return WendlandC2{h, dim};
  std::string known;
  for (const auto& n : kernelNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("kernel", "unknown kernel \"" + name + "\"; known: " + known);
}

}  // namespace sph::kernel
