// Core validation report (validation.md §2): every check at three resolutions, appended to a
// CSV as each finishes so an interrupted run resumes where it stopped.
//
//   build/release/bench/validation/sph_core_report docs/data/core_validation.csv
//   /usr/bin/python3 bench/validation/core_report.py      # plots + docs/validation.md tables
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "sph/kernel/lattice_sums.hpp"
#include "sph/simulation/standard_cases.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace {

using sph::Real;

// Keys ("check,variant,resolution") already in the CSV.
std::set<std::string> doneKeys(const std::string& path) {
  std::set<std::string> keys;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string a, b, c;
    std::getline(s, a, ',');
    std::getline(s, b, ',');
    std::getline(s, c, ',');
    keys.insert(a + "," + b + "," + c);
  }
  return keys;
}

struct Row {
  std::string check, variant;
  int resolution;
  Real value;       // the measured error
  Real target;      // the validation.md target it is judged against
  std::string unit;
  std::string note;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string csv = argc > 1 ? argv[1] : "docs/data/core_validation.csv";
  std::set<std::string> done = doneKeys(csv);
  if (done.empty()) {
    std::ofstream out(csv);
    out << "check,variant,resolution,value,target,pass,unit,note\n";
  }
  auto run = [&](const std::string& check, const std::string& variant, int resolution,
                 const std::function<Row()>& measure) {
    const std::string key = check + "," + variant + "," + std::to_string(resolution);
    if (done.count(key)) return;
    std::printf("running %s ...\n", key.c_str());
    std::fflush(stdout);
    Row r;
    try {
      r = measure();
    } catch (const std::exception& e) {  // record the failure, keep the other checks
      std::ofstream out(csv, std::ios::app);
      out << key << ",nan,nan,error,-,\"" << e.what() << "\"\n";
      std::printf("  %s failed: %s\n", key.c_str(), e.what());
      return;
    }
    std::ofstream out(csv, std::ios::app);
    out << r.check << "," << r.variant << "," << r.resolution << "," << r.value << "," << r.target << ","
        << (std::abs(r.value) <= r.target ? "pass" : "fail") << "," << r.unit << "," << r.note << "\n";
    std::printf("  %s = %.5g (target %.3g)\n", key.c_str(), r.value, r.target);
  };

  // Kernel lattice sums at h/Δx = 1.3 (the default), 2 and 3.
  for (const char* name : {"cubic-spline", "wendland-c2"}) {
    for (int ratio10 : {13, 20, 30}) {
      run("kernel_sum", std::string(name) + "-3d", ratio10, [&] {
        const Real h = ratio10 / 10.0;
        const auto k = sph::kernel::makeKernel(name, h, sph::Dimension::Three);
        const Real worst = sph::kernel::latticeSums(k, sph::Dimension::Three).sum;
        return Row{"kernel_sum", std::string(name) + "-3d", ratio10, worst, 1e-3, "-", "resolution = 10 h/dx"};
      });
    }
  }
  // Hydrostatic tank: H/Δx = 10, 20, 40, settle 1 s then 1 s window.
  for (const char* wall : {"adami-2012", "dynamic-boundary"}) {
    for (int layers : {10, 20, 40}) {
      run("hydrostatic_pressure", wall, layers, [&] {
        sph::Simulation sim(sph::cases::hydrostaticTank2D(wall, 0.4, layers));
        sim.advanceTo(1.0);
        const auto& x = sim.particles().x();
        const std::vector<sph::Vec3> ref(x.begin(), x.begin() + static_cast<long>(sim.particles().fluidCount()));
        sim.advanceTo(2.0);
        const auto c = sph::checks::hydrostaticCheck(sim, ref, 0.4);
        std::ostringstream note;
        note << "excursion " << c.maxExcursion << " dx; centre drift " << c.centreDrift << " dx";
        return Row{"hydrostatic_pressure", wall, layers, c.maxPressureError, 0.02, "rho g H", note.str()};
      });
    }
  }
  // Poiseuille: L/Δx = 10, 20, 40 at t = 1 s (steady).
  for (int layers : {10, 20, 40}) {
    run("poiseuille_l2", "adami-2012", layers, [&] {
      sph::Simulation sim(sph::cases::poiseuille2D(layers));
      sim.advanceTo(1.0);
      return Row{"poiseuille_l2", "adami-2012", layers, sph::checks::poiseuilleProfileError(sim), 0.02, "-",
                 "steady state t = 1 s"};
    });
  }
  // Taylor–Green, Re = 100: L/Δx = 25, 50, 100, with and without particle shifting.
  for (const char* shifting : {"sun-2017", "none"}) {
    for (int across : {25, 50, 100}) {
      if (std::string(shifting) == "none" && across == 100) continue;
      run("taylor_green_decay", std::string("shifting-") + shifting, across, [&] {
        const auto fit = sph::checks::taylorGreenDecay(across, 100.0, 1.0, 20, shifting);
        std::ostringstream note;
        note << "rate " << fit.rate << " vs " << fit.expected << " 1/s";
        return Row{"taylor_green_decay", std::string("shifting-") + shifting, across, fit.relativeError(), 0.05, "-",
                   note.str()};
      });
    }
  }
  std::printf("all checks in %s\n", csv.c_str());
  return 0;
}
