// The measurements the capillarity checks rest on (issue 3), on configurations whose answer is
// known: least-squares circles and spheres through exact points, the contact angle of a cap laid
// down at a known angle (before any step), and the virial pressure's volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace sph {
namespace {

TEST(FitSphere, RecoversCentreAndRadiusOfPointsOnACap) {
  const Vec3 centre(0.3, -0.2, -0.5);
  const Real radius = 1.7;
  std::vector<Vec3> points;
  for (int i = 0; i < 12; ++i) {      // polar angles up to 50°: a cap, not the whole sphere
    for (int j = 0; j < 24; ++j) {
      const Real polar = 50.0 * kPi / 180.0 * i / 11.0, azimuth = 2.0 * kPi * j / 24.0;
      points.push_back(centre + radius * Vec3(std::sin(polar) * std::cos(azimuth),
                                              std::sin(polar) * std::sin(azimuth), std::cos(polar)));
    }
  }
  const checks::SphereFit fit = checks::fitSphere(points);
  EXPECT_NEAR((fit.centre - centre).norm(), 0.0, 1e-9);
  EXPECT_NEAR(fit.radius, radius, 1e-9);
}

TEST(FitCircle, RecoversCentreAndRadiusOfPointsOnAnArc) {
  const Vec3 centre(-0.4, 0.25, 0.0);
  std::vector<Vec3> points;
  for (int j = 0; j < 30; ++j) {
    const Real phi = 0.2 + 2.0 * j / 29.0;  // an arc of ≈ 115°
    points.push_back(centre + 0.9 * Vec3(std::cos(phi), std::sin(phi), 0.0));
  }
  const checks::CircleFit fit = checks::fitCircle(points);
  EXPECT_NEAR((fit.centre - centre).norm(), 0.0, 1e-9);
  EXPECT_NEAR(fit.radius, 0.9, 1e-9);
}

// A cap laid down on the lattice reads back its angle. The reference is the angle of the cap
// actually laid down, cos θ = −z_c/R_c with the centre z_c rounded to the lattice (in 3-D at
// R = 10 Δx, 120° is laid down as 118.4°). The measure fits the outer layer, steep sides and
// overhang included; measured at R = 10 Δx, 3-D reads every cap from 30° to 150° within 2.3°
// and 2-D within 3.4° (the inner corners of a lattice disc's staircase outline count as outer
// layer). The highest particle per column, the measure before, read 3-D caps at 140.5° and
// 160.2° 9.3° and 15.8° low (R = 8 Δx) and 2-D caps at 132.4° and 146.7° 14.5° and 12.0° low.
// Bounds: 2.5° in 3-D, 3.5° in 2-D, against the ±5° of the sessile checks.
class LaidDownCap3D : public ::testing::TestWithParam<int> {};

TEST_P(LaidDownCap3D, ReadsBackItsAngleWithinTwoAndAHalfDegrees) {
  const Real theta0 = GetParam() * kPi / 180.0;
  CaseConfig config = cases::sessileDrop3D(10, theta0, 0.5);
  config.numerics.surfaceTension.strengthFactorOverride = 1.0;
  const Simulation sim(config, cases::staticDropInitialState(config));
  const auto& cap = config.geometry.fluid.front();
  const Real laidDown = std::acos(-cap.center.z() / cap.radius) * 180.0 / kPi;
  const Real band = 2.0 * config.numerics.spacing;
  EXPECT_NEAR(checks::sessileContactAngle3D(sim, 0.0, band) * 180.0 / kPi, laidDown, 2.5) << "laid down at " << laidDown;
}

INSTANTIATE_TEST_SUITE_P(Angles, LaidDownCap3D, ::testing::Values(30, 45, 60, 90, 120, 135, 150),
                         [](const ::testing::TestParamInfo<int>& a) { return "theta" + std::to_string(a.param); });

TEST(LaidDownCap2D, ReadsBackItsAngleWithinThreeAndAHalfDegrees) {
  for (int deg : {30, 45, 60, 90, 120, 135, 150}) {
    CaseConfig config = cases::sessileDrop2D(10, deg * kPi / 180.0, 0.5);
    const Simulation sim(config, cases::staticDropInitialState(config));
    const auto& cap = config.geometry.fluid.front();
    const Real laidDown = std::acos(-cap.center.y() / cap.radius) * 180.0 / kPi;
    EXPECT_NEAR(checks::sessileContactAngle2D(sim, 0.0, 2.0 * config.numerics.spacing) * 180.0 / kPi, laidDown, 3.5)
        << deg;
  }
}

// The outer layer of a lattice ball is its outermost shell: every particle within half a
// spacing of the surface, and none deeper than a spacing in, although the ball holds
// vacancies (every 7th site of the shell at r = 0.5 R left empty), as a settled drop does.
TEST(SurfaceLayer, IsTheOutermostShellOfABallWithVacancies) {
  const Real dx = 0.1, R = 1.0;
  std::vector<Vec3> ball;
  for (int i = -12; i <= 12; ++i) {
    for (int j = -12; j <= 12; ++j) {
      for (int k = -12; k <= 12; ++k) {
        const Vec3 p = dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
        const bool vacancy = std::abs(p.norm() - 0.5 * R) < 0.5 * dx && (i + 3 * j + 5 * k) % 7 == 0;
        if (p.norm() < R && !vacancy) ball.push_back(p);
      }
    }
  }
  Real outermost = 0.0;
  for (const Vec3& p : ball) outermost = std::max(outermost, p.norm());
  const std::vector<std::size_t> layer = checks::surfaceLayer(ball, dx);
  ASSERT_FALSE(layer.empty());
  std::vector<bool> inLayer(ball.size(), false);
  for (const std::size_t i : layer) {
    inLayer[i] = true;
    EXPECT_GT(ball[i].norm(), outermost - dx) << "a particle " << (outermost - ball[i].norm()) / dx << " dx in";
  }
  for (std::size_t i = 0; i < ball.size(); ++i) {
    if (ball[i].norm() > outermost - 0.5 * dx) {
      EXPECT_TRUE(inLayer[i]) << "at r = " << ball[i].norm();
    }
  }
}

// The virial pressure divides by the volume its particles carry. A uniform EOS pressure p
// (background pressure, no surface tension, one step so the EOS has run) gives P = p for
// every ball whose particles have a complete kernel support — the SPH identity
// Σ_b V_b r_ab ⊗ ∇W_ab = −I — whatever the ball's radius on the lattice; divided by the
// ball's own volume it would be off by up to ±6 % (3-D: 0.943 at radius 4.5 Δx).
TEST(VirialPressure, OfAUniformPressureIsThatPressureForAnyBallRadius) {
  CaseConfig config = cases::staticDrop3D(10);
  config.fluid.surfaceTension = 0.0;
  config.fluid.backgroundPressure = 50.0;
  Simulation sim(config);
  sim.advanceTo(1e-6);
  for (Real r : {0.4, 0.45, 0.5}) {
    EXPECT_NEAR(checks::virialPressure(sim, Vec3::Zero(), r) / 50.0, 1.0, 0.01) << "ball radius " << r;
  }
}

}  // namespace
}  // namespace sph
