// How the coarse 3-D dry-wall impact of the default suite (DryWallImpact3D: water, D = 2 mm,
// U = 2 m/s, D/Δx = 16, quarter domain, t* = 3) answers the wall ratio λ, which the wetting
// calibration sets from θ: β_max for each λ given, the wall's λ set directly
// (WallBlock::wallRatioOverride) instead of from the table. docs/validation.md §2,
// "Wetting (3-D)", uses it to show that β_max at this resolution scatters with λ.
//
//   build/release/bench/validation/sph_wall_ratio_sensitivity 0.44,0.482,0.50,0.523 [D/dx]
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s LAMBDA[,LAMBDA...] [D/dx]\n", argv[0]);
    return 2;
  }
  const int resolution = argc > 2 ? std::atoi(argv[2]) : 16;
  std::stringstream list(argv[1]);
  std::printf("lambda,beta_max,t_star_at_max,beta_laan\n");
  for (std::string item; std::getline(list, item, ',');) {
    sph::ImpactSpec s;
    s.dimension = sph::Dimension::Three;
    s.diameter = 2.0e-3;
    s.speed = 2.0;
    s.resolution = resolution;
    s.endTimeStar = 3.0;
    s.outputIntervalStar = 0.1;
    s.mirrorSymmetry = true;
    sph::ImpactCase c = sph::buildImpactCase(s);
    const double lambda = std::stod(item);
    for (auto& wall : c.config.geometry.walls) wall.wallRatioOverride = lambda;
    sph::diagnostics::ImpactOutcomeAccumulator outcome(c.geometry, c.settings);
    (void)sph::runImpact(c, outcome);
    const auto sum = outcome.summary();
    std::printf("%g,%.4f,%.2f,%.4f\n", lambda, sum.betaMax, sum.betaMaxTimeStar,
                sph::laanMaxSpread(c.groups.we, c.groups.re));
    std::fflush(stdout);
  }
  return 0;
}
