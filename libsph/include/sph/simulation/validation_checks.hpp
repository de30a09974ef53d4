#pragma once
/// @file The measurements behind the core validation checks (validation.md §2), shared by
/// the tests and the validation report so both compute the same number the same way.
#include <cmath>
#include <cstddef>
#include <vector>

#include "sph/simulation/simulation.hpp"

namespace sph::checks {

/// Start-up Poiseuille flow between plates at y = 0 and y = L under a body force F along x,
/// Morris, Fox & Zhu (1997) @cite Morris1997 eq. 21 (series, 200 terms) [m/s].
Real poiseuilleVelocity(Real y, Real t, Real F, Real nu, Real L);

/// Relative L2 error of the fluid velocity of a cases::poiseuille2D() run against
/// poiseuilleVelocity() at the run's current time [-].
Real poiseuilleProfileError(const Simulation& sim);

/// Hydrostatic tank measures after a settling time.
struct HydrostaticCheck {
  Real maxPressureError = 0.0;  ///< max over bands one Δx thick of |p̄ − ρ0 g (H − y)| / (ρ0 g H) [-]
  Real maxExcursion = 0.0;      ///< max |x − x_ref| / Δx over the fluid particles [-]
  Real centreDrift = 0.0;       ///< |x̄ − x̄_ref| / Δx of the fluid's centre of mass [-]
};

/// Measures a cases::hydrostaticTank2D() run of water depth `depth` [m] against the
/// hydrostatic pressure, with displacements taken from the fluid positions `reference`.
/// The free-surface band is left out (its particles sit at p ≈ 0 by construction).
HydrostaticCheck hydrostaticCheck(const Simulation& sim, const std::vector<Vec3>& reference, Real depth);

/// Kinetic-energy decay of a Taylor–Green run.
struct DecayFit {
  Real rate = 0.0;      ///< fitted −d ln E/dt over the samples [1/s]
  Real expected = 0.0;  ///< 16 π² ν / L² [1/s]
  Real relativeError() const { return rate / expected - 1.0; }
};

/// Runs cases::taylorGreen2D(particlesAcross, reynolds) to tEnd [s] and fits the slope of
/// ln E(t) by least squares over `samples` equally spaced times.
DecayFit taylorGreenDecay(int particlesAcross, Real reynolds, Real tEnd, int samples = 20,
                          const std::string& particleShifting = "sun-2017");

/// Advances `sim` to `start` [s], then samples `measure(sim)` at `samples` instants `interval`
/// [s] apart after it and returns their mean: how every capillarity check takes out the
/// residual breathing of a settled drop.
template <class Measure>
Real timeAverage(Simulation& sim, Real start, Real interval, int samples, Measure measure) {
  sim.advanceTo(start);
  Real sum = 0.0;
  for (int k = 1; k <= samples; ++k) {
    sim.advanceTo(start + interval * k);
    sum += measure(sim);
  }
  return sum / samples;
}

/// A sessile drop's contact angle once it has stopped moving. A drop spreading towards a low
/// angle approaches it slowly (2-D, 30° at R = 10 Δx: still −5.4° over the last two capillary
/// times at t = 12), so a fixed settling time reads a point on the way. The drop runs at least
/// `minTime`; then `measure(sim)` (an angle [deg]) is read every two capillary times until it
/// moved less than kSettleTolerance over the last two, or kSettleMaxTime is reached; then five
/// samples 0.2 apart are averaged, and `onSample(k, sim)` sees each (k = 1..5). Times are in
/// capillary times √(ρR³/σ), which is 1 s in the standard sessile cases.
struct SettledAngle {
  Real angle = 0.0;       ///< mean of the five samples [deg]
  Real drift = 0.0;       ///< the angle's change over the two capillary times before them [deg]
  Real settleTime = 0.0;  ///< when the samples began [s]
};
inline constexpr Real kSettleTolerance = 0.5;  ///< [deg] over two capillary times
inline constexpr Real kSettleMaxTime = 40.0;   ///< [s]

template <class Measure, class OnSample>
SettledAngle settleAndMeasure(Simulation& sim, Real minTime, Measure measure, OnSample onSample) {
  const Real step = 2.0;
  Real t = minTime - step;
  sim.advanceTo(t);
  Real previous = measure(sim);
  SettledAngle result;
  for (;;) {
    t += step;
    sim.advanceTo(t);
    const Real now = measure(sim);
    result.drift = now - previous;
    previous = now;
    if (std::abs(result.drift) < kSettleTolerance || t + step > kSettleMaxTime + 1e-9) break;
  }
  result.settleTime = t;
  int sample = 0;
  result.angle = timeAverage(sim, t, 0.2, 5, [&](const Simulation& s) {
    onSample(++sample, s);
    return measure(s);
  });
  return result;
}

/// Mechanical (virial) pressure of the liquid inside the ball |x − centre| < radius [Pa]:
/// P = (1/(2 d V)) Σ_a Σ_b r_ab·f_ab over particles a in the ball (disc in 2-D), V = Σ_a m_a/ρ_a
/// the volume those particles carry, and all their neighbours b, with f_ab the pressure-gradient force and the surface-tension
/// pair force of the run (sph-method.md §4a: the robust measure of σ, since the EOS pressure
/// carries the cohesive bulk pressure as well). At rest the kinetic part is negligible and
/// is left out.
Real virialPressure(const Simulation& sim, const Vec3& centre, Real radius);

/// The outline of a 2-D liquid body seen from `origin`: in each of `bins` equal angular
/// sectors, the fluid particle farthest from the origin (empty sectors are skipped). The
/// sectors must be at least about two spacings wide where the outline runs, or the farthest
/// particle of a sector can lie inside the body.
std::vector<Vec3> outline2D(const Simulation& sim, const Vec3& origin, int bins);

/// Circle through points by least squares (Kåsa fit).
struct CircleFit {
  Vec3 centre = Vec3::Zero();  ///< [m]
  Real radius = 0.0;           ///< [m]
};
CircleFit fitCircle(const std::vector<Vec3>& points);

/// Sphere through points by least squares (the Kåsa fit in 3-D).
struct SphereFit {
  Vec3 centre = Vec3::Zero();  ///< [m]
  Real radius = 0.0;           ///< [m]
};
SphereFit fitSphere(const std::vector<Vec3>& points);

/// The outer layer of a liquid body given by its particle positions: the indices of the
/// particles whose neighbours within 2 Δx have their centroid more than 0.3 Δx away from
/// them (half a ball of neighbours puts it 0.75 Δx away, a full one within the disorder of
/// the arrangement) and which have nothing within Δx of the point 1.5 Δx out, away from
/// that centroid (which leaves out the particles beside a vacancy or a grain boundary).
/// 2-D positions have z = 0.
std::vector<std::size_t> surfaceLayer(const std::vector<Vec3>& x, Real dx);

/// Static contact angle [rad] of a sessile drop, given as the positions of its liquid
/// particles, on a wall whose surface is the line y = wallHeight (2-D) or the plane
/// z = wallHeight (3-D): a circle (sphere) is fitted by least squares to the drop's surface
/// particles above wallHeight + `band` (the foot, where the wall force bends the profile, is
/// left out), and cos θ = −(y_c − wallHeight)/R with R the fitted radius plus Δx/2 (surface
/// particles sit half a spacing inside the surface); the surface particles are the outer
/// layer, surfaceLayer().
Real sessileContactAngle(const std::vector<Vec3>& liquid, Real dx, Dimension dimension, Real wallHeight, Real band);

/// The fluid particles' positions of a run.
std::vector<Vec3> liquidPositions(const Simulation& sim);

/// sessileContactAngle() of a 2-D run on the wall y = wallY [rad].
Real sessileContactAngle2D(const Simulation& sim, Real wallY, Real band);

/// sessileContactAngle() of a 3-D run on the wall z = wallZ [rad].
Real sessileContactAngle3D(const Simulation& sim, Real wallZ, Real band);

/// Shape of a 2-D liquid body from its outline about the centre of mass (sectors two
/// spacings wide at the radius of the disc of equal area).
struct OutlineShape {
  Real minRadius = 0.0;   ///< [m]
  Real maxRadius = 0.0;   ///< [m]
  Real circularity() const { return minRadius / maxRadius; }  ///< 1 for a circle [-]
};
OutlineShape outlineShape2D(const Simulation& sim);

/// Mode-2 deformation of a 2-D body about its centre of mass [-]:
/// Σ m (x² − y²) / Σ m (x² + y²), which is 2ε for the ellipse r = R (1 + ε cos 2φ), ε ≪ 1.
Real quadrupoleDeformation2D(const Simulation& sim);

/// Period of an oscillating signal d(t) sampled at times t.
struct PeriodFit {
  Real period = 0.0;        ///< [s]; 0 when fewer than 3 crossings
  std::size_t crossings = 0;
};
/// The crossings of d through its mean (linear interpolation between samples) lie half a
/// period apart: the period is twice the least-squares slope of crossing time against index.
PeriodFit zeroCrossingPeriod(const std::vector<Real>& t, const std::vector<Real>& d);

/// Axisymmetric mode-2 deformation of a 3-D body about its centre of mass [-]:
/// Σ m (z² − (x² + y²)/2) / Σ m |x|², which is 3ε/5 for r = R (1 + ε P2(cos θ)), ε ≪ 1.
Real quadrupoleDeformation3D(const Simulation& sim);

}  // namespace sph::checks
