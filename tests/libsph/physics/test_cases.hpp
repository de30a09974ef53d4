#pragma once
// Programmatic cases shared by the physics tests: each returns a complete CaseConfig.
#include "sph/simulation/case_config.hpp"

namespace sph::testing {

/// 2-D tank of width W and water depth H at hydrostatic rest (validation.md §2).
inline CaseConfig hydrostaticTank2D(const std::string& wallTreatment, Real depth, int layersOverDepth) {
  CaseConfig c;
  c.name = "hydrostatic-tank-2d";
  c.numerics.dimension = Dimension::Two;
  c.numerics.spacing = depth / layersOverDepth;
  c.numerics.wallTreatment = wallTreatment;
  c.numerics.densityDiffusion.model = "fourtakas-2019";
  c.gravity = Vec3(0, -9.81, 0);
  c.fluid.density = 1000.0;
  c.fluid.viscosity = 1.0e-3;
  c.fluid.soundSpeed = 10.0 * std::sqrt(9.81 * depth);
  const Real width = depth;
  scenario::FluidBlock water;
  water.shape = scenario::FluidShape::Box;
  water.min = Vec3(0, 0, 0);
  water.max = Vec3(width, depth, 0);
  water.hydrostatic = true;
  c.geometry.fluid.push_back(water);
  scenario::WallBlock tank;
  tank.shape = scenario::WallShape::Tank;
  tank.min = Vec3(0, 0, 0);
  tank.max = Vec3(width, 1.5 * depth, 0);
  tank.faces = {true, true, true, false, false, false};
  c.geometry.walls.push_back(tank);
  c.geometry.domain.min = Vec3(-0.2 * depth, -0.2 * depth, 0);
  c.geometry.domain.max = Vec3(1.2 * width, 1.6 * depth, 0);
  c.run.endTime = 1.0;
  return c;
}

}  // namespace sph::testing

namespace sph::testing {

/// 2-D Poiseuille flow of Morris, Fox & Zhu (1997): channel of width L between no-slip walls
/// at y = 0 and y = L, periodic in x, driven by a body force F along x. ν = 1e-6 m²/s,
/// L = 1e-3 m, F = 1e-4 m/s² gives u_max = F L²/(8ν) = 1.25e-5 m/s (Re = 1.25e-2).
inline CaseConfig poiseuille2D(int layersAcross, const std::string& wallTreatment = "adami-2012") {
  CaseConfig c;
  c.name = "poiseuille-2d";
  const Real L = 1e-3, F = 1e-4, nu = 1e-6;
  const Real dx = L / layersAcross;
  c.numerics.dimension = Dimension::Two;
  c.numerics.spacing = dx;
  c.numerics.wallTreatment = wallTreatment;
  c.fluid.density = 1000.0;
  c.fluid.viscosity = nu * 1000.0;
  const Real umax = F * L * L / (8 * nu);
  c.fluid.soundSpeed = 10.0 * umax * 10.0;  // Mach 0.01
  c.gravity = Vec3(F, 0, 0);
  const Real length = 12 * dx;
  scenario::FluidBlock water;
  water.min = Vec3(0, 0, 0);
  water.max = Vec3(length, L, 0);
  c.geometry.fluid.push_back(water);
  scenario::WallBlock walls;
  walls.min = Vec3(0, 0, 0);
  walls.max = Vec3(length, L, 0);
  walls.faces = {false, false, true, true, false, false};
  c.geometry.walls.push_back(walls);
  c.geometry.domain.min = Vec3(0, -0.5 * L, 0);
  c.geometry.domain.max = Vec3(length, 1.5 * L, 0);
  c.geometry.domain.periodic = {true, false, false};
  c.run.endTime = 1.0;
  return c;
}

/// 2-D Taylor–Green vortex in the periodic unit square, u = U sin(2πx/L) cos(2πy/L),
/// v = −U cos(2πx/L) sin(2πy/L), with ν = U L / Re. Pressure starts at its analytic field
/// p = ρU²/4 [cos(4πx/L) + cos(4πy/L)] through the EOS.
inline CaseConfig taylorGreen2D(int particlesAcross, Real reynolds) {
  CaseConfig c;
  c.name = "taylor-green-2d";
  const Real L = 1.0, U = 1.0;
  c.numerics.dimension = Dimension::Two;
  c.numerics.spacing = L / particlesAcross;
  c.fluid.density = 1.0;
  c.fluid.viscosity = U * L / reynolds;
  c.fluid.soundSpeed = 10.0 * U;
  c.gravity = Vec3::Zero();
  c.numerics.particleShifting = "sun-2017";
  scenario::FluidBlock box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(L, L, 0);
  c.geometry.fluid.push_back(box);
  c.geometry.domain.min = Vec3(0, 0, 0);
  c.geometry.domain.max = Vec3(L, L, 0);
  c.geometry.domain.periodic = {true, true, false};
  c.run.endTime = 1.0;
  return c;
}

}  // namespace sph::testing

namespace sph::testing {

/// A small 2-D dam break: a water column against the left wall of a closed tank. Exercises
/// every term: walls, gravity, viscosity, density diffusion.
inline CaseConfig damBreak2D(const std::string& wallTreatment = "adami-2012", Real dx = 0.02) {
  CaseConfig c;
  c.name = "dam-break-2d";
  c.numerics.dimension = Dimension::Two;
  c.numerics.spacing = dx;
  c.numerics.wallTreatment = wallTreatment;
  c.numerics.densityDiffusion.model = "fourtakas-2019";
  c.gravity = Vec3(0, -9.81, 0);
  c.fluid.soundSpeed = 10.0 * std::sqrt(9.81 * 0.3);
  scenario::FluidBlock water;
  water.min = Vec3(0, 0, 0);
  water.max = Vec3(0.3, 0.3, 0);
  water.hydrostatic = true;
  c.geometry.fluid.push_back(water);
  scenario::WallBlock tank;
  tank.min = Vec3(0, 0, 0);
  tank.max = Vec3(0.8, 0.5, 0);
  tank.faces = {true, true, true, true, false, false};
  c.geometry.walls.push_back(tank);
  c.geometry.domain.min = Vec3(-0.1, -0.1, 0);
  c.geometry.domain.max = Vec3(0.9, 0.6, 0);
  c.run.endTime = 0.5;
  return c;
}

}  // namespace sph::testing
