#pragma once
// The liquid's particle positions at the instants a capillarity report measures, saved
// beside its result table (one file per run), so that a measure can be changed and the
// numbers recomputed without rerunning the simulations (a 3-D sessile drop is ~10 min).
// File: <table without .csv>_states/<run key, commas as '_'>.csv, columns sample,x,y,z [m].
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sph/simulation/simulation.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace sph::bench {

class LiquidStates {
 public:
  LiquidStates(const std::string& table, std::string key) {
    std::filesystem::path dir(table);
    dir.replace_extension("");
    dir += "_states";
    std::filesystem::create_directories(dir);
    for (char& c : key) {
      if (c == ',') c = '_';
    }
    m_out.open(dir / (key + ".csv"));
    m_out << "sample,x,y,z\n";
  }

  /// Appends the fluid particles' positions of `sim` as sample `sample`.
  void add(int sample, const Simulation& sim) {
    const auto& x = sim.particles().x();
    char line[96];
    for (std::size_t i = 0; i < sim.particles().fluidCount(); ++i) {
      std::snprintf(line, sizeof line, "%d,%.7g,%.7g,%.7g\n", sample, x[i].x(), x[i].y(), x[i].z());
      m_out << line;
    }
  }

 private:
  std::ofstream m_out;
};

/// The protocol both sessile reports (wetting calibration, capillarity checks) read a drop
/// with: settled at least 12 capillary times (3-D: 10) and then until its angle holds
/// (checks::settleAndMeasure), the angle [deg] of its outer layer above a band 2 Δx over the
/// wall at height 0, the five sampled states saved to `states`.
inline checks::SettledAngle settledSessileAngle(Simulation& sim, LiquidStates& states) {
  const bool threeD = sim.config().numerics.dimension == Dimension::Three;
  const double band = 2.0 * sim.config().numerics.spacing;
  return checks::settleAndMeasure(
      sim, threeD ? 10.0 : 12.0,
      [&](const Simulation& s) {
        return (threeD ? checks::sessileContactAngle3D(s, 0.0, band) : checks::sessileContactAngle2D(s, 0.0, band)) *
               180.0 / kPi;
      },
      [&](int sample, const Simulation& s) { states.add(sample, s); });
}

}  // namespace sph::bench
