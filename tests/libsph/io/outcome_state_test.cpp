// The outcome accumulator's state as JSON (sph-batch's case checkpoints): every double reads
// back bit for bit through the text, NaN and infinities included, optional values stay empty,
// and a damaged state is refused with the key that is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "sph/core/error.hpp"
#include "sph/io/outcome_state.hpp"

namespace sph::io {
namespace {

using diagnostics::ImpactOutcomeAccumulator;
using nlohmann::json;

bool sameBits(Real a, Real b) { return std::memcmp(&a, &b, sizeof a) == 0; }

ImpactOutcomeAccumulator::State sample() {
  ImpactOutcomeAccumulator::State s;
  diagnostics::FrameOutcome f;
  f.time = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  f.timeStar = 1.0 / 3.0;
  f.bodies = 3;
  f.mainTouchesWall = true;
  f.afterContact = true;
  f.dropletsCounted = 2;
  f.mainMass = 4.185611999998823e-06;
  f.mainVelocity = Vec3(1e-300, -0.0, 2.5);
  f.beta = std::numeric_limits<Real>::quiet_NaN();  // no spread factor on a film
  f.crown = diagnostics::Crown{3.1e-4, 2.2e-3, std::nullopt, 812, 1.0 / 7.0 * 1e-3};
  diagnostics::SecondaryDroplet d;
  d.body = 2;
  d.particles = 16;
  d.mass = 1.6e-8;
  d.velocity = Vec3(1.0, 0.0, std::numeric_limits<Real>::infinity());
  d.ejectionAngle = -std::numeric_limits<Real>::infinity();
  f.droplets.droplets = {d};
  f.droplets.deposited = 1;
  f.energies = {1.5e-5, 2.5e-7, 4.2e-6};
  s.series = {f, f};
  s.series[1].apexHeight = 7.0e-4;
  s.series[1].crown.reset();
  s.tracker.overlapFraction = 0.5;
  s.tracker.droplets = {diagnostics::TrackedDroplet{0, 0.25, d, 0.3, d}};
  s.tracker.owner = {{-5, 0}, {17, 0}, {9007199254740993LL, 0}};  // 2^53 + 1: not a double
  s.tracker.frames = 2;
  s.tracker.lastTime = 0.3;
  s.dropMass = 4.2e-6;
  s.touched = true;
  s.contactTime = 1e-4;
  return s;
}

TEST(OutcomeState, EveryValueReadsBackBitForBitThroughTheText) {
  const ImpactOutcomeAccumulator::State a = sample();
  const ImpactOutcomeAccumulator::State b = outcomeStateFromJson(json::parse(outcomeStateToJson(a).dump()));
  ASSERT_EQ(b.series.size(), 2u);
  EXPECT_TRUE(sameBits(b.series[0].time, a.series[0].time));
  EXPECT_TRUE(sameBits(b.series[0].timeStar, a.series[0].timeStar));
  EXPECT_TRUE(sameBits(b.series[0].mainMass, a.series[0].mainMass));
  EXPECT_TRUE(std::isnan(b.series[0].beta));
  EXPECT_TRUE(sameBits(b.series[0].mainVelocity.x(), 1e-300));
  EXPECT_TRUE(std::signbit(b.series[0].mainVelocity.y()));  // −0 stays −0
  EXPECT_EQ(b.series[0].bodies, 3u);
  EXPECT_TRUE(b.series[0].mainTouchesWall);
  EXPECT_EQ(b.series[0].dropletsCounted, 2u);
  ASSERT_TRUE(b.series[0].crown);
  EXPECT_FALSE(b.series[0].crown->baseDiameter);
  ASSERT_TRUE(b.series[0].crown->lamellaEdgeDiameter);
  EXPECT_TRUE(sameBits(*b.series[0].crown->lamellaEdgeDiameter, 1.0 / 7.0 * 1e-3));
  EXPECT_EQ(b.series[0].crown->particles, 812u);
  EXPECT_FALSE(b.series[0].apexHeight);
  EXPECT_FALSE(b.series[1].crown);
  ASSERT_TRUE(b.series[1].apexHeight);
  EXPECT_EQ(*b.series[1].apexHeight, 7.0e-4);
  ASSERT_EQ(b.series[0].droplets.droplets.size(), 1u);
  EXPECT_EQ(b.series[0].droplets.droplets[0].velocity.z(), std::numeric_limits<Real>::infinity());
  EXPECT_EQ(b.series[0].droplets.droplets[0].ejectionAngle, -std::numeric_limits<Real>::infinity());
  EXPECT_EQ(b.series[0].droplets.deposited, 1u);
  EXPECT_TRUE(sameBits(b.series[0].energies.kinetic, 1.5e-5));
  ASSERT_EQ(b.tracker.droplets.size(), 1u);
  EXPECT_EQ(b.tracker.droplets[0].detachmentTime, 0.25);
  EXPECT_EQ(b.tracker.droplets[0].lastSeen.particles, 16u);
  EXPECT_EQ(b.tracker.owner, a.tracker.owner);
  EXPECT_EQ(b.tracker.frames, 2u);
  EXPECT_EQ(b.dropMass, a.dropMass);
  EXPECT_TRUE(b.touched);
  EXPECT_EQ(b.contactTime, a.contactTime);
  EXPECT_FALSE(b.reboundTime);
  EXPECT_FALSE(b.reboundVelocity);
  // And the text of the state read back is the text it was read from.
  EXPECT_EQ(outcomeStateToJson(b).dump(), outcomeStateToJson(a).dump());
}

TEST(OutcomeState, ADamagedStateIsRefusedWithTheKeyThatIsWrong) {
  const json good = outcomeStateToJson(sample());
  auto message = [](const json& j) {
    try {
      outcomeStateFromJson(j);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  json j = good;
  j["series"][1].erase("time_star");
  EXPECT_NE(message(j).find("/series/1/time_star: missing"), std::string::npos) << message(j);
  j = good;
  j["series"][0]["droplets"]["droplets"][0]["velocity"] = json::array({1, 2});
  EXPECT_NE(message(j).find("/series/0/droplets/droplets/0/velocity: must be an array of 3 numbers"), std::string::npos)
      << message(j);
  j = good;
  j["tracker"]["owner"][0] = json::array({1});
  EXPECT_NE(message(j).find("/tracker/owner: each entry must be [particle id, droplet serial]"), std::string::npos)
      << message(j);
  j = good;
  j["series"][0]["beta"] = "NaN-ish";
  EXPECT_NE(message(j).find("/series/0/beta: must be a number"), std::string::npos) << message(j);
  j = good;
  j["format_version"] = 99;
  EXPECT_NE(message(j).find("/format_version: this build reads 1, got 99"), std::string::npos) << message(j);
}

}  // namespace
}  // namespace sph::io
