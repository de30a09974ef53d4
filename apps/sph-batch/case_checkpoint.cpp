#include "case_checkpoint.hpp"

#include <nlohmann/json.hpp>

#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/checkpoint.hpp"
#include "sph/io/outcome_state.hpp"

namespace sph::app {

using nlohmann::json;

std::filesystem::path partialPath(const std::filesystem::path& dir, const io::BatchCase& c) {
  return dir / "partial" / (c.hash + ".h5");
}

void writePartial(const std::filesystem::path& file, const Simulation& sim,
                  const diagnostics::ImpactOutcomeAccumulator& outcome, double wallSeconds, long wallGuardCorrections,
                  const std::string& config, const json& resumedFrom) {
  const json driver = {{"outcome", io::outcomeStateToJson(outcome.state())},
                       {"wall_time_s", wallSeconds},
                       {"wall_guard_corrections", wallGuardCorrections},
                       {"resumed_from", resumedFrom},
                       {"build_fingerprint", kBuildFingerprint}};
  // Mirror ghosts are rebuilt from the owned particles on restart (as sph-run's checkpoints).
  const ParticleSet owned = sim.particles().ghostCount() == 0 ? sim.particles() : sim.ownedParticles();
  io::writeCheckpoint(file, owned, sim.time(), sim.stepCount(), config, driver.dump());
}

std::optional<PartialCase> loadPartial(const std::filesystem::path& file, const std::string& config, std::string& why) {
  why.clear();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  try {
    io::CheckpointState cp = io::readCheckpoint(file);
    if (cp.configJson != config) {
      why = "it was written for other inputs";
      return std::nullopt;
    }
    if (cp.driverState.empty()) {
      why = "it holds no outcome state";
      return std::nullopt;
    }
    const json driver = json::parse(cp.driverState);
    // The restart is exact only with the same code: a partial case of another build is rerun
    // from its start rather than finished by a different solver. Saves from before the
    // fingerprint have none and count as another build.
    const std::string fingerprint = driver.value("build_fingerprint", std::string("none"));
    if (cp.sphVersion != kVersion || fingerprint != kBuildFingerprint) {
      why = "it was written by another build (sph " + cp.sphVersion + ", commit " + cp.gitCommit + ", build " +
            fingerprint + "), this is sph " + kVersion + ", commit " + kGitCommit + ", build " + kBuildFingerprint;
      return std::nullopt;
    }
    PartialCase p;
    p.outcome = io::outcomeStateFromJson(driver.at("outcome"));
    p.wallSeconds = driver.at("wall_time_s").get<double>();
    p.wallGuardCorrections = driver.value("wall_guard_corrections", 0L);
    p.resumedFrom = driver.at("resumed_from");
    p.state = InitialState{std::move(cp.particles), cp.time, cp.step, true};
    return p;
  } catch (const std::exception& e) {
    why = std::string("it cannot be read: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace sph::app
