#pragma once
/// @file Checkpoints: the complete particle state of a run in one HDF5 file, for restart.
///
/// A checkpoint stores every particle array exactly (position, velocity, acceleration,
/// density, density_rate, pressure, mass, kind, id; IEEE 64-bit floats, bit for bit), the
/// simulated time [s] and step, the resolved case JSON, and the sph_version and git_commit of
/// the code that wrote it. A run restarted from a checkpoint with the same code and case
/// reproduces the uninterrupted run exactly.
#include <filesystem>
#include <string>

#include "sph/core/types.hpp"
#include "sph/particles/particle_set.hpp"

namespace sph::io {

/// Version of the checkpoint layout (attribute "format_version").
inline constexpr int kCheckpointFormatVersion = 2;  // 2: per-particle block index

/// What readCheckpoint gives back.
struct CheckpointState {
  ParticleSet particles;
  Real time = 0;   ///< simulated time [s]
  long step = 0;   ///< steps taken
  std::string configJson;  ///< the resolved case the run was started with
  std::string sphVersion;  ///< sph::kVersion of the writer
  std::string gitCommit;   ///< sph::kGitCommit of the writer
  std::string driverState; ///< what the program that wrote it keeps beside the particles ("" when none)
};

/// Writes a checkpoint atomically: into `<file>.tmp`, then renamed onto `file`, so an
/// interrupted write leaves the previous checkpoint intact. The parent folder is created if
/// needed. `driverState`, when not empty, is stored as the attribute "driver_state" (sph-batch:
/// the outcome accumulator of the case in progress, sph/io/outcome_state.hpp).
/// @throws IoError on any file-system or HDF5 failure.
void writeCheckpoint(const std::filesystem::path& file, const ParticleSet& particles, Real time, long step,
                     const std::string& configJson, const std::string& driverState = "");

/// Reads a checkpoint written by writeCheckpoint and restores the particles through
/// ParticleSet::assign (density_rate is restored afterwards).
/// @throws IoError if the file is missing, not an HDF5 file, truncated or damaged, not a
///         checkpoint, or lacks a dataset or attribute, or if the arrays are inconsistent.
CheckpointState readCheckpoint(const std::filesystem::path& file);

}  // namespace sph::io
