#include "sph/simulation/validation_checks.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "sph/core/error.hpp"
#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/surface_tension_model.hpp"

namespace sph::checks {

Real poiseuilleVelocity(Real y, Real t, Real F, Real nu, Real L) {
  Real u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const Real k = (2 * n + 1) * kPi;
    u -= 4 * F * L * L / (nu * k * k * k) * std::sin(k * y / L) * std::exp(-k * k * nu * t / (L * L));
  }
  return u;
}

Real poiseuilleProfileError(const Simulation& sim) {
  const CaseConfig& config = sim.config();
  const Real F = config.gravity.x(), nu = config.fluid.viscosity / config.fluid.density;
  // The channel is the fluid block's height (cases::poiseuille2D).
  const Real L = config.geometry.fluid.front().max.y() - config.geometry.fluid.front().min.y();
  const auto& ps = sim.particles();
  Real err2 = 0.0, ref2 = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const Real exact = poiseuilleVelocity(ps.x()[i].y(), sim.time(), F, nu, L);
    err2 += (ps.v()[i].x() - exact) * (ps.v()[i].x() - exact) + ps.v()[i].y() * ps.v()[i].y();
    ref2 += exact * exact;
  }
  return std::sqrt(err2 / ref2);
}

HydrostaticCheck hydrostaticCheck(const Simulation& sim, const std::vector<Vec3>& reference, Real depth) {
  const CaseConfig& config = sim.config();
  const auto& ps = sim.particles();
  const std::size_t n = ps.fluidCount();
  const Real dx = config.numerics.spacing;
  const Real g = config.gravity.norm();
  const Real rhoGH = config.fluid.density * g * depth;
  const int layers = static_cast<int>(std::lround(depth / dx));
  std::vector<Real> sumP(static_cast<std::size_t>(layers), 0.0), count(static_cast<std::size_t>(layers), 0.0);
  HydrostaticCheck r;
  Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    c0 += reference[i] / static_cast<Real>(n);
    c1 += ps.x()[i] / static_cast<Real>(n);
    r.maxExcursion = std::max(r.maxExcursion, (ps.x()[i] - reference[i]).norm() / dx);
    const int band = static_cast<int>(std::floor(ps.x()[i].y() / dx));
    if (band < 0 || band >= layers) continue;
    sumP[static_cast<std::size_t>(band)] += ps.p()[i];
    count[static_cast<std::size_t>(band)] += 1.0;
  }
  r.centreDrift = (c1 - c0).norm() / dx;
  for (int b = 0; b < layers - 1; ++b) {
    if (count[static_cast<std::size_t>(b)] == 0.0) continue;
    const Real expected = config.fluid.density * g * (depth - (b + 0.5) * dx);
    const Real mean = sumP[static_cast<std::size_t>(b)] / count[static_cast<std::size_t>(b)];
    r.maxPressureError = std::max(r.maxPressureError, std::abs(mean - expected) / rhoGH);
  }
  return r;
}

DecayFit taylorGreenDecay(int particlesAcross, Real reynolds, Real tEnd, int samples,
                          const std::string& particleShifting) {
  CaseConfig config = cases::taylorGreen2D(particlesAcross, reynolds);
  config.numerics.particleShifting = particleShifting;
  Simulation sim(config, cases::taylorGreenInitialState(config));
  const Real e0 = sim.stats().kineticEnergy;
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 1; k <= samples; ++k) {
    const Real t = tEnd * k / samples;
    sim.advanceTo(t);
    const Real y = std::log(sim.stats().kineticEnergy / e0);
    sx += t;
    sy += y;
    sxx += t * t;
    sxy += t * y;
  }
  DecayFit fit;
  fit.rate = -(samples * sxy - sx * sy) / (samples * sxx - sx * sx);
  const Real L = config.geometry.domain.max.x() - config.geometry.domain.min.x();
  fit.expected = 16 * kPi * kPi * config.fluid.viscosity / config.fluid.density / (L * L);
  return fit;
}

Real virialPressure(const Simulation& sim, const Vec3& centre, Real radius) {
  const CaseConfig& config = sim.config();
  const auto& ps = sim.particles();
  const auto& x = ps.x();
  const auto& m = ps.m();
  const auto& rho = ps.rho();
  const auto& p = ps.p();
  const std::size_t fluid = ps.fluidCount();
  // Only the pair force enters the virial: the CSF force acts on the surface layer alone, and
  // inside the ball the pressure force carries the whole stress.
  const bool tension = config.fluid.surfaceTension > 0.0 && surfaceTensionIsCohesive(config);
  const physics::TartakovskyMeakin2005Force force =
      tension ? surfaceTensionForce(config) : physics::TartakovskyMeakin2005Force(0.0, 1.0, 0.0);
  const Real cutoff = sim.neighbours().cutoff();
  Real virial = 0.0, volume = 0.0;
  std::visit(
      [&](const auto& W) {
        for (std::size_t a = 0; a < fluid; ++a) {
          if ((x[a] - centre).norm() >= radius) continue;
          volume += m[a] / rho[a];
          for (const std::uint32_t b : sim.neighbours().list().of(a)) {
            const Vec3 xab = sim.domain().separation(x[a], x[b]);
            const Real r = xab.norm();
            if (r >= cutoff || r == 0.0) continue;
            // Pressure force on a from b: −m_a m_b (p_a/ρ_a² + p_b/ρ_b²) ∇_a W_ab.
            const Real fp = -m[a] * m[b] * (p[a] / (rho[a] * rho[a]) + p[b] / (rho[b] * rho[b])) * W.gradFactor(r);
            Real f = fp * r * r;  // r_ab·f_ab for the pressure part
            if (tension && b < fluid) f += force.pairForce(r) * r;
            virial += f;
          }
        }
      },
      sim.kernel());
  // The sum runs over the particles in the ball, so it is divided by the volume they carry,
  // Σ m_a/ρ_a, not by the ball's: a lattice ball of radius R/2 holds up to ±6 % more or fewer
  // particles than its volume (3-D, R/Δx = 9: 0.943; 10: 1.054), which showed as a spurious
  // dependence of σ_eff on the drop's resolution.
  if (volume == 0.0) throw Error("virialPressure: no liquid particle inside the ball");
  return virial / (2.0 * (config.numerics.dimension == Dimension::Two ? 2.0 : 3.0) * volume);
}

std::vector<Vec3> outline2D(const Simulation& sim, const Vec3& origin, int bins) {
  const auto& x = sim.particles().x();
  std::vector<Real> best(static_cast<std::size_t>(bins), -1.0);
  std::vector<Vec3> points(static_cast<std::size_t>(bins));
  for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
    const Vec3 d = x[i] - origin;
    const Real phi = std::atan2(d.y(), d.x()) + kPi;  // [0, 2π]
    const auto k = std::min(static_cast<std::size_t>(phi / (2 * kPi) * bins), static_cast<std::size_t>(bins - 1));
    const Real r = std::hypot(d.x(), d.y());
    if (r > best[k]) {
      best[k] = r;
      points[k] = x[i];
    }
  }
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (best[k] >= 0.0) out.push_back(points[k]);
  }
  return out;
}

CircleFit fitCircle(const std::vector<Vec3>& points) {
  // Kåsa: minimise Σ (x² + y² + D x + E y + F)², linear in (D, E, F).
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b -= row * (p.x() * p.x() + p.y() * p.y());
  }
  const Eigen::Vector3d def = A.ldlt().solve(b);
  CircleFit fit;
  fit.centre = Vec3(-def(0) / 2, -def(1) / 2, 0.0);
  fit.radius = std::sqrt(std::max(0.0, fit.centre.x() * fit.centre.x() + fit.centre.y() * fit.centre.y() - def(2)));
  return fit;
}

namespace {
Vec3 fluidCentreOfMass(const Simulation& sim) {
  const auto& ps = sim.particles();
  Vec3 sum = Vec3::Zero();
  Real mass = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    sum += ps.m()[i] * ps.x()[i];
    mass += ps.m()[i];
  }
  return sum / mass;
}
}  // namespace

SphereFit fitSphere(const std::vector<Vec3>& points) {
  // Kåsa: minimise Σ (|x|² + D·x + F)², linear in (D, F).
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector4d row(p.x(), p.y(), p.z(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
  }
  const Eigen::Vector4d def = A.ldlt().solve(b);
  SphereFit fit;
  fit.centre = Vec3(-def(0) / 2, -def(1) / 2, -def(2) / 2);
  fit.radius = std::sqrt(std::max(0.0, fit.centre.squaredNorm() - def(3)));
  return fit;
}

std::vector<std::size_t> surfaceLayer(const std::vector<Vec3>& x, Real dx) {
  // Two tests, both on the neighbours within 2 Δx (found through a grid of cells 2 Δx wide):
  // 1. Their centroid lies more than 0.3 Δx from the particle. In the bulk it lies on it
  //    (within the disorder of the arrangement); on the outer layer the neighbours fill half a
  //    ball, whose centroid lies 3r/8 = 0.75 Δx in (2-D: 4r/3π = 0.85 Δx); one layer in,
  //    ≈ 0.2 Δx.
  // 2. Nothing lies within Δx of the point 1.5 Δx out along the direction away from that
  //    centroid. A settled drop is polycrystalline: a particle beside a vacancy or a grain
  //    boundary passes test 1, but its probe point lands in the liquid beyond the vacancy.
  //    (Without this test, relaxed 2-D drops read up to 20° too obtuse: a fit pulled in by
  //    interior particles.)
  const Real reach = 2.0 * dx, threshold = 0.3 * dx, probeDistance = 1.5 * dx, probeRadius = dx;
  using Cell = std::array<long, 3>;
  const auto cellOf = [&](const Vec3& p) {
    return Cell{std::lround(std::floor(p.x() / reach)), std::lround(std::floor(p.y() / reach)),
                std::lround(std::floor(p.z() / reach))};
  };
  std::map<Cell, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < x.size(); ++i) cells[cellOf(x[i])].push_back(i);
  // Calls f(j) for every j ≠ skip within `radius` (≤ reach) of p.
  const auto forNear = [&](const Vec3& p, Real radius, std::size_t skip, const auto& f) {
    const Cell c = cellOf(p);
    for (long a = -1; a <= 1; ++a) {
      for (long b = -1; b <= 1; ++b) {
        for (long d = -1; d <= 1; ++d) {
          const auto it = cells.find({c[0] + a, c[1] + b, c[2] + d});
          if (it == cells.end()) continue;
          for (const std::size_t j : it->second) {
            if (j != skip && (x[j] - p).squaredNorm() < radius * radius) f(j);
          }
        }
      }
    }
  };
  std::vector<std::size_t> layer;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    forNear(x[i], reach, i, [&](std::size_t j) {
      sum += x[j] - x[i];
      ++count;
    });
    if (count == 0) {
      layer.push_back(i);  // a lone particle is all surface
      continue;
    }
    const Vec3 offset = sum / count;
    if (offset.norm() <= threshold) continue;
    bool probeEmpty = true;
    forNear(x[i] - probeDistance * offset.normalized(), probeRadius, i, [&](std::size_t) { probeEmpty = false; });
    if (probeEmpty) layer.push_back(i);
  }
  return layer;
}

Real sessileContactAngle(const std::vector<Vec3>& liquid, Real dx, Dimension dimension, Real wallHeight, Real band) {
  // The cap's surface: its outer layer above the foot, steep sides and (beyond 90°) the
  // overhang included. Until 2026-12-16 the surface was the highest particle of each column
  // Δx wide (Δx × Δx in 3-D); wherever a column clips a steep side it holds a particle up to
  // a spacing inside the surface, and caps laid down on the lattice read low beyond 90°:
  // 3-D, R = 8 Δx: 116.5°, 140.5°, 160.2° as −4.6°, −9.3°, −15.8°; 2-D, R = 10 Δx: 132.4°
  // and 146.7° as −14.5° and −12.0°. The outer layer reads every cap laid down at 30–150°
  // within 2.3° (3-D) and 3.4° (2-D) at R = 10 Δx (LaidDownCap* tests); at R = 8 Δx in 3-D
  // within 1.8° from 45° up, but 4.5° high on a 30° cap, which is only 3.6 Δx thick.
  const bool twoD = dimension == Dimension::Two;
  const auto height = [&](const Vec3& p) { return twoD ? p.y() : p.z(); };
  std::vector<Vec3> surface;
  for (const std::size_t i : surfaceLayer(liquid, dx)) {
    if (height(liquid[i]) > wallHeight + band) surface.push_back(liquid[i]);
  }
  const std::size_t needed = twoD ? 3 : 4;
  if (surface.size() < needed) {
    throw Error("sessileContactAngle: " + std::to_string(surface.size()) + " surface particles above the wall band, " +
                std::to_string(needed) + " needed for the fit");
  }
  Vec3 centre;
  Real radius;
  if (twoD) {
    const CircleFit fit = fitCircle(surface);
    centre = fit.centre;
    radius = fit.radius;
  } else {
    const SphereFit fit = fitSphere(surface);
    centre = fit.centre;
    radius = fit.radius;
  }
  // Outer-layer particles sit half a spacing inside the liquid's surface.
  const Real R = radius + 0.5 * dx;
  return std::acos(std::clamp(-(height(centre) - wallHeight) / R, -1.0, 1.0));
}

std::vector<Vec3> liquidPositions(const Simulation& sim) {
  const auto& x = sim.particles().x();
  return {x.begin(), x.begin() + static_cast<std::ptrdiff_t>(sim.particles().fluidCount())};
}

Real sessileContactAngle2D(const Simulation& sim, Real wallY, Real band) {
  return sessileContactAngle(liquidPositions(sim), sim.config().numerics.spacing, Dimension::Two, wallY, band);
}

Real sessileContactAngle3D(const Simulation& sim, Real wallZ, Real band) {
  return sessileContactAngle(liquidPositions(sim), sim.config().numerics.spacing, Dimension::Three, wallZ, band);
}

OutlineShape outlineShape2D(const Simulation& sim) {
  const Vec3 com = fluidCentreOfMass(sim);
  OutlineShape shape;
  shape.minRadius = std::numeric_limits<Real>::max();
  const Real dx = sim.config().numerics.spacing;
  // Sectors about two spacings wide at the equivalent radius, so each holds a surface particle.
  const Real equivalentRadius = std::sqrt(static_cast<Real>(sim.particles().fluidCount()) / kPi) * dx;
  const int bins = std::max(8, static_cast<int>(kPi * equivalentRadius / dx));
  for (const Vec3& p : outline2D(sim, com, bins)) {
    const Real r = (p - com).norm() + 0.5 * dx;
    shape.minRadius = std::min(shape.minRadius, r);
    shape.maxRadius = std::max(shape.maxRadius, r);
  }
  return shape;
}

Real quadrupoleDeformation2D(const Simulation& sim) {
  const auto& ps = sim.particles();
  const Vec3 com = fluidCentreOfMass(sim);
  Real num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const Vec3 d = ps.x()[i] - com;
    num += ps.m()[i] * (d.x() * d.x() - d.y() * d.y());
    den += ps.m()[i] * (d.x() * d.x() + d.y() * d.y());
  }
  return num / den;
}

PeriodFit zeroCrossingPeriod(const std::vector<Real>& t, const std::vector<Real>& d) {
  Real mean = 0.0;
  for (Real v : d) mean += v;
  mean /= static_cast<Real>(d.size());
  std::vector<Real> crossings;
  for (std::size_t k = 1; k < d.size(); ++k) {
    const Real a = d[k - 1] - mean, b = d[k] - mean;
    if (a * b < 0.0) crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  PeriodFit fit;
  fit.crossings = crossings.size();
  if (crossings.size() < 3) return fit;
  const Real n = static_cast<Real>(crossings.size());
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    const Real x = static_cast<Real>(k);
    sx += x;
    sy += crossings[k];
    sxx += x * x;
    sxy += x * crossings[k];
  }
  fit.period = 2.0 * (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return fit;
}

Real quadrupoleDeformation3D(const Simulation& sim) {
  const auto& ps = sim.particles();
  const Vec3 com = fluidCentreOfMass(sim);
  Real num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const Vec3 d = ps.x()[i] - com;
    num += ps.m()[i] * (d.z() * d.z() - 0.5 * (d.x() * d.x() + d.y() * d.y()));
    den += ps.m()[i] * d.squaredNorm();
  }
  return num / den;
}

}  // namespace sph::checks
