// sph_consumer: a program built against the installed sph package (find_package(sph)).
//
//   sph_consumer data/cases/hydrostatic_tank_2d.json /tmp/consumer_out
//   sph_consumer tests/cli/cases/dam_break_small_2d.json /tmp/consumer_out
//
// Builds a 2-D case in code (100 fluid particles in an open tank), runs 5 steps, writes and
// reads back one snapshot (sph::io, HDF5), reads the case file given (sph::io::readCaseFile),
// and checks that a bad case throws sph::ConfigError naming its JSON pointer. Exit code 0
// when every check holds, 1 otherwise, with the reason on stderr.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/case_reader.hpp"
#include "sph/io/hdf5_file.hpp"
#include "sph/io/snapshot_writer.hpp"
#include "sph/simulation/simulation.hpp"

namespace {

/// Thrown by check(); caught in main.
struct CheckFailed {
  std::string what;
};

void check(bool ok, const std::string& what) {
  if (!ok) throw CheckFailed{what};
}

/// 10 × 10 fluid particles (Δx = 0.01 m) at hydrostatic rest in an open tank.
sph::CaseConfig smallTank() {
  sph::CaseConfig c;
  c.name = "consumer-tank-2d";
  c.numerics.dimension = sph::Dimension::Two;
  c.numerics.spacing = 0.01;
  c.gravity = sph::defaultGravity(sph::Dimension::Two);
  c.fluid.soundSpeed = 10.0;
  sph::scenario::FluidBlock water;
  water.min = sph::Vec3(0, 0, 0);
  water.max = sph::Vec3(0.1, 0.1, 0);
  water.hydrostatic = true;
  c.geometry.fluid.push_back(water);
  sph::scenario::WallBlock tank;
  tank.min = sph::Vec3(0, 0, 0);
  tank.max = sph::Vec3(0.1, 0.15, 0);
  tank.faces = {true, true, true, false, false, false};
  c.geometry.walls.push_back(tank);
  c.geometry.domain.min = sph::Vec3(-0.05, -0.05, 0);
  c.geometry.domain.max = sph::Vec3(0.15, 0.2, 0);
  c.run.endTime = 0.1;
  return c;
}

int run(const std::filesystem::path& caseFile, const std::filesystem::path& outDir) {
  std::printf("sph %s (%s)\n", sph::kVersion, sph::kGitCommit);

  // Core: a programmatic case, five steps.
  const sph::CaseConfig config = smallTank();
  sph::Simulation sim(config);
  check(sim.particles().fluidCount() == 100, "expected 100 fluid particles, got " +
                                                 std::to_string(sim.particles().fluidCount()));
  for (int i = 0; i < 5; ++i) sim.step();
  check(sim.stepCount() == 5, "expected 5 steps");
  check(sim.time() > 0 && std::isfinite(sim.time()), "time did not advance");
  for (const auto& x : sim.particles().x()) check(x.allFinite(), "non-finite position");
  std::printf("5 steps: t = %g s, %zu particles\n", sim.time(), sim.particles().size());

  // io: one snapshot through HDF5, read back.
  {
    sph::io::SnapshotSeries series(outDir, sph::io::RunMetadata{sph::io::caseToJson(config).dump()},
                                   config.numerics.dimension);
    series.write(sim.particles(), sim.time(), sim.stepCount());
    auto file = sph::io::hdf5::File::openReadOnly(series.snapshotPath(0));
    check(file.intAttribute("particle_count") == static_cast<std::int64_t>(sim.particles().size()),
          "snapshot particle_count differs");
    check(file.readVec3s("position").size() == sim.particles().size(), "snapshot position size differs");
  }

  // io: a case file from disk.
  const sph::CaseConfig fromFile = sph::io::readCaseFile(caseFile);
  check(fromFile.run.endTime > 0, "case file without end_time");
  std::printf("read case '%s' from %s\n", fromFile.name.c_str(), caseFile.string().c_str());

  // Errors cross the library boundary as the documented types.
  nlohmann::json bad = sph::io::caseToJson(config);
  bad["numerics"]["spacing"] = -0.01;
  try {
    (void)sph::io::parseCase(bad);
    check(false, "a negative spacing was accepted");
  } catch (const sph::ConfigError& e) {
    check(e.path() == "/numerics/spacing", "ConfigError path is '" + e.path() + "'");
  }
  std::printf("ok\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: sph_consumer CASE.json OUTPUT_DIR\n");
    return 2;
  }
  try {
    return run(argv[1], argv[2]);
  } catch (const CheckFailed& f) {
    std::fprintf(stderr, "sph_consumer: check failed: %s\n", f.what.c_str());
  } catch (const sph::Error& e) {
    std::fprintf(stderr, "sph_consumer: %s\n", e.what());
  }
  return 1;
}
