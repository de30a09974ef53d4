#pragma once
/// @file Discrete kernel moments on a lattice: how far Σ W Δx^d is from 1 and Σ ∇W from 0.
#include "sph/kernel/kernel.hpp"

namespace sph::kernel {

/// Worst deviations over a set of probe points on and between the points of a unit lattice
/// (Δx = 1; pass a kernel whose h is the ratio h/Δx).
struct LatticeSums {
  Real sum = 0.0;       ///< |Σ_b W(x − x_b) Δx^d − 1| [-]
  Real gradient = 0.0;  ///< h |Σ_b ∇W(x − x_b) Δx^d| [-]
};

/// Lattice sums of `k` in `dim` dimensions at the probe points (0, 0, 0) and, unless
/// `onLatticeOnly`, (0.31, 0.17, 0.43), (0.5, 0.5, 0.5) and (0.25, 0, 0) [Δx]. Their size is a
/// property of the kernel and of h/Δx (validation.md §2 asks for 1e-3).
LatticeSums latticeSums(const Kernel& k, Dimension dim, bool onLatticeOnly = false);

}  // namespace sph::kernel
