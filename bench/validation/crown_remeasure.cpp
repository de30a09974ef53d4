// sph_crown_remeasure: the crown of a batch case measured again, with today's outcome
// definitions (sph::diagnostics::crownGeometry), on particle files the run left: its snapshots
// (sph-batch --snapshots) or the saves it took at outcome frames (DIR/partial/<hash>.h5). A
// change of the crown's definitions, or a new reading such as the lamella's edge D_lamella,
// then needs no rerun of an hours-long case.
//
//   sph_crown_remeasure CASE.json FILE.h5 [FILE.h5 ...] [-o OUT.csv]      (stdout without -o)
//
// CASE.json is the case's record (DIR/cases/<hash>.json): its "impact" block rebuilds the
// case (sph::buildImpactCase), which gives the outcome geometry (Δx, D0, U, h_f, the axis),
// the time of first contact and, with mirror planes, the planes. A save holds the region
// between the planes, and is unfolded across them as sph-batch does before it measures
// (sph/simulation/impact_case.cpp, runImpact); a snapshot already holds the unfolded whole
// flow (apps/sph-batch). So a file's readings are those sph-batch takes in the frame of its time.
//
// Columns: file, t [s] (from contact), t_star, H_c, D_top, D_base, D_lamella [m] (nan: none in
// this frame), crown_particles.
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sph/boundary/symmetry_planes.hpp"
#include "sph/diagnostics/liquid_bodies.hpp"
#include "sph/diagnostics/spread_and_crown.hpp"
#include "sph/io/hdf5_file.hpp"
#include "sph/io/impact_reader.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

using sph::Real;

int usage(int rc) {
  std::fprintf(rc == 0 ? stdout : stderr, "usage: sph_crown_remeasure CASE.json FILE.h5 [FILE.h5 ...] [-o OUT.csv]\n");
  return rc;
}

/// The particles of a snapshot or a checkpoint (both hold these fields) and its simulated time.
struct ParticleFile {
  sph::ParticleSet particles;
  Real time = 0.0;
  /// A snapshot of sph-batch between mirror planes holds the unfolded whole flow (what the
  /// outcomes were measured on); a checkpoint holds the owned region between the planes.
  bool unfolded = false;
};

ParticleFile readParticleFile(const std::string& path) {
  const auto h5 = sph::io::hdf5::File::openReadOnly(path);
  const std::string format = h5.hasAttribute("format") ? h5.stringAttribute("format") : "";
  if (format != "sph-snapshot" && format != "sph-checkpoint") {
    throw std::runtime_error(path + " is neither a particle snapshot nor a checkpoint (attribute format = \"" + format +
                             "\", allowed: \"sph-snapshot\", \"sph-checkpoint\")");
  }
  auto x = h5.readVec3s("position");
  auto v = h5.readVec3s("velocity");
  auto a = h5.readVec3s("acceleration");
  auto rho = h5.readReals("density");
  auto p = h5.readReals("pressure");
  auto m = h5.readReals("mass");
  const auto kindBytes = h5.readUint8s("kind");
  auto id = h5.readInt64s("id");
  const auto block64 = h5.readInt64s("block");
  std::vector<sph::ParticleKind> kind;
  kind.reserve(kindBytes.size());
  for (const auto k : kindBytes) {
    if (k > static_cast<std::uint8_t>(sph::ParticleKind::Wall)) throw std::runtime_error(path + ": invalid particle kind");
    kind.push_back(static_cast<sph::ParticleKind>(k));
  }
  std::vector<std::int32_t> block(block64.begin(), block64.end());
  ParticleFile out;
  out.particles.assign(std::move(x), std::move(v), std::move(a), std::move(rho), std::move(p), std::move(m),
                       std::move(kind), std::move(id), std::move(block));
  out.time = h5.realAttribute("time");
  out.unfolded = format == "sph-snapshot";
  return out;
}

std::string number(Real v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // exact round trip of the double
  return buf;
}

std::string optionalNumber(const std::optional<Real>& v) {
  return v ? number(*v) : std::string("nan");
}

}  // namespace

int main(int argc, char** argv) {
  std::string recordPath, out;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") return usage(0);
    if (a == "-o" && i + 1 < argc) {
      out = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "sph_crown_remeasure: unexpected argument '%s'\n", a.c_str());
      return usage(2);
    } else if (recordPath.empty()) {
      recordPath = a;
    } else {
      files.push_back(a);
    }
  }
  if (recordPath.empty() || files.empty()) return usage(2);
  try {
    std::ifstream in(recordPath);
    if (!in) throw std::runtime_error("cannot read the record " + recordPath);
    const nlohmann::json record = nlohmann::json::parse(in);
    if (!record.contains("impact")) throw std::runtime_error(recordPath + " has no \"impact\" block (not a case record)");
    const sph::ImpactCase impact = sph::buildImpactCase(sph::io::parseImpact(record.at("impact"), "/impact"));
    const auto& cfg = impact.config;
    const auto& d = cfg.geometry.domain;
    const sph::Domain domain(d.min, d.max, d.periodic, cfg.numerics.dimension, d.openMax);
    const sph::boundary::SymmetryPlanes planes(cfg.geometry.symmetryPlanes, domain, sph::symmetryGhostMargin(cfg));
    const sph::Domain whole = planes.empty() ? domain : planes.unfoldedDomain(domain);
    const auto& g = impact.geometry;
    const auto& settings = impact.settings;

    std::FILE* sink = out.empty() ? stdout : std::fopen(out.c_str(), "w");
    if (sink == nullptr) throw std::runtime_error("cannot write " + out);
    std::fprintf(sink, "# crowns of %s measured again by sph_crown_remeasure; lengths in m\n", recordPath.c_str());
    std::fprintf(sink, "file,t,t_star,H_c,D_top,D_base,D_lamella,crown_particles\n");
    for (const auto& file : files) {
      const ParticleFile pf = readParticleFile(file);
      const sph::ParticleSet unfolded = planes.empty() || pf.unfolded ? pf.particles : planes.unfold(pf.particles);
      const auto view = sph::diagnostics::viewOf(unfolded, cfg.numerics.dimension, {}, &whole);
      const auto bodies = sph::diagnostics::findLiquidBodies(view, settings.linkLengthFactor * g.dx);
      const auto main = sph::diagnostics::findMainBody(bodies, g, settings);
      const Real t = pf.time - impact.contactTime;
      std::optional<sph::diagnostics::Crown> crown;
      if (main) crown = sph::diagnostics::crownGeometry(view, bodies, *main, g, settings);
      const Real nan = std::numeric_limits<Real>::quiet_NaN();
      std::fprintf(sink, "%s,%s,%s,%s,%s,%s,%s,%zu\n", file.c_str(), number(t).c_str(),
                   number(t * g.impactSpeed / g.d0).c_str(), number(crown ? crown->height : nan).c_str(),
                   number(crown ? crown->topDiameter : nan).c_str(),
                   optionalNumber(crown ? crown->baseDiameter : std::nullopt).c_str(),
                   optionalNumber(crown ? crown->lamellaEdgeDiameter : std::nullopt).c_str(),
                   crown ? crown->particles : std::size_t{0});
      std::fflush(sink);
    }
    if (sink != stdout) std::fclose(sink);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph_crown_remeasure: %s\n", e.what());
    return 1;
  }
  return 0;
}
