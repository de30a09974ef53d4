#pragma once
/// @file Particle snapshots: one HDF5 file per output time plus an XDMF index for ParaView.
///
/// Layout of `<directory>`:
///   snapshots/snap_000000.h5, snap_000001.h5, ...   one file per write()
///   particles.xdmf                                   temporal collection of all of them
/// Every snapshot file holds one dataset per ParticleSet::fieldInfo() entry (position N×3,
/// velocity N×3, acceleration N×3, density, pressure, mass, kind (uint8), id (int64)), each
/// with a "unit" attribute, and the file attributes time [s], step, format ("sph-snapshot"),
/// format_version, dimension, particle_count, fluid_count, sph_version, git_commit, config
/// (the resolved case JSON) and units. Both kinds of file are written under a temporary name
/// and renamed, so a killed run never leaves a truncated file under a final name.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sph/core/types.hpp"
#include "sph/io/hdf5_file.hpp"
#include "sph/particles/particle_set.hpp"

namespace sph::io {

/// Version of the snapshot file layout (attribute "format_version" of every snapshot).
inline constexpr int kSnapshotFormatVersion = 1;

/// What every output file records about the run besides the particles.
struct RunMetadata {
  std::string configJson;  ///< the resolved case, caseToJson(config).dump()
};

/// Writes every field of ParticleSet::fieldInfo() into `group` as a dataset named after the
/// field, with its SI unit in a "unit" attribute. Shared by snapshots and checkpoints.
/// @throws IoError on an HDF5 failure, or for a field this writer does not know.
void writeParticleFields(hdf5::Group& group, const ParticleSet& particles);

/// A growing series of snapshots of one run.
class SnapshotSeries {
 public:
  /// Starts a new series in `directory` (created if needed; `directory/snapshots` too).
  /// Snapshot numbering starts at 0; files of an earlier run there are overwritten as the
  /// new series reaches their numbers. @throws IoError if the folders cannot be created.
  SnapshotSeries(std::filesystem::path directory, RunMetadata meta, Dimension dim);

  /// Continues the series already in `directory` after a restart: keeps snap_000000.h5,
  /// snap_000001.h5, ... in order as long as they exist, can be read and have time ≤
  /// `restartTime` [s]; the next write() takes the following number and rewrites the XDMF.
  static SnapshotSeries resume(std::filesystem::path directory, RunMetadata meta, Dimension dim,
                               Real restartTime);

  /// Writes snapshot number count() at simulated time `time` [s] after `step` steps, then
  /// rewrites particles.xdmf. @throws IoError on any file-system or HDF5 failure.
  void write(const ParticleSet& particles, Real time, long step);

  /// Number of snapshots in the series (written or resumed).
  std::size_t count() const { return m_entries.size(); }
  const std::filesystem::path& directory() const { return m_directory; }
  /// `<directory>/particles.xdmf`.
  std::filesystem::path xdmfPath() const;
  /// `<directory>/snapshots/snap_<index>.h5`.
  std::filesystem::path snapshotPath(std::size_t index) const;

 private:
  struct Entry {
    Real time;              ///< [s]
    std::size_t particles;  ///< N of that snapshot
  };
  void writeXdmf() const;

  std::filesystem::path m_directory;
  RunMetadata m_meta;
  Dimension m_dim;
  std::vector<Entry> m_entries;
};

}  // namespace sph::io
