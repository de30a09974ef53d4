#include "sph/simulation/standard_cases.hpp"

#include <cmath>

#include "sph/simulation/surface_tension_model.hpp"


namespace sph::cases {

CaseConfig hydrostaticTank2D(const std::string& wallTreatment, Real depth, int layersOverDepth) {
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
  const Real margin = 0.1 * depth + 4 * wallThickness(c);
  c.geometry.domain.min = Vec3(-margin, -margin, 0);
  c.geometry.domain.max = Vec3(width + margin, 1.5 * depth + margin, 0);
  c.run.endTime = 1.0;
  return c;
}

CaseConfig poiseuille2D(int layersAcross, const std::string& wallTreatment) {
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

CaseConfig taylorGreen2D(int particlesAcross, Real reynolds) {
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

CaseConfig damBreak2D(const std::string& wallTreatment, Real dx) {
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

CaseConfig staticDrop2D(int particlesAcrossRadius, Real rangeRatio) {
  CaseConfig c;
  c.name = "static-drop-2d";
  const Real R = 1.0, sigma = 1.0, rho0 = 1.0;
  const Real dx = R / particlesAcrossRadius;
  c.numerics.dimension = Dimension::Two;
  c.numerics.spacing = dx;
  c.numerics.surfaceTension.rangeRatio = rangeRatio;
  c.fluid.density = rho0;
  c.fluid.viscosity = 0.5;
  c.fluid.surfaceTension = sigma;
  c.fluid.soundSpeed = std::sqrt(700.0 * sigma / (rho0 * rangeRatio * dx));
  c.gravity = Vec3::Zero();
  scenario::FluidBlock drop;
  drop.shape = scenario::FluidShape::Disc;
  drop.radius = R;
  c.geometry.fluid.push_back(drop);
  c.geometry.domain.min = Vec3(-2 * R, -2 * R, 0);
  c.geometry.domain.max = Vec3(2 * R, 2 * R, 0);
  c.run.endTime = 5.0;
  return c;
}

InitialState staticDropInitialState(const CaseConfig& config) {
  const physics::TaitEos eos(config.fluid.density, config.fluid.soundSpeed, config.fluid.gamma);
  InitialState init = initialStateFromGeometry(config);
  const Real H = config.numerics.surfaceTension.rangeRatio * config.numerics.spacing;
  const auto& block = config.geometry.fluid.front();
  // Equivalent radius of the liquid (the disc's radius; for other shapes that of its area).
  const Real R = block.shape != scenario::FluidShape::Box
                     ? block.radius
                     : std::sqrt((block.max.x() - block.min.x()) * (block.max.y() - block.min.y()) / kPi);
  const Real sigma = config.fluid.surfaceTension;
  // Cohesive bulk pressure C σ/H (C as in minimumSoundSpeedForCohesion) plus Laplace (d−1)σ/R.
  const bool twoD = config.numerics.dimension == Dimension::Two;
  // The continuum surface force holds no cohesive pressure: the bulk carries Laplace's alone.
  const Real cohesion = surfaceTensionIsCohesive(config) ? (twoD ? 6.4 : 7.1) * sigma / H : 0.0;
  const Real p = cohesion + (twoD ? 1.0 : 2.0) * sigma / R;
  for (std::size_t i = 0; i < init.particles.fluidCount(); ++i) init.particles.rho()[i] = eos.density(p);
  return init;
}

CaseConfig staticDrop3D(int particlesAcrossRadius, Real rangeRatio) {
  CaseConfig c = staticDrop2D(particlesAcrossRadius, rangeRatio);
  c.name = "static-drop-3d";
  c.numerics.dimension = Dimension::Three;
  const Real sigma = c.fluid.surfaceTension, rho0 = c.fluid.density, dx = c.numerics.spacing;
  c.fluid.soundSpeed = std::sqrt(800.0 * sigma / (rho0 * rangeRatio * dx));  // above the 710 σ/(ρH) minimum
  c.geometry.fluid.front().shape = scenario::FluidShape::Sphere;
  c.geometry.domain.min = Vec3(-2, -2, -2);
  c.geometry.domain.max = Vec3(2, 2, 2);
  return c;
}

CaseConfig sessileDrop2D(int particlesAcrossRadius, Real startAngle, std::optional<Real> wallRatio,
                         std::optional<Real> contactAngle, Real rangeRatio) {
  CaseConfig c = staticDrop2D(particlesAcrossRadius, rangeRatio);
  c.name = "sessile-drop-2d";
  const Real dx = c.numerics.spacing;
  const Real area = kPi / 2.0;  // a semicircle of R = 1
  // A circular cap of angle θ0: radius Rc with Rc² (θ0 − sinθ0 cosθ0) = area, centre at
  // −Rc cosθ0 (rounded to the lattice so the cap sits on whole particle rows).
  const Real Rc = std::sqrt(area / (startAngle - std::sin(startAngle) * std::cos(startAngle)));
  scenario::FluidBlock drop;
  drop.shape = scenario::FluidShape::Disc;
  drop.radius = Rc;
  drop.center = Vec3(0.0, std::round(-Rc * std::cos(startAngle) / dx) * dx, 0.0);
  drop.cutBelow = 0.0;
  c.geometry.fluid = {drop};
  // The widest drop of interest (30°) has a base of ≈ 4.2 R; the slab reaches past 3.5 R.
  const Real halfWidth = 3.5;
  scenario::WallBlock floor;
  floor.shape = scenario::WallShape::Box;
  const Real thickness = wallThickness(c);
  floor.min = Vec3(-halfWidth, -thickness, 0);
  floor.max = Vec3(halfWidth, 0, 0);
  floor.wallRatioOverride = wallRatio;
  floor.contactAngle = contactAngle;
  c.geometry.walls = {floor};
  c.geometry.domain.min = Vec3(-halfWidth - dx, -thickness - dx, 0);
  c.geometry.domain.max = Vec3(halfWidth + dx, 3.0, 0);
  c.run.endTime = 10.0;
  return c;
}

CaseConfig sessileDrop3D(int particlesAcrossRadius, Real startAngle, std::optional<Real> wallRatio,
                         std::optional<Real> contactAngle, Real rangeRatio) {
  CaseConfig c = staticDrop3D(particlesAcrossRadius, rangeRatio);
  c.name = "sessile-drop-3d";
  const Real dx = c.numerics.spacing;
  const Real volume = 2.0 * kPi / 3.0;  // a hemisphere of R = 1
  // A spherical cap of angle θ0 on its sphere of radius Rc has volume
  // π Rc³ (2 − 3 cos θ0 + cos³ θ0)/3; its centre sits at −Rc cos θ0 (rounded to the lattice).
  const Real ct = std::cos(startAngle);
  const Real Rc = std::cbrt(3.0 * volume / (kPi * (2.0 - 3.0 * ct + ct * ct * ct)));
  scenario::FluidBlock drop;
  drop.shape = scenario::FluidShape::Sphere;
  drop.radius = Rc;
  drop.center = Vec3(0.0, 0.0, std::round(-Rc * ct / dx) * dx);
  drop.cutBelow = 0.0;
  c.geometry.fluid = {drop};
  // The plate holds the foot of the flattest cap calibrated, 30°: contact radius 1.69 R, plus
  // the pair-force range H beyond it (≤ 0.63 R at R/Δx ≥ 8). Until 2026-12-16 it was 2.1 R,
  // which a cap below ≈ 45° outgrew (the wetting sweep recorded it as wetted out).
  const Real halfWidth = 2.6;
  scenario::WallBlock floor;
  floor.shape = scenario::WallShape::Box;
  const Real thickness = wallThickness(c);
  floor.min = Vec3(-halfWidth, -halfWidth, -thickness);
  floor.max = Vec3(halfWidth, halfWidth, 0);
  floor.wallRatioOverride = wallRatio;
  floor.contactAngle = contactAngle;
  c.geometry.walls = {floor};
  c.geometry.domain.min = Vec3(-halfWidth - dx, -halfWidth - dx, -thickness - dx);
  c.geometry.domain.max = Vec3(halfWidth + dx, halfWidth + dx, 3.5);
  c.run.endTime = 10.0;
  return c;
}

CaseConfig squarePatch2D(int particlesAcrossRadius, Real rangeRatio) {
  CaseConfig c = staticDrop2D(particlesAcrossRadius, rangeRatio);
  c.name = "square-patch-2d";
  const Real half = std::sqrt(kPi) / 2.0;
  scenario::FluidBlock patch;
  patch.shape = scenario::FluidShape::Box;
  patch.min = Vec3(-half, -half, 0);
  patch.max = Vec3(half, half, 0);
  c.geometry.fluid = {patch};
  return c;
}

InitialState oscillatingDropInitialState(const CaseConfig& config, Real amplitude) {
  InitialState init = staticDropInitialState(config);
  const Real R = config.geometry.fluid.front().radius;
  const bool twoD = config.numerics.dimension == Dimension::Two;
  const Real omega = std::sqrt((twoD ? 6.0 : 8.0) * config.fluid.surfaceTension / (config.fluid.density * R * R * R));
  for (std::size_t i = 0; i < init.particles.fluidCount(); ++i) {
    const Vec3& x = init.particles.x()[i];
    // 2-D: φ = (εω/2)(x² − y²); 3-D: φ = (εω/2) r² P2(cos θ) = (εω/2)(z² − (x² + y²)/2).
    init.particles.v()[i] = twoD ? Vec3(amplitude * omega * Vec3(x.x(), -x.y(), 0.0))
                                 : Vec3(0.5 * amplitude * omega * Vec3(-x.x(), -x.y(), 2.0 * x.z()));
  }
  return init;
}

InitialState taylorGreenInitialState(const CaseConfig& config) {
  const physics::TaitEos eos(config.fluid.density, config.fluid.soundSpeed, config.fluid.gamma);
  InitialState init = initialStateFromGeometry(config);
  const Real U = 1.0, L = 1.0, rho0 = config.fluid.density;
  for (std::size_t i = 0; i < init.particles.fluidCount(); ++i) {
    const Vec3& x = init.particles.x()[i];
    const Real kx = 2 * kPi * x.x() / L, ky = 2 * kPi * x.y() / L;
    init.particles.v()[i] = Vec3(U * std::sin(kx) * std::cos(ky), -U * std::cos(kx) * std::sin(ky), 0);
    init.particles.rho()[i] = eos.density(rho0 * U * U / 4 * (std::cos(2 * kx) + std::cos(2 * ky)));
  }
  return init;
}

}  // namespace sph::cases
