#pragma once
// A case in progress, saved at an outcome frame so that a killed batch resumes it there
// instead of from its start: <dir>/partial/<hash>.h5, a checkpoint (sph/io/checkpoint.hpp) of
// the owned particles with the outcome accumulator's state (sph/io/outcome_state.hpp) and the
// wall time spent so far beside them. A resumed case ends as the uninterrupted run (same code,
// same case, same thread count): bit for bit on a whole domain, to round-off between mirror
// planes, whose ghosts the restart rebuilds (the solver's restart guarantees).
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "build_fingerprint.hpp"
#include "sph/diagnostics/impact_outcome.hpp"
#include "sph/io/impact_reader.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph::app {

/// <dir>/partial/<hash>.h5
std::filesystem::path partialPath(const std::filesystem::path& dir, const io::BatchCase& c);

/// Saves the run at the frame just added to `outcome` (atomically: a killed write leaves the
/// previous one). `config` is the resolved case (io::caseToJson(...).dump()); `resumedFrom`
/// the resume points of the run so far (an array, kept for the case's record).
/// @throws IoError
void writePartial(const std::filesystem::path& file, const Simulation& sim,
                  const diagnostics::ImpactOutcomeAccumulator& outcome, double wallSeconds, long wallGuardCorrections,
                  const std::string& config, const nlohmann::json& resumedFrom);

/// What a resumed case starts from.
struct PartialCase {
  InitialState state;
  diagnostics::ImpactOutcomeAccumulator::State outcome;
  double wallSeconds = 0;  ///< wall time of the pieces before [s]
  long wallGuardCorrections = 0;  ///< wall-guard corrections of the pieces before
  nlohmann::json resumedFrom = nlohmann::json::array();  ///< earlier resume points of this run
};

/// The saved state of the case, when `file` exists and was written for this case by a build
/// with this kBuildFingerprint. Otherwise nothing, and `why` says why a file that exists is
/// not used (another case, another solver build, unreadable), so the caller starts afresh and
/// says so.
std::optional<PartialCase> loadPartial(const std::filesystem::path& file, const std::string& config, std::string& why);

}  // namespace sph::app
