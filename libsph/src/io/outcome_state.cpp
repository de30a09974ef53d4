#include "sph/io/outcome_state.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "sph/core/error.hpp"

namespace sph::io {
namespace {

using nlohmann::json;
using diagnostics::Crown;
using diagnostics::DropletFrame;
using diagnostics::DropletTracker;
using diagnostics::Energies;
using diagnostics::FrameOutcome;
using diagnostics::ImpactOutcomeAccumulator;
using diagnostics::SecondaryDroplet;
using diagnostics::TrackedDroplet;

// nlohmann-json writes finite doubles with 17 significant digits (exact on reading back) and
// non-finite ones as null, which would lose them: those go as strings.
json real(Real x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

json optionalReal(const std::optional<Real>& x) { return x ? real(*x) : json(nullptr); }

json vec(const Vec3& v) { return json::array({real(v.x()), real(v.y()), real(v.z())}); }

/// Reads one key of an object, naming the path in the error.
class In {
 public:
  In(const json& j, std::string path) : m_j(j), m_path(std::move(path)) {
    if (!m_j.is_object()) fail("", "an object");
  }
  const json& at(const char* key) const {
    const auto it = m_j.find(key);
    if (it == m_j.end()) throw IoError("outcome state: " + m_path + "/" + key + ": missing");
    return *it;
  }
  Real real(const char* key) const { return toReal(at(key), key); }
  std::optional<Real> optionalReal(const char* key) const {
    const json& v = at(key);
    if (v.is_null()) return std::nullopt;
    return toReal(v, key);
  }
  std::size_t count(const char* key) const {
    const json& v = at(key);
    if (!v.is_number_unsigned()) fail(key, "a non-negative integer");
    return v.get<std::size_t>();
  }
  bool flag(const char* key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "true or false");
    return v.get<bool>();
  }
  Vec3 vec(const char* key) const {
    const json& v = at(key);
    if (!v.is_array() || v.size() != 3) fail(key, "an array of 3 numbers");
    return {toReal(v[0], key), toReal(v[1], key), toReal(v[2], key)};
  }
  const json& array(const char* key) const {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "an array");
    return v;
  }
  In object(const char* key) const { return In(at(key), m_path + "/" + key); }
  const std::string& path() const { return m_path; }

 private:
  Real toReal(const json& v, const char* key) const {
    if (v.is_number()) return v.get<Real>();
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      if (s == "nan") return std::numeric_limits<Real>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<Real>::infinity();
      if (s == "-inf") return -std::numeric_limits<Real>::infinity();
    }
    fail(key, "a number");
    return 0;  // not reached
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw IoError("outcome state: " + m_path + (key.empty() ? "" : "/" + key) + ": must be " + what);
  }
  const json& m_j;
  std::string m_path;
};

json toJson(const SecondaryDroplet& d) {
  return {{"body", d.body},
          {"particles", d.particles},
          {"mass", real(d.mass)},
          {"drop_mass", real(d.dropMass)},
          {"film_mass", real(d.filmMass)},
          {"volume", real(d.volume)},
          {"diameter", real(d.diameter)},
          {"centroid", vec(d.centroid)},
          {"velocity", vec(d.velocity)},
          {"normal_speed", real(d.normalSpeed)},
          {"tangential_speed", real(d.tangentialSpeed)},
          {"radial_speed", real(d.radialSpeed)},
          {"ejection_angle", real(d.ejectionAngle)}};
}

SecondaryDroplet dropletFrom(const In& in) {
  SecondaryDroplet d;
  d.body = in.count("body");
  d.particles = in.count("particles");
  d.mass = in.real("mass");
  d.dropMass = in.real("drop_mass");
  d.filmMass = in.real("film_mass");
  d.volume = in.real("volume");
  d.diameter = in.real("diameter");
  d.centroid = in.vec("centroid");
  d.velocity = in.vec("velocity");
  d.normalSpeed = in.real("normal_speed");
  d.tangentialSpeed = in.real("tangential_speed");
  d.radialSpeed = in.real("radial_speed");
  d.ejectionAngle = in.real("ejection_angle");
  return d;
}

template <class T, class Read>
std::vector<T> listFrom(const In& in, const char* key, Read read) {
  std::vector<T> out;
  const json& a = in.array(key);
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(read(In(a[i], in.path() + "/" + key + "/" + std::to_string(i))));
  return out;
}

json toJson(const DropletFrame& f) {
  json droplets = json::array();
  for (const auto& d : f.droplets) droplets.push_back(toJson(d));
  return {{"droplets", droplets},
          {"fragments", f.fragments},
          {"fragment_mass", real(f.fragmentMass)},
          {"deposited", f.deposited},
          {"deposited_mass", real(f.depositedMass)},
          {"splashed_mass", real(f.splashedMass)},
          {"splashed_drop_mass", real(f.splashedDropMass)},
          {"splashed_film_mass", real(f.splashedFilmMass)}};
}

DropletFrame dropletFrameFrom(const In& in) {
  DropletFrame f;
  f.droplets = listFrom<SecondaryDroplet>(in, "droplets", dropletFrom);
  f.fragments = in.count("fragments");
  f.fragmentMass = in.real("fragment_mass");
  f.deposited = in.count("deposited");
  f.depositedMass = in.real("deposited_mass");
  f.splashedMass = in.real("splashed_mass");
  f.splashedDropMass = in.real("splashed_drop_mass");
  f.splashedFilmMass = in.real("splashed_film_mass");
  return f;
}

json toJson(const FrameOutcome& f) {
  json crown = nullptr;
  if (f.crown) {
    crown = {{"height", real(f.crown->height)},
             {"top_diameter", real(f.crown->topDiameter)},
             {"base_diameter", optionalReal(f.crown->baseDiameter)},
             {"lamella_edge_diameter", optionalReal(f.crown->lamellaEdgeDiameter)},
             {"particles", f.crown->particles}};
  }
  return {{"time", real(f.time)},
          {"time_star", real(f.timeStar)},
          {"bodies", f.bodies},
          {"main_touches_wall", f.mainTouchesWall},
          {"main_drop_mass", real(f.mainDropMass)},
          {"after_contact", f.afterContact},
          {"droplets_counted", f.dropletsCounted},
          {"main_mass", real(f.mainMass)},
          {"main_velocity", vec(f.mainVelocity)},
          {"contact_diameter", real(f.contactDiameter)},
          {"beta", real(f.beta)},
          {"apex_height", optionalReal(f.apexHeight)},
          {"crown", crown},
          {"droplets", toJson(f.droplets)},
          {"energies",
           {{"kinetic", real(f.energies.kinetic)},
            {"potential", real(f.energies.potential)},
            {"liquid_mass", real(f.energies.liquidMass)}}}};
}

FrameOutcome frameFrom(const In& in) {
  FrameOutcome f;
  f.time = in.real("time");
  f.timeStar = in.real("time_star");
  f.bodies = in.count("bodies");
  f.mainTouchesWall = in.flag("main_touches_wall");
  f.mainDropMass = in.real("main_drop_mass");
  f.afterContact = in.flag("after_contact");
  f.dropletsCounted = in.count("droplets_counted");
  f.mainMass = in.real("main_mass");
  f.mainVelocity = in.vec("main_velocity");
  f.contactDiameter = in.real("contact_diameter");
  f.beta = in.real("beta");
  f.apexHeight = in.optionalReal("apex_height");
  if (!in.at("crown").is_null()) {
    const In c = in.object("crown");
    Crown crown;
    crown.height = c.real("height");
    crown.topDiameter = c.real("top_diameter");
    crown.baseDiameter = c.optionalReal("base_diameter");
    crown.particles = c.count("particles");
    crown.lamellaEdgeDiameter = c.optionalReal("lamella_edge_diameter");
    f.crown = crown;
  }
  f.droplets = dropletFrameFrom(in.object("droplets"));
  const In e = in.object("energies");
  f.energies = Energies{e.real("kinetic"), e.real("potential"), e.real("liquid_mass")};
  return f;
}

json toJson(const TrackedDroplet& d) {
  return {{"serial", d.serial},
          {"detachment_time", real(d.detachmentTime)},
          {"at_detachment", toJson(d.atDetachment)},
          {"last_seen_time", real(d.lastSeenTime)},
          {"last_seen", toJson(d.lastSeen)}};
}

TrackedDroplet trackedFrom(const In& in) {
  return {in.count("serial"), in.real("detachment_time"), dropletFrom(in.object("at_detachment")),
          in.real("last_seen_time"), dropletFrom(in.object("last_seen"))};
}

}  // namespace

json outcomeStateToJson(const ImpactOutcomeAccumulator::State& s) {
  json series = json::array();
  for (const auto& f : s.series) series.push_back(toJson(f));
  json tracked = json::array();
  for (const auto& d : s.tracker.droplets) tracked.push_back(toJson(d));
  json owner = json::array();
  for (const auto& [id, serial] : s.tracker.owner) owner.push_back(json::array({id, serial}));
  return {{"format_version", kOutcomeStateFormatVersion},
          {"series", series},
          {"tracker",
           {{"overlap_fraction", real(s.tracker.overlapFraction)},
            {"droplets", tracked},
            {"owner", owner},
            {"frames", s.tracker.frames},
            {"last_time", real(s.tracker.lastTime)}}},
          {"drop_mass", real(s.dropMass)},
          {"touched", s.touched},
          {"contact_time", optionalReal(s.contactTime)},
          {"rebound_time", optionalReal(s.reboundTime)},
          {"rebound_velocity", optionalReal(s.reboundVelocity)}};
}

ImpactOutcomeAccumulator::State outcomeStateFromJson(const json& j) {
  const In in(j, "");
  const json& version = in.at("format_version");
  if (!version.is_number_integer() || version.get<int>() != kOutcomeStateFormatVersion) {
    throw IoError("outcome state: /format_version: this build reads " + std::to_string(kOutcomeStateFormatVersion) +
                  ", got " + version.dump());
  }
  ImpactOutcomeAccumulator::State s;
  s.series = listFrom<FrameOutcome>(in, "series", frameFrom);
  const In t = in.object("tracker");
  s.tracker.overlapFraction = t.real("overlap_fraction");
  s.tracker.droplets = listFrom<TrackedDroplet>(t, "droplets", trackedFrom);
  const json& owner = t.array("owner");
  s.tracker.owner.reserve(owner.size());
  for (const json& pair : owner) {
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_integer() || !pair[1].is_number_unsigned()) {
      throw IoError("outcome state: /tracker/owner: each entry must be [particle id, droplet serial], got " +
                    pair.dump());
    }
    s.tracker.owner.emplace_back(pair[0].get<std::int64_t>(), pair[1].get<std::size_t>());
  }
  s.tracker.frames = t.count("frames");
  s.tracker.lastTime = t.real("last_time");
  s.dropMass = in.real("drop_mass");
  s.touched = in.flag("touched");
  s.contactTime = in.optionalReal("contact_time");
  s.reboundTime = in.optionalReal("rebound_time");
  s.reboundVelocity = in.optionalReal("rebound_velocity");
  return s;
}

}  // namespace sph::io
