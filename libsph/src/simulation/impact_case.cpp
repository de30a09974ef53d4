#include "sph/simulation/impact_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "sph/core/error.hpp"
#include "sph/diagnostics/snapshot_view.hpp"
#include "sph/particles/lattice.hpp"
#include "sph/physics/surface_tension_calibration.hpp"
#include "sph/simulation/simulation.hpp"
#include "sph/simulation/surface_tension_model.hpp"

namespace sph {
namespace {

constexpr Real kGravity = 9.81;  // [m/s²]

std::string num(Real v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void require(bool ok, const std::string& path, const std::string& what, Real got) {
  if (!ok) throw ConfigError(path, "must be " + what + ", got " + num(got));
}

}  // namespace

ImpactGroups impactGroups(Real d0, Real u, const Liquid& liquid, Real filmThickness) {
  const Real inf = std::numeric_limits<Real>::infinity();
  ImpactGroups g;
  const Real rho = liquid.density, mu = liquid.viscosity, sigma = liquid.surfaceTension;
  g.we = sigma > 0.0 ? rho * d0 * u * u / sigma : inf;
  g.oh = sigma > 0.0 ? mu / std::sqrt(rho * sigma * d0) : inf;
  g.re = mu > 0.0 ? rho * u * d0 / mu : inf;
  g.k = sigma > 0.0 ? g.we * std::pow(g.oh, -0.4) : inf;
  g.delta = filmThickness / d0;
  return g;
}

const std::vector<Liquid>& namedLiquids() {
  // validation.md §3 (water, 85 % glycerol) and §4 (50 % glycerol).
  static const std::vector<Liquid> liquids{{"water", 998.0, 1.0e-3, 0.0728},
                                           {"glycerol-50", 1126.0, 6.0e-3, 0.068},
                                           {"glycerol-85", 1220.0, 0.109, 0.066}};
  return liquids;
}

const Liquid* findLiquid(const std::string& name) {
  for (const Liquid& l : namedLiquids()) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

Real laanMaxSpread(Real we, Real re) {
  // Laan et al. (2014), eq. (4): β_max Re^−1/5 = √P / (A + √P), P = We Re^−2/5, A = 1.24.
  constexpr Real kA = 1.24;
  if (!std::isfinite(we)) return std::pow(re, 0.2);  // σ = 0: the viscous limit Re^1/5
  const Real sp = std::sqrt(we * std::pow(re, -0.4));
  return std::pow(re, 0.2) * sp / (kA + sp);
}

Real yarinWeissCoefficient(Real delta) { return std::pow(2.0 / (3.0 * delta), 0.25); }

Real cossaliSplashThreshold(Real delta) { return 2100.0 + 5880.0 * std::pow(delta, 1.44); }

// With the pair force a film must be at least as thick as the force's range H: liquid within
// H of both the wall and the free surface is never bulk liquid (its cohesion, the σ and θ the
// calibrations hold for, are not those of the liquid), and such a film does not stay at rest
// on the wall. Measured with bench/validation/film_at_rest.cpp (docs/validation.md, "Thin
// films at rest"; H = 5 Δx, τ_Δx = √(ρΔx³/σ)): 2-layer films fly apart after 7–46 τ_Δx at
// every angle (2-D and 3-D); at 30° 3- and 4-layer ones after 54–159 τ_Δx; at 60–150° 5 and 6
// layers stay below 0.1 m/s for 256–362 τ_Δx. Necessary, not sufficient, on strongly wetting
// walls: at 30° a 5-layer 2-D film at D/Δx = 40 failed after 102 τ_Δx.
namespace {
void requireFilmThickerThanThePairForceRange(const ImpactSpec& s, Real dx, long layers) {
  if (!(s.liquid.surfaceTension > 0.0)) return;
  const Real rangeRatio = s.numerics.surfaceTension.rangeRatio;
  const long needed = static_cast<long>(std::ceil(rangeRatio - 1e-9));
  if (layers >= needed) return;
  // round(h_f/Δx) ≥ n ⇔ h_f/Δx ≥ n − ½ ⇔ D/Δx ≥ (n − ½) D/h_f; the integer resolution
  // suggested is checked with the builder's own rounding.
  Real resolutionNeeded = std::ceil((static_cast<Real>(needed) - 0.5) * s.diameter / s.filmThickness - 1e-9);
  while (std::lround(s.filmThickness / (s.diameter / resolutionNeeded)) < needed) resolutionNeeded += 1.0;
  throw ConfigError("/film_thickness",
                    "must hold at least " + std::to_string(needed) + " particle layers with surface tension (the pair " +
                        "force's range H = " + num(rangeRatio) + " dx = " + num(rangeRatio * dx) +
                        " m at this resolution: a thinner film is never bulk liquid and does not stay at rest on the "
                        "wall, docs/validation.md \"Thin films at rest\"), got " + num(s.filmThickness) + " m = " +
                        std::to_string(layers) + " layer(s) of dx = " + num(dx) + " m; use film_thickness >= " +
                        num(static_cast<Real>(needed) * dx) + " m or resolution >= " + num(resolutionNeeded));
}
}  // namespace

void validate(const ImpactSpec& s) {
  require(s.diameter > 0.0 && std::isfinite(s.diameter), "/diameter", "> 0 [m]", s.diameter);
  require(s.speed > 0.0 && std::isfinite(s.speed), "/speed", "> 0 [m/s]", s.speed);
  require(s.impactAngle >= 0.0 && s.impactAngle < 0.5 * kPi, "/impact_angle_deg", "in [0, 90) [deg]",
          s.impactAngle * 180.0 / kPi);
  require(s.liquid.density > 0.0 && s.liquid.density <= 1.0e5, "/liquid/density", "in (0, 1e5] [kg/m^3]",
          s.liquid.density);
  require(s.liquid.viscosity > 0.0 && std::isfinite(s.liquid.viscosity), "/liquid/viscosity", "> 0 [Pa s]",
          s.liquid.viscosity);
  require(s.liquid.surfaceTension >= 0.0 && s.liquid.surfaceTension <= 10.0, "/liquid/surface_tension",
          "in [0, 10] [N/m]", s.liquid.surfaceTension);
  require(s.contactAngle > 0.0 && s.contactAngle < kPi, "/contact_angle_deg", "in (0, 180) [deg]",
          s.contactAngle * 180.0 / kPi);
  require(s.filmThickness >= 0.0 && std::isfinite(s.filmThickness), "/film_thickness", ">= 0 [m]",
          s.filmThickness);
  require(s.resolution >= 6.0 && s.resolution <= 1000.0, "/resolution", "in [6, 1000] [-] (D/dx)", s.resolution);
  require(s.endTimeStar > 0.0 && s.endTimeStar <= 100.0, "/end_time_star", "in (0, 100] [-]", s.endTimeStar);
  require(s.outputIntervalStar > 0.0 && s.outputIntervalStar <= s.endTimeStar, "/output_interval_star",
          "in (0, end_time_star] [-]", s.outputIntervalStar);
  require(s.gapRatio >= 0.0 && s.gapRatio <= 20.0, "/gap_ratio", "in [0, 20] [-] (gap/dx)", s.gapRatio);
  require(s.soundSpeedFactor >= 1.0 && s.soundSpeedFactor <= 100.0, "/sound_speed_factor", "in [1, 100] [-]",
          s.soundSpeedFactor);
  if (s.filmThickness > 0.0) {
    const Real dx = s.diameter / s.resolution;
    const long layers = std::lround(s.filmThickness / dx);
    if (layers < 1) {
      throw ConfigError("/film_thickness", "is thinner than half a particle layer at this resolution (dx = " +
                                               num(dx) + " m), got " + num(s.filmThickness) +
                                               " m; use >= " + num(0.5 * dx) + " m or a finer resolution");
    }
    require(s.filmThickness <= 10.0 * s.diameter, "/film_thickness", "<= 10 D [m]", s.filmThickness);
  }
}

namespace {
ImpactCase buildCase(const ImpactSpec& spec, bool checkFilmLayers);
}  // namespace

ImpactCase buildImpactCase(const ImpactSpec& spec) { return buildCase(spec, true); }

namespace {
ImpactCase buildCase(const ImpactSpec& spec, bool checkFilmLayers) {
  validate(spec);
  // A property of the discretisation, not of the inputs alone (like the calibration ranges
  // below): refused when the case is built, so a batch runs its other cases.
  if (checkFilmLayers && spec.filmThickness > 0.0) {
    const Real dx = spec.diameter / spec.resolution;
    requireFilmThickerThanThePairForceRange(spec, dx, std::lround(spec.filmThickness / dx));
  }
  ImpactCase c;
  c.spec = spec;
  const Dimension dim = spec.dimension;
  const int dims = toInt(dim);
  const int vertical = dims - 1;
  const Real dx = spec.diameter / spec.resolution;
  c.spacing = dx;

  // The drop: lattice sphere/disc of radius D/2; D0 from its particle volume.
  const Real radius = 0.5 * spec.diameter;
  const std::vector<Vec3> dropPoints =
      dim == Dimension::Three ? lattice::sphere(Vec3::Zero(), radius, dx) : lattice::disc(Vec3::Zero(), radius, dx);
  c.dropParticles = dropPoints.size();
  const Real cell = dim == Dimension::Three ? dx * dx * dx : dx * dx;
  c.effectiveDiameter = diagnostics::equivalentDiameter(static_cast<Real>(dropPoints.size()) * cell, dim);
  Real lowest = 0.0, highest = 0.0;
  for (const Vec3& x : dropPoints) {
    lowest = std::min(lowest, x[vertical]);
    highest = std::max(highest, x[vertical]);
  }

  c.normalSpeed = spec.speed * std::cos(spec.impactAngle);
  c.tangentialSpeed = spec.speed * std::sin(spec.impactAngle);
  c.filmLayers = spec.filmThickness > 0.0 ? static_cast<int>(std::lround(spec.filmThickness / dx)) : 0;
  c.filmThickness = c.filmLayers * dx;
  c.contactSurface = c.filmThickness;
  c.groups = impactGroups(c.effectiveDiameter, c.normalSpeed, spec.liquid, c.filmThickness);
  const Real d0 = c.effectiveDiameter;
  const Real endTime = spec.endTimeStar * d0 / c.normalSpeed;  // after contact [s]

  // The case.
  CaseConfig& cfg = c.config;
  cfg.name = spec.name;
  cfg.description = std::string(c.filmLayers > 0 ? "wet" : "dry") + "-wall drop impact (sph::buildImpactCase)";
  cfg.numerics = spec.numerics;
  cfg.numerics.dimension = dim;
  cfg.numerics.spacing = dx;
  cfg.fluid.density = spec.liquid.density;
  cfg.fluid.viscosity = spec.liquid.viscosity;
  cfg.fluid.surfaceTension = spec.liquid.surfaceTension;
  cfg.gravity = spec.gravity ? defaultGravity(dim) : Vec3::Zero();
  if (spec.liquid.surfaceTension > 0.0 && !surfaceTensionIsCohesive(cfg)) {
    // An impact always has a wall, and the CSF model has no calibrated wetting.
    throw ConfigError("/numerics/surface_tension/model",
                      "\"" + cfg.numerics.surfaceTension.model +
                          "\" has no wetting model or calibration, and an impact case always has a wall; use "
                          "\"tartakovsky-meakin-2005\" when /liquid/surface_tension > 0");
  }
  if (spec.liquid.surfaceTension > 0.0) {
    // The pair force's measured strength holds only for drops as large as those it was
    // measured on (docs/validation.md §2: below R ≈ 1.6 H the force reaches across the drop
    // and σ_eff is ≈ 25 % off at R = 1.2 H). Throws the calibration's own ConfigError when the
    // discretisation was never calibrated.
    const Real radiusMin =
        physics::SurfaceTensionCalibration::builtIn().strength(surfaceTensionCalibrationKey(cfg)).radiusMin;
    require(spec.resolution >= 2.0 * radiusMin, "/resolution",
            ">= " + num(2.0 * radiusMin) + " [-] (D/dx = 2 R/dx, R/dx = " + num(radiusMin) +
                " the smallest drop the surface-tension calibration was measured on)",
            spec.resolution);
  }
  c.cohesionSoundSpeed = spec.liquid.surfaceTension > 0.0 ? minimumSoundSpeedForCohesion(cfg) : 0.0;
  // Mach ≤ 1/soundSpeedFactor at the impact speed (10 → density errors ≈ 1 %, Monaghan 1994),
  // and 2 % above the cohesion limit so the pair force's compression stays below 1 %.
  c.soundSpeed = std::max(spec.soundSpeedFactor * spec.speed, 1.02 * c.cohesionSoundSpeed);
  cfg.fluid.soundSpeed = c.soundSpeed;

  // Lateral extent: the largest expected wetted radius, with a margin for the rim and ejecta.
  Real rMax = std::max(1.0, 0.5 * laanMaxSpread(c.groups.we, c.groups.re));
  if (c.filmLayers > 0) rMax = std::max(rMax, yarinWeissCoefficient(c.groups.delta) * std::sqrt(spec.endTimeStar));
  const Real tangentialDrift = c.tangentialSpeed * endTime / d0;  // [D0]
  const long halfCells = static_cast<long>(std::ceil(d0 * (1.0 + 1.5 * rMax + tangentialDrift) / dx - 1e-9));
  c.halfWidth = static_cast<Real>(halfCells) * dx;

  const Real wall = wallThickness(cfg);
  // Contact: lowest drop particle one Δx above the top wall/film layer (at surface − Δx/2).
  c.gap = spec.gapRatio * dx;
  const Real contactHeight = c.contactSurface + 0.5 * dx;
  const Real centre = contactHeight + c.gap - lowest;
  const Real top = centre + highest + 0.5 * dx;
  const Real g = spec.gravity ? kGravity : 0.0;
  // gap = U t + ½ g t², the positive root written without cancellation.
  c.contactTime = c.gap > 0.0 ? 2.0 * c.gap / (c.normalSpeed + std::sqrt(c.normalSpeed * c.normalSpeed + 2.0 * g * c.gap))
                              : 0.0;

  // Mirror planes through the impact axis: every lateral axis the velocity has no component on.
  if (spec.mirrorSymmetry) {
    for (int a = 0; a < vertical; ++a) {
      if (a == 0 && c.tangentialSpeed != 0.0) continue;
      c.mirrorAxes.push_back(a);
    }
    if (c.mirrorAxes.empty()) {
      throw ConfigError("/symmetry", "\"mirror\" needs a plane of symmetry, and a 2-D oblique impact (impact_angle_deg = " +
                                         num(spec.impactAngle * 180.0 / kPi) + ") has none; use \"full\"");
    }
  }
  const Real ghostDepth = std::ceil(symmetryGhostMargin(cfg) / dx - 1e-9) * dx;
  const Real wallReach = std::ceil(interactionRadius(cfg) / dx - 1e-9) * dx;
  auto mirrored = [&](int a) { return std::find(c.mirrorAxes.begin(), c.mirrorAxes.end(), a) != c.mirrorAxes.end(); };

  scenario::DomainConfig& domain = cfg.geometry.domain;
  domain.min = Vec3::Zero();
  domain.max = Vec3::Zero();
  for (int a = 0; a < vertical; ++a) {
    if (mirrored(a)) {
      // The lattice is laid whole and the fluid behind the planes removed afterwards
      // (Simulation), so the domain holds the whole drop as well as the ghost layer: at
      // D/Δx ≥ 24 the drop's radius exceeds the ghost depth 2 H + skin = 10.2 Δx.
      domain.min[a] = -std::max(ghostDepth, std::ceil(radius / dx) * dx + dx);
      domain.max[a] = c.halfWidth + ghostDepth;
      cfg.geometry.symmetryPlanes.push_back({a, 0.0, +1});
      cfg.geometry.symmetryPlanes.push_back({a, c.halfWidth, -1});
    } else {
      domain.min[a] = -c.halfWidth;
      domain.max[a] = c.halfWidth;
      domain.periodic[static_cast<std::size_t>(a)] = true;
    }
  }
  domain.min[vertical] = -wall - dx;
  domain.max[vertical] = top + 2.0 * c.normalSpeed * endTime + d0;
  // The sky is open: a secondary droplet that outruns this height (in 2-D a crown rim's
  // droplet at U = 3.5 m/s, D/dx = 50 rose faster than 2 U on average) flies on above it
  // and is still counted, instead of ending the run as a particle that left the domain.
  domain.openMax[static_cast<std::size_t>(vertical)] = true;
  if (dim == Dimension::Two) {
    domain.min.z() = 0.0;
    domain.max.z() = 0.0;
  }

  scenario::FluidBlock drop;
  drop.shape = dim == Dimension::Three ? scenario::FluidShape::Sphere : scenario::FluidShape::Disc;
  drop.center = Vec3::Zero();
  drop.center[vertical] = centre;
  drop.radius = radius;
  drop.velocity = Vec3::Zero();
  drop.velocity[vertical] = -c.normalSpeed;
  drop.velocity[0] = c.tangentialSpeed;
  cfg.geometry.fluid.push_back(drop);
  if (c.filmLayers > 0) {
    scenario::FluidBlock film;
    film.shape = scenario::FluidShape::Box;
    film.min = domain.min;
    film.max = domain.max;
    film.min[vertical] = 0.0;
    film.max[vertical] = c.filmThickness;
    cfg.geometry.fluid.push_back(film);
  }
  scenario::WallBlock slab;
  slab.shape = scenario::WallShape::Box;
  slab.min = domain.min;
  slab.max = domain.max;
  for (const int a : c.mirrorAxes) {
    slab.min[a] = -wallReach;
    slab.max[a] = c.halfWidth + wallReach;
  }
  slab.min[vertical] = -wall;
  slab.max[vertical] = 0.0;
  if (spec.liquid.surfaceTension > 0.0) slab.contactAngle = spec.contactAngle;
  cfg.geometry.walls.push_back(slab);
  // The wall's contact angle is the one the drop makes at rest: the wetting calibration is
  // read at that sessile drop's R/Δx (the film does not count). Written into the case so
  // that the film alone (filmAtRest) and the resolved config carry it.
  if (spec.liquid.surfaceTension > 0.0) cfg.numerics.surfaceTension.wettingRadius = wettingRadius(cfg);

  c.outputInterval = spec.outputIntervalStar * d0 / c.normalSpeed;
  cfg.run.endTime = c.contactTime + endTime;
  cfg.run.outputInterval = c.outputInterval;
  cfg.output.snapshots = false;

  // Particle counts of the lattice the builder will lay (same samplers), of the simulated
  // part: the film over the owned region, the slab past the planes too.
  const long reachCells = std::lround(wallReach / dx);
  long filmLayer = 1, wallLayer = 1;
  for (int a = 0; a < vertical; ++a) {
    filmLayer *= mirrored(a) ? halfCells : 2 * halfCells;
    wallLayer *= mirrored(a) ? halfCells + 2 * reachCells : 2 * halfCells;
  }
  c.filmParticles = static_cast<std::size_t>(filmLayer * c.filmLayers);
  c.wallParticles = static_cast<std::size_t>(wallLayer * std::lround(wall / dx));
  if (!c.mirrorAxes.empty()) {
    std::size_t owned = 0;
    for (const Vec3& x : dropPoints) {
      bool in = true;
      for (const int a : c.mirrorAxes) in = in && x[a] > 0.0;
      owned += in ? 1 : 0;
    }
    c.simulatedDropParticles = owned;
  } else {
    c.simulatedDropParticles = c.dropParticles;
  }

  c.geometry.dx = dx;
  c.geometry.d0 = d0;
  c.geometry.impactSpeed = c.normalSpeed;
  c.geometry.filmThickness = c.filmThickness;
  c.geometry.wallHeight = 0.0;
  c.geometry.axis = Vec3::Zero();
  c.settings.gravity = g;
  diagnostics::validate(c.geometry);
  c.originByBlock = {diagnostics::LiquidOrigin::Drop, diagnostics::LiquidOrigin::Film};
  return c;
}

}  // namespace

CaseConfig filmAtRest(const ImpactSpec& spec, int halfCells, Real endTime, Real outputInterval) {
  if (!(spec.filmThickness > 0.0)) throw ConfigError("/film_thickness", "must be > 0 [m] for a film at rest, got 0");
  if (halfCells < 1) throw ConfigError("/half_cells", "must be >= 1, got " + std::to_string(halfCells));
  ImpactSpec whole = spec;
  whole.mirrorSymmetry = false;
  // Films of any thickness: this case is how the least thickness buildImpactCase() accepts
  // was measured.
  const ImpactCase impact = buildCase(whole, false);
  CaseConfig cfg = impact.config;
  cfg.name = spec.name + "-film-at-rest";
  cfg.description = "the film of a wet-wall impact alone, at rest (sph::filmAtRest)";
  const int vertical = toInt(spec.dimension) - 1;
  const Real W = halfCells * impact.spacing;
  cfg.geometry.fluid.erase(cfg.geometry.fluid.begin());  // the drop; the film is left
  auto& domain = cfg.geometry.domain;
  for (int a = 0; a < vertical; ++a) {
    domain.min[a] = -W;
    domain.max[a] = W;
    domain.periodic[static_cast<std::size_t>(a)] = true;
    for (auto& block : cfg.geometry.fluid) block.min[a] = -W, block.max[a] = W;
    for (auto& wall : cfg.geometry.walls) wall.min[a] = -W, wall.max[a] = W;
  }
  // Room above the film for what a film that does not stay at rest throws up.
  domain.max[vertical] = impact.filmThickness + 0.5 * spec.diameter;
  cfg.run.endTime = endTime;
  cfg.run.outputInterval = outputInterval;
  return cfg;
}

long runImpact(const ImpactCase& impact, diagnostics::ImpactOutcomeAccumulator& outcome,
               const ImpactFrameCallback& onFrame, std::optional<InitialState> resume) {
  const bool resumed = resume.has_value();
  Simulation sim = resumed ? Simulation(impact.config, std::move(*resume)) : Simulation(impact.config);
  const Dimension dim = impact.config.numerics.dimension;
  // With mirror planes the outcomes are taken on the unfolded whole flow, so every
  // definition (contact diameter, fragments, splashed mass) reads exactly as on a full run.
  const Domain whole = sim.unfoldedDomain();
  auto frame = [&]() {
    const ParticleSet unfolded = sim.symmetry().empty() ? ParticleSet{} : sim.unfoldedParticles();
    const ParticleSet& ps = sim.symmetry().empty() ? sim.particles() : unfolded;
    const std::vector<diagnostics::LiquidOrigin> origins =
        diagnostics::originsFromBlocks(ps.block(), impact.originByBlock);
    const auto& f = outcome.addFrame(sim.time() - impact.contactTime, diagnostics::viewOf(ps, dim, origins, &whole));
    if (onFrame) onFrame(sim, f);
  };
  if (!resumed) frame();  // a resumed run's frames up to its time are in `outcome` already
  const Real end = impact.config.run.endTime;
  const long frames = std::lround((end - impact.contactTime) / impact.outputInterval);
  for (long k = 0; k <= frames; ++k) {
    const Real t = k == frames ? end : impact.contactTime + static_cast<Real>(k) * impact.outputInterval;
    if (!(t > sim.time())) continue;
    sim.advanceTo(t);
    frame();
  }
  if (sim.time() < end) {
    sim.advanceTo(end);
    frame();
  }
  return sim.stepCount();
}

}  // namespace sph
