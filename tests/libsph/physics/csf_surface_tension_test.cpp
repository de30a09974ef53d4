// The continuum surface force for free-surface SPH (physics/csf_surface_tension.hpp): its
// normal and curvature on shapes of known curvature (a disc and a sphere with smooth
// outlines, a settled drop, a flat slab), what a wall does to the normal, and the error paths
// of the model choice. The dynamic checks (Laplace, oscillation) are in
// csf_capillarity_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sph/core/error.hpp"
#include "sph/physics/csf_surface_tension.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"
#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/surface_tension_model.hpp"

namespace sph {
namespace {

constexpr const char* kCsf = "csf-free-surface";

physics::PairContext contextOf(const Simulation& sim) {
  return physics::PairContext{sim.particles(), sim.neighbours().innerList(), sim.neighbours().list(), sim.domain(), sim.kernel(), {}};
}

physics::CsfFreeSurface::Geometry geometryOf(const Simulation& sim) {
  return physics::CsfFreeSurface(1.0, sim.config().numerics.dimension).geometry(contextOf(sim));
}

CaseConfig csfDrop(int across, Dimension dim) {
  CaseConfig c = dim == Dimension::Two ? cases::staticDrop2D(across) : cases::staticDrop3D(across);
  c.numerics.surfaceTension.model = kCsf;
  return c;
}

// A disc of radius R with a smooth outline: rings at R − (k + ½)Δx, each with the number of
// particles that spaces them Δx apart (so N Δx² ≈ π R², like the lattice disc).
InitialState ringDisc(const CaseConfig& c, Real R) {
  const Real dx = c.numerics.spacing;
  InitialState init;
  for (int k = 0;; ++k) {
    const Real r = R - (k + 0.5) * dx;
    if (r < 0.3 * dx) break;
    const int n = std::max(1, static_cast<int>(std::lround(2 * kPi * r / dx)));
    for (int j = 0; j < n; ++j) {
      const Real phi = 2 * kPi * (j + 0.5 * (k % 2)) / n;
      init.particles.addFluid(Vec3(r * std::cos(phi), r * std::sin(phi), 0), Vec3::Zero(),
                              c.fluid.density * dx * dx, c.fluid.density);
    }
  }
  return init;
}

// The 3-D analogue: shells at R − (k + ½)Δx, each a Fibonacci lattice of 4π r²/Δx² points.
InitialState shellBall(const CaseConfig& c, Real R) {
  const Real dx = c.numerics.spacing;
  const Real golden = kPi * (3.0 - std::sqrt(5.0));
  InitialState init;
  for (int k = 0;; ++k) {
    const Real r = R - (k + 0.5) * dx;
    if (r < 0.3 * dx) break;
    const int n = std::max(1, static_cast<int>(std::lround(4 * kPi * r * r / (dx * dx))));
    for (int j = 0; j < n; ++j) {
      const Real z = 1.0 - (2.0 * j + 1.0) / n;
      const Real s = std::sqrt(std::max(0.0, 1.0 - z * z));
      const Real phi = golden * j + k;
      init.particles.addFluid(r * Vec3(s * std::cos(phi), s * std::sin(phi), z), Vec3::Zero(),
                              c.fluid.density * dx * dx * dx, c.fluid.density);
    }
  }
  return init;
}

struct OuterLayer {
  Real mean = 0.0;    // mean κ over the outermost layer [1/m]
  Real maxDev = 0.0;  // max |κ/κ_exact − 1| over it [-]
  int reliable = 0;   // reliable particles in it
  int count = 0;      // particles in it
};

// κ of the particles within one spacing of the surface r = R of a drop centred at the origin.
OuterLayer outerLayer(const Simulation& sim, Real R, Real exact) {
  const auto g = geometryOf(sim);
  const Real dx = sim.config().numerics.spacing;
  OuterLayer o;
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
    if (sim.particles().x()[i].norm() <= R - dx) continue;
    ++o.count;
    if (!g.reliable[i]) continue;
    ++o.reliable;
    o.mean += g.curvature[i];
    o.maxDev = std::max(o.maxDev, std::abs(g.curvature[i] / exact - 1.0));
  }
  o.mean /= o.reliable;
  return o;
}

// --- Known shapes ---------------------------------------------------------------------------

// A disc of R = 1 with a smooth outline: every outer particle is reliable and reads κ = 1/R,
// the curvature of the liquid's surface half a spacing outside the particle centres (without
// that shift it would read 1/(R − Δx/2), 5 % high at R = 10 Δx). Measured: mean 1.0046 /
// 1.0011 and worst particle 4 % / 6 % off at R/Δx = 10 / 20.
TEST(CsfFreeSurface, CurvatureOfADiscIsOneOverRadius) {
  for (int across : {10, 20}) {
    const CaseConfig c = csfDrop(across, Dimension::Two);
    const Simulation sim(c, ringDisc(c, 1.0));
    const OuterLayer o = outerLayer(sim, 1.0, 1.0);
    EXPECT_EQ(o.reliable, o.count) << "R/dx = " << across;
    EXPECT_NEAR(o.mean, 1.0, 0.01) << "R/dx = " << across;
    EXPECT_LT(o.maxDev, 0.08) << "R/dx = " << across;
  }
}

// The normal points out along r̂ on the outer layer of the disc.
TEST(CsfFreeSurface, NormalOfADiscPointsRadiallyOutward) {
  const CaseConfig c = csfDrop(10, Dimension::Two);
  const Simulation sim(c, ringDisc(c, 1.0));
  const auto g = geometryOf(sim);
  const Real h = c.numerics.smoothingRatio * c.numerics.spacing;
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
    const Vec3& x = sim.particles().x()[i];
    if (!g.reliable[i]) continue;
    EXPECT_GT(g.unit[i].dot(x.normalized()), std::cos(2.0 * kPi / 180.0));
    EXPECT_GT(g.normal[i].norm() * h, 0.5);  // the surface delta: |n| ≈ 0.6/h there
  }
}

// A drop relaxed from the square lattice (the state the dynamic checks measure): the
// |n|-weighted mean of κ̄ over the surface band is 1/R within 2 %. (On the unrelaxed lattice
// disc the staircase outline reads 14–24 % high; the particles leave it within a capillary
// time.)
TEST(CsfFreeSurface, CurvatureOfASettledDropIsOneOverRadius) {
  const CaseConfig c = csfDrop(10, Dimension::Two);
  Simulation sim(c, cases::staticDropInitialState(c));
  sim.advanceTo(1.5);
  const auto g = geometryOf(sim);
  Real sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
    sum += g.normal[i].norm() * g.smoothedCurvature[i];
    if (g.smoothedCurvature[i] != 0.0) weight += g.normal[i].norm();
  }
  EXPECT_NEAR(sum / weight, 1.0, 0.02);
}

// A flat slab, periodic along x, free above and below: κ = 0 and n̂ = ±ŷ.
TEST(CsfFreeSurface, CurvatureOfAFlatSlabIsZero) {
  CaseConfig c = csfDrop(10, Dimension::Two);
  scenario::FluidBlock slab;
  slab.shape = scenario::FluidShape::Box;
  slab.min = Vec3(0.0, -0.5, 0.0);
  slab.max = Vec3(1.0, 0.5, 0.0);
  c.geometry.fluid = {slab};
  c.geometry.domain.min = Vec3(0.0, -1.0, 0.0);
  c.geometry.domain.max = Vec3(1.0, 1.0, 0.0);
  c.geometry.domain.periodic = {true, false, false};
  const Simulation sim(c);
  const auto g = geometryOf(sim);
  int reliable = 0;
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
    if (!g.reliable[i]) continue;
    ++reliable;
    EXPECT_NEAR(g.curvature[i], 0.0, 1e-9);
    EXPECT_NEAR(std::abs(g.unit[i].y()), 1.0, 1e-12);
    EXPECT_GT(g.unit[i].y() * sim.particles().x()[i].y(), 0.0);  // outward
  }
  EXPECT_EQ(reliable, 20);  // the top and bottom rows, 10 particles each
}

// A sphere of R = 1 with a smooth outline (R/Δx = 8, the 3-D test resolution): κ = 2/R.
// Measured: mean 2.018, worst particle 8 % off (the Fibonacci shells are less even than rings).
TEST(CsfFreeSurface, CurvatureOfASphereIsTwoOverRadius) {
  const CaseConfig c = csfDrop(8, Dimension::Three);
  const Simulation sim(c, shellBall(c, 1.0));
  const OuterLayer o = outerLayer(sim, 1.0, 2.0);
  EXPECT_EQ(o.reliable, o.count);
  EXPECT_NEAR(o.mean, 2.0, 0.02 * 2.0);
  EXPECT_LT(o.maxDev, 0.15);
}

// Walls are liquid-coloured in the normal: the liquid layer on a wall is not a free surface
// (no reliable normal there, so no force), and the free surface above keeps n̂ = +ŷ.
TEST(CsfFreeSurface, AWallDoesNotBendTheNormalOfTheLiquidOnIt) {
  CaseConfig c = csfDrop(10, Dimension::Two);
  c.fluid.surfaceTension = 0.0;  // σ > 0 with walls is refused for CSF; the term is built below
  scenario::FluidBlock layer;
  layer.shape = scenario::FluidShape::Box;
  layer.min = Vec3(0.0, 0.0, 0.0);
  layer.max = Vec3(1.0, 0.5, 0.0);
  c.geometry.fluid = {layer};
  scenario::WallBlock floor;
  floor.shape = scenario::WallShape::Box;
  floor.min = Vec3(0.0, -0.3, 0.0);
  floor.max = Vec3(1.0, 0.0, 0.0);
  c.geometry.walls = {floor};
  c.geometry.domain.min = Vec3(0.0, -0.5, 0.0);
  c.geometry.domain.max = Vec3(1.0, 1.0, 0.0);
  c.geometry.domain.periodic = {true, false, false};
  const Simulation sim(c);
  const auto g = geometryOf(sim);
  const Real h = c.numerics.smoothingRatio * c.numerics.spacing;
  int top = 0;
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
    const Real y = sim.particles().x()[i].y();
    if (y < 0.1) {
      EXPECT_FALSE(g.reliable[i]) << "y = " << y;
      EXPECT_LT(g.normal[i].norm() * h, 0.1) << "y = " << y;
    }
    if (g.reliable[i]) {
      ++top;
      EXPECT_GT(y, 0.4);
      EXPECT_NEAR(g.unit[i].y(), 1.0, 1e-12);
    }
  }
  EXPECT_EQ(top, 10);
}

// --- Choosing the model ---------------------------------------------------------------------

TEST(SurfaceTensionModel, AnUnknownNameIsRefusedWithTheKnownOnes) {
  CaseConfig c = cases::staticDrop2D(10);
  c.numerics.surfaceTension.model = "brackbill";
  try {
    const Simulation sim(c);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/surface_tension/model");
    const std::string what = e.what();
    EXPECT_NE(what.find("\"brackbill\""), std::string::npos) << what;
    EXPECT_NE(what.find("tartakovsky-meakin-2005"), std::string::npos) << what;
    EXPECT_NE(what.find("csf-free-surface"), std::string::npos) << what;
  }
}

TEST(SurfaceTensionModel, CsfBuildsItsTermWithoutCalibrationOrPairRange) {
  const CaseConfig c = csfDrop(10, Dimension::Two);
  const auto term = makeSurfaceTension(c, 1e-3);  // no cohesive pressure: no c0 floor
  EXPECT_EQ(term->name(), "csf-free-surface");
  EXPECT_EQ(surfaceTensionRange(c), 0.0);  // the kernel support suffices
  const Simulation sim(c);
  EXPECT_NEAR(sim.neighbours().cutoff() / c.numerics.spacing, 2.0 * c.numerics.smoothingRatio, 0.5);
  EXPECT_EQ(makeSurfaceTension(cases::staticDrop2D(10), 100.0)->name(), "tartakovsky-meakin-2005");
}

TEST(SurfaceTensionModel, CsfWithWallsAndSurfaceTensionIsRefused) {
  CaseConfig c = cases::sessileDrop2D(10, kPi / 2, 0.5);
  c.numerics.surfaceTension.model = kCsf;
  try {
    const Simulation sim(c);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/surface_tension/model");
    EXPECT_NE(std::string(e.what()).find("/walls/0"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTensionModel, AnImpactCaseRefusesCsf) {
  ImpactSpec s;
  s.dimension = Dimension::Two;
  s.liquid.surfaceTension = 0.0728;
  s.numerics.surfaceTension.model = kCsf;
  try {
    (void)buildImpactCase(s);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/surface_tension/model");
  }
  s.liquid.surfaceTension = 0.0;  // without surface tension the model is never built
  EXPECT_NO_THROW((void)buildImpactCase(s));
}

}  // namespace
}  // namespace sph
