#pragma once
// The code a sph-batch binary runs, for its saves (case_checkpoint.hpp) and records.

namespace sph::app {

/// The hash of the sources compiled into sph-batch and of the compiler settings (generated on
/// every build by cmake/SourceFingerprint.cmake). A save is finished only by a build with the
/// same fingerprint: the same code, so the restart is exact. It is not the git commit, which
/// changes with every commit (a docs edit would orphan a case hours into its run) and says
/// only "-dirty" for any uncommitted edit (two different solvers would pass as one).
extern const char* const kBuildFingerprint;

}  // namespace sph::app
