#pragma once
/// @file The kernel registry: every kernel the solver offers, chosen by name.
#include <string>
#include <variant>
#include <vector>

#include "sph/kernel/cubic_spline.hpp"
#include "sph/kernel/wendland_c2.hpp"

namespace sph::kernel {

/// Any kernel. Pair loops `std::visit` it once per pass, so the kernel is a template
/// parameter inside the loop (no virtual call per pair).
using Kernel = std::variant<CubicSpline, WendlandC2>;

/// Builds the kernel registered under `name` ("cubic-spline", "wendland-c2").
/// @throws ConfigError (path "kernel") for an unknown name or h ≤ 0.
Kernel makeKernel(const std::string& name, Real h, Dimension dim);

/// Names accepted by makeKernel, for error messages and docs.
std::vector<std::string> kernelNames();

/// Smoothing length h [m] of any kernel.
inline Real smoothingLength(const Kernel& k) {
  return std::visit([](const auto& w) { return w.h(); }, k);
}
/// Support radius [m] of any kernel.
inline Real supportRadius(const Kernel& k) {
  return std::visit([](const auto& w) { return w.support(); }, k);
}

}  // namespace sph::kernel
