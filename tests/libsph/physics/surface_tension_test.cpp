// The pairwise surface-tension force of Tartakovsky & Meakin (2005): its shape, the
// continuum σ ↔ s relation, the capillary Δt limit, the measured calibrations and the error
// paths of σ and θ (its exact momentum conservation is in conservation_test.cpp). The
// physics checks against Laplace and Young are in capillarity_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sph/core/error.hpp"
#include "sph/physics/surface_tension.hpp"
#include "sph/physics/surface_tension_calibration.hpp"
#include "sph/simulation/simulation.hpp"
#include "sph/simulation/standard_cases.hpp"

namespace sph {
namespace {

TEST(TartakovskyMeakin2005, IsRepulsiveInsideAThirdOfTheRangeAndAttractiveBeyondUpToTheRange) {
  const physics::TartakovskyMeakin2005Force f(2.0, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(f.pairForce(0.0), 2.0);
  EXPECT_GT(f.pairForce(0.99), 0.0);
  EXPECT_NEAR(f.pairForce(1.0), 0.0, 1e-15);  // zero at H/3
  EXPECT_LT(f.pairForce(1.01), 0.0);
  EXPECT_NEAR(f.pairForce(2.0), -2.0, 1e-14);  // strongest attraction at 2H/3
  EXPECT_NEAR(f.pairForce(3.0), 0.0, 1e-14);   // continuous at H
  EXPECT_EQ(f.pairForce(3.0001), 0.0);
}

// The polynomial that replaces std::cos in the pair force, against cos(1.5 π q) in 80-bit
// long double on 10^6 + 1 points of [0, 1]: largest error measured 6.7e-16 (std::cos of the
// rounded double argument 1.5 π q: 6.6e-16); tolerance 1e-15, i.e. ~4 ulp of 1.
TEST(SurfaceTension, ShapePolynomialMatchesCosine) {
  const long double pi = 3.14159265358979323846264338327950288L;
  long double worst = 0.0L;
  const int n = 1000000;
  for (int i = 0; i <= n; ++i) {
    const Real q = static_cast<Real>(i) / n;
    const long double exact = std::cos(1.5L * pi * static_cast<long double>(q));
    worst = std::max(worst, std::fabs(static_cast<long double>(physics::tartakovskyMeakinShape(q)) - exact));
  }
  EXPECT_LT(static_cast<double>(worst), 1e-15);
  EXPECT_DOUBLE_EQ(physics::tartakovskyMeakinShape(0.0), 1.0);  // within 4 ulp
}

TEST(TartakovskyMeakin2005, ContinuumStrengthInvertsTheKirkwoodBuffRelation) {
  const Real dx = 0.1, H = 0.5, sigma = 0.07;
  const Real s2 = physics::continuumPairStrength(sigma, dx, H, Dimension::Two);
  EXPECT_NEAR(0.047568 * s2 * std::pow(dx, -4) * std::pow(H, 4), sigma, 1e-15);
  const Real s3 = physics::continuumPairStrength(sigma, dx, H, Dimension::Three);
  EXPECT_NEAR(0.042357 * s3 * std::pow(dx, -6) * std::pow(H, 5), sigma, 1e-15);
}

TEST(TimeStep, CapillaryLimitFollowsBrackbill) {
  integrator::TimeStepParameters p;
  p.h = 0.01;
  p.c0 = 1e-9;  // a slow sound speed makes the acoustic limit irrelevant here
  p.rho0 = 1000.0;
  p.sigma = 0.07;
  const auto limits = integrator::timeStepLimits(ParticleSet{}, p);
  EXPECT_NEAR(limits.capillary, 0.25 * std::sqrt(1000.0 * 1e-6 / (2 * kPi * 0.07)), 1e-15);
  EXPECT_STREQ(limits.binding(), "capillary");
}

// --- Calibration tables ---------------------------------------------------------------------

const char* const kStrength =
    "# comment\n"
    "dimension,kernel,smoothing_ratio,range_ratio,strength_factor,r_over_dx_min,r_over_dx_max,spread,source\n"
    "2,cubic-spline,1.3,5,1.25,10,30,0.02,x.csv\n";
const char* const kWetting =
    "dimension,kernel,smoothing_ratio,range_ratio,wall_ratio,contact_angle_deg,r_over_dx,start\n"
    "2,cubic-spline,1.3,5,0.2,150,10,60\n"
    "2,cubic-spline,1.3,5,0.2,140,10,120\n"  // two starts of one λ are averaged: 145°
    "2,cubic-spline,1.3,5,0.5,90,10,60\n"
    "2,cubic-spline,1.3,5,0.8,40,10,60\n";

physics::CalibrationKey key2d() { return physics::CalibrationKey{Dimension::Two, "cubic-spline", 1.3, 5.0}; }

TEST(SurfaceTensionCalibration, InterpolatesTheWallRatioBetweenMeasuredAngles) {
  const auto cal = physics::SurfaceTensionCalibration::parse(kStrength, kWetting);
  EXPECT_EQ(cal.strength(key2d()).strengthFactor, 1.25);
  const Real deg = kPi / 180;
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 10, "/p"), 0.5, 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 65 * deg, 10, "/p"), 0.65, 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 145 * deg, 10, "/p"), 0.2, 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 117.5 * deg, 10, "/p"), 0.35, 1e-12);
  // One tabled resolution: it holds for every drop.
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 4, "/p"), 0.5, 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 40, "/p"), 0.5, 1e-12);
  EXPECT_EQ(cal.wettingResolutions(key2d()), std::vector<Real>{10});
}

// The same table with a second drop resolution, R/dx = 20, whose walls wet less at a given λ.
const std::string kWettingTwoResolutions = std::string(kWetting) +
                                           "2,cubic-spline,1.3,5,0.2,150,20,60\n"
                                           "2,cubic-spline,1.3,5,0.5,100,20,60\n"
                                           "2,cubic-spline,1.3,5,0.8,60,20,120\n"
                                           "2,cubic-spline,1.3,5,0.7,50,30,60\n";  // one λ: no curve

TEST(SurfaceTensionCalibration, InterpolatesTheWallRatioBetweenDropResolutionsInDxOverR) {
  const auto cal = physics::SurfaceTensionCalibration::parse(kStrength, kWettingTwoResolutions);
  EXPECT_EQ(cal.wettingResolutions(key2d()), (std::vector<Real>{10, 20}));
  const Real deg = kPi / 180;
  const Real at10 = 0.5, at20 = 0.5 + 0.3 * (100.0 - 90.0) / (100.0 - 60.0);  // 90° on each curve
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 10, "/p"), at10, 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 20, "/p"), at20, 1e-12);
  // Δx/R = 0.075 lies halfway between 1/10 and 1/20.
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 40.0 / 3.0, "/p"), 0.5 * (at10 + at20), 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 15, "/p"), at10 + (at20 - at10) * (1.0 / 15 - 0.1) / (0.05 - 0.1),
              1e-12);
  // Outside the tabled resolutions the nearest curve holds.
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 6, "/p"), at10, 1e-12);
  EXPECT_NEAR(cal.wallRatio(key2d(), 90 * deg, 35, "/p"), at20, 1e-12);
}

TEST(SurfaceTensionCalibration, RefusesAnAngleOutsideTheCurveOfAResolutionItNeeds) {
  const auto cal = physics::SurfaceTensionCalibration::parse(kStrength, kWettingTwoResolutions);
  const Real deg = kPi / 180;
  EXPECT_NO_THROW((void)cal.wallRatio(key2d(), 50 * deg, 10, "/p"));  // R/dx = 10 spans [40, 145]
  try {
    (void)cal.wallRatio(key2d(), 50 * deg, 15, "/walls/0/contact_angle_deg");  // R/dx = 20 spans [60, 150]
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/walls/0/contact_angle_deg");
    EXPECT_NE(std::string(e.what()).find("[60, 150]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("R/dx = 20"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 50"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTensionCalibration, RefusesAnglesOutsideTheMeasuredRangeNamingTheRange) {
  const auto cal = physics::SurfaceTensionCalibration::parse(kStrength, kWetting);
  try {
    (void)cal.wallRatio(key2d(), 20 * kPi / 180, 10, "/walls/3/contact_angle_deg");
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/walls/3/contact_angle_deg");
    EXPECT_NE(std::string(e.what()).find("[40, 145]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 20"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTensionCalibration, RefusesADiscretisationThatWasNeverCalibrated) {
  const auto cal = physics::SurfaceTensionCalibration::parse(kStrength, kWetting);
  physics::CalibrationKey key = key2d();
  key.rangeRatio = 4.5;
  try {
    (void)cal.strength(key);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/surface_tension/range_ratio");
    EXPECT_NE(std::string(e.what()).find("H/dx = 4.5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("H/dx = 5"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTensionCalibration, RejectsMalformedTablesNamingTheLine) {
  EXPECT_THROW((void)physics::SurfaceTensionCalibration::parse(
                   "dimension,kernel,smoothing_ratio,range_ratio,strength_factor,r_over_dx_min,r_over_dx_max,spread,"
                   "source\n2,cubic-spline,1.3,5,abc,10,30,0.02,x\n",
                   kWetting),
               Error);
  EXPECT_THROW((void)physics::SurfaceTensionCalibration::parse("dimension,kernel\n2\n", kWetting), Error);
}

TEST(SurfaceTensionCalibration, BuiltInTablesHoldTheMeasured2DAnd3DCalibrations) {
  const auto cal = physics::SurfaceTensionCalibration::builtIn();
  const physics::CalibrationKey key3d{Dimension::Three, "cubic-spline", 1.3, 5.0};
  // The tabled drop resolutions and the angles each spans (docs/validation.md §2): every one
  // spans the 30-150° issue 3 asks for, except the 3-D drop of R = 8 dx, on which no cap
  // flatter than ≈ 38° holds (a 30° cap of that size is 3.6 dx high, inside the force's range
  // H = 5 dx: at λ ≥ 1.05 the sweep's drops pin at 37.7° or spread into a film).
  const struct {
    physics::CalibrationKey key;
    Real radius, lowDeg, highDeg;
  } expected[] = {{key2d(), 10, 30, 150}, {key2d(), 15, 30, 150}, {key2d(), 20, 30, 150},
                  {key3d, 8, 40, 150},    {key3d, 10, 30, 150}};
  for (const physics::CalibrationKey& key : {key2d(), key3d}) {
    const auto& s = cal.strength(key);
    EXPECT_GT(s.strengthFactor, 1.0) << key.describe();  // the discrete force falls short of the continuum
    EXPECT_LT(s.strengthFactor, 1.5) << key.describe();
    EXPECT_LE(s.spread, 0.05) << key.describe();
    EXPECT_GE(cal.wetting(key).size(), 5u) << key.describe();
  }
  EXPECT_EQ(cal.wettingResolutions(key2d()), (std::vector<Real>{10, 15, 20}));
  EXPECT_EQ(cal.wettingResolutions(key3d), (std::vector<Real>{8, 10}));
  for (const auto& [key, radius, lowDeg, highDeg] : expected) {
    EXPECT_NO_THROW((void)cal.wallRatio(key, lowDeg * kPi / 180, radius, "/p")) << key.describe() << " R/dx " << radius;
    EXPECT_NO_THROW((void)cal.wallRatio(key, highDeg * kPi / 180, radius, "/p")) << key.describe() << " R/dx " << radius;
  }
  // 30° on the 3-D drop of R = 8 dx, and between it and R = 10 dx, is refused with the range.
  for (const Real radius : {8.0, 9.0}) {
    try {
      (void)cal.wallRatio(key3d, 30 * kPi / 180, radius, "/walls/0/contact_angle_deg");
      ADD_FAILURE() << "no ConfigError at R/dx " << radius;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), "/walls/0/contact_angle_deg");
      EXPECT_NE(std::string(e.what()).find("R/dx = 8"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("got 30"), std::string::npos) << e.what();
    }
  }
}

// --- Error paths of the physical inputs -------------------------------------------------------

TEST(SurfaceTensionInputs, ASoundSpeedTooLowForTheCohesivePressureIsRefused) {
  CaseConfig c = cases::staticDrop2D(10);
  const Real c0min = minimumSoundSpeedForCohesion(c);
  EXPECT_NEAR(c0min, std::sqrt(640.0 / 0.5), 1e-12);  // 6.4 σ/H / (0.01 ρ0), H = 0.5
  c.fluid.soundSpeed = 0.9 * c0min;
  try {
    Simulation sim(c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/fluid/sound_speed");
    EXPECT_NE(std::string(e.what()).find("cohesive"), std::string::npos) << e.what();
  }
  c.fluid.soundSpeed = 1.01 * c0min;
  EXPECT_NO_THROW(Simulation{c});
}

TEST(SurfaceTensionInputs, AWallWithoutContactAngleIsRefusedWhenTheLiquidHasSurfaceTension) {
  CaseConfig c = cases::sessileDrop2D(6, kPi / 2, std::nullopt, std::nullopt);
  try {
    Simulation sim(c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/walls/0/contact_angle_deg");
    EXPECT_NE(std::string(e.what()).find("required"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTensionInputs, AContactAngleOutsideTheCalibrationIsRefusedWithTheRange) {
  CaseConfig c = cases::sessileDrop2D(6, kPi / 2, std::nullopt, 2.0 * kPi / 180);
  try {
    Simulation sim(c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/walls/0/contact_angle_deg");
    EXPECT_NE(std::string(e.what()).find("calibrated range"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTensionInputs, AnUncalibratedInteractionRangeIsRefusedNamingTheField) {
  CaseConfig c = cases::staticDrop2D(10);
  c.numerics.surfaceTension.rangeRatio = 3.7;
  try {
    (void)surfaceTensionForce(c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/surface_tension/range_ratio");
  }
}

TEST(SurfaceTensionInputs, EachWallBlockGetsTheWallRatioOfItsOwnContactAngle) {
  CaseConfig c = cases::sessileDrop2D(6, kPi / 2, std::nullopt, 60 * kPi / 180);
  scenario::WallBlock second = c.geometry.walls[0];
  second.contactAngle = 120 * kPi / 180;
  c.geometry.walls.push_back(second);
  const auto force = surfaceTensionForce(c);
  const auto cal = physics::SurfaceTensionCalibration::builtIn();
  const auto key = surfaceTensionCalibrationKey(c);
  EXPECT_DOUBLE_EQ(force.wallRatio(0), cal.wallRatio(key, 60 * kPi / 180, 6, "/"));
  EXPECT_DOUBLE_EQ(force.wallRatio(1), cal.wallRatio(key, 120 * kPi / 180, 6, "/"));
  EXPECT_GT(force.wallRatio(0), force.wallRatio(1));  // the more wettable wall adheres more
}

TEST(SurfaceTensionInputs, TheWettingCalibrationIsReadAtTheDropsRadius) {
  // The sessile cap started at 90° is a half-disc of R = 1 (2-D) / a hemisphere (3-D).
  EXPECT_NEAR(wettingRadius(cases::sessileDrop2D(12, kPi / 2, std::nullopt, kPi / 2)), 1.0, 1e-12);
  EXPECT_NEAR(wettingRadius(cases::sessileDrop3D(8, kPi / 2, std::nullopt, kPi / 2)), 1.0, 1e-12);
  // A cap at another angle holds the same area/volume by construction, up to the lattice
  // rounding of its centre (≤ Δx/2).
  EXPECT_NEAR(wettingRadius(cases::sessileDrop2D(20, kPi / 3, std::nullopt, kPi / 2)), 1.0, 0.05);
  // A free drop of radius r: the half-disc of area πr² has R = √2 r, the hemisphere of 4πr³/3 has R = ∛2 r.
  CaseConfig free2d = cases::staticDrop2D(10);
  EXPECT_NEAR(wettingRadius(free2d), std::sqrt(2.0) * free2d.geometry.fluid.front().radius, 1e-12);
  CaseConfig free3d = cases::staticDrop3D(8);
  EXPECT_NEAR(wettingRadius(free3d), std::cbrt(2.0) * free3d.geometry.fluid.front().radius, 1e-12);
  // Given, it wins; films (boxes) do not count as drops.
  free2d.numerics.surfaceTension.wettingRadius = 0.3;
  EXPECT_EQ(wettingRadius(free2d), 0.3);
  CaseConfig film = cases::staticDrop2D(10);
  scenario::FluidBlock box;
  box.max = Vec3(1, 0.1, 0);
  film.geometry.fluid.push_back(box);
  EXPECT_NEAR(wettingRadius(film), std::sqrt(2.0) * film.geometry.fluid.front().radius, 1e-12);
  // The wall ratio follows it: the 2-D table holds R/dx = 10 and 20, and a thin cap wets more.
  CaseConfig small = cases::sessileDrop2D(10, kPi / 2, std::nullopt, kPi / 6);
  CaseConfig large = cases::sessileDrop2D(20, kPi / 2, std::nullopt, kPi / 6);
  EXPECT_LT(surfaceTensionForce(small).wallRatio(0), surfaceTensionForce(large).wallRatio(0) - 0.2);
}

TEST(SurfaceTensionInputs, AWettingRadiusThatCannotBeDerivedIsRequiredNamingTheField) {
  CaseConfig c = cases::sessileDrop2D(6, kPi / 2, std::nullopt, kPi / 2);
  c.geometry.fluid.push_back(c.geometry.fluid.front());  // two drops
  try {
    (void)surfaceTensionForce(c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/surface_tension/wetting_radius");
    EXPECT_NE(std::string(e.what()).find("has 2"), std::string::npos) << e.what();
  }
  c.numerics.surfaceTension.wettingRadius = 1.0;
  EXPECT_NO_THROW((void)surfaceTensionForce(c));
  c.numerics.surfaceTension.wettingRadius = -1.0;
  EXPECT_THROW((void)surfaceTensionForce(c), ConfigError);
}

}  // namespace
}  // namespace sph
