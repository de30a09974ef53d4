#include "sph/io/checkpoint.hpp"

#include <limits>
#include <system_error>
#include <utility>
#include <vector>

#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/hdf5_file.hpp"
#include "sph/io/snapshot_writer.hpp"

namespace sph::io {
namespace {

constexpr const char* kFormat = "sph-checkpoint";

}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const ParticleSet& particles, Real time, long step,
                     const std::string& configJson, const std::string& driverState) {
  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw IoError("cannot create directory '" + file.parent_path().string() + "': " + ec.message());
  }
  const std::filesystem::path tmp = file.string() + ".tmp";
  try {
    hdf5::File h5 = hdf5::File::create(tmp);
    // The snapshot fields (with units), plus what a restart needs beyond them.
    writeParticleFields(h5, particles);
    if (!h5.contains("density_rate")) {
      h5.writeReals("density_rate", particles.drho()).setStringAttribute("unit", "kg/(m^3 s)");
    }
    h5.setStringAttribute("format", kFormat);
    h5.setIntAttribute("format_version", kCheckpointFormatVersion);
    h5.setRealAttribute("time", time);
    h5.setIntAttribute("step", step);
    h5.setIntAttribute("particle_count", static_cast<std::int64_t>(particles.size()));
    h5.setIntAttribute("fluid_count", static_cast<std::int64_t>(particles.fluidCount()));
    h5.setStringAttribute("sph_version", kVersion);
    h5.setStringAttribute("git_commit", kGitCommit);
    h5.setStringAttribute("config", configJson);
    if (!driverState.empty()) h5.setStringAttribute("driver_state", driverState);
    h5.close();
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw IoError("cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + ec.message());
  }
}

CheckpointState readCheckpoint(const std::filesystem::path& file) {
  const hdf5::File h5 = hdf5::File::openReadOnly(file);
  const std::string where = "checkpoint '" + file.string() + "': ";
  if (!h5.hasAttribute("format") || h5.stringAttribute("format") != kFormat) {
    throw IoError(where + "not a checkpoint (attribute format != \"" + kFormat + "\")");
  }
  const std::int64_t version = h5.intAttribute("format_version");
  if (version != kCheckpointFormatVersion) {
    throw IoError(where + "unsupported format_version " + std::to_string(version) + "; this build reads " +
                  std::to_string(kCheckpointFormatVersion));
  }

  CheckpointState state;
  state.time = h5.realAttribute("time");
  state.step = static_cast<long>(h5.intAttribute("step"));
  state.configJson = h5.stringAttribute("config");
  state.sphVersion = h5.stringAttribute("sph_version");
  state.gitCommit = h5.stringAttribute("git_commit");
  if (h5.hasAttribute("driver_state")) state.driverState = h5.stringAttribute("driver_state");

  std::vector<Vec3> x = h5.readVec3s("position");
  std::vector<Vec3> v = h5.readVec3s("velocity");
  std::vector<Vec3> a = h5.readVec3s("acceleration");
  std::vector<Real> rho = h5.readReals("density");
  std::vector<Real> drho = h5.readReals("density_rate");
  std::vector<Real> p = h5.readReals("pressure");
  std::vector<Real> m = h5.readReals("mass");
  const std::vector<std::uint8_t> kindBytes = h5.readUint8s("kind");
  std::vector<std::int64_t> id = h5.readInt64s("id");
  const std::vector<std::int64_t> block64 = h5.readInt64s("block");

  const std::size_t n = x.size();
  if (v.size() != n || a.size() != n || rho.size() != n || drho.size() != n || p.size() != n ||
      m.size() != n || kindBytes.size() != n || id.size() != n || block64.size() != n) {
    throw IoError(where + "particle arrays have different lengths");
  }
  if (h5.intAttribute("particle_count") != static_cast<std::int64_t>(n)) {
    throw IoError(where + "particle_count does not match the arrays");
  }
  std::vector<ParticleKind> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (kindBytes[i] > static_cast<std::uint8_t>(ParticleKind::Wall)) {
      throw IoError(where + "invalid particle kind " + std::to_string(kindBytes[i]) + " at index " +
                    std::to_string(i));
    }
    kind[i] = static_cast<ParticleKind>(kindBytes[i]);
  }
  std::vector<std::int32_t> block(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (block64[i] < 0 || block64[i] > std::numeric_limits<std::int32_t>::max()) {
      throw IoError(where + "invalid block index " + std::to_string(block64[i]) + " at index " + std::to_string(i));
    }
    block[i] = static_cast<std::int32_t>(block64[i]);
  }
  try {
    state.particles.assign(std::move(x), std::move(v), std::move(a), std::move(rho), std::move(p),
                           std::move(m), std::move(kind), std::move(id), std::move(block));
  } catch (const IoError&) {
    throw;
  } catch (const Error& e) {
    throw IoError(where + e.what());
  }
  if (h5.intAttribute("fluid_count") != static_cast<std::int64_t>(state.particles.fluidCount())) {
    throw IoError(where + "fluid_count does not match the particle kinds");
  }
  state.particles.drho() = std::move(drho);
  return state;
}

}  // namespace sph::io
