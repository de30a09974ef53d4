#pragma once
// A coarse impact's β(t*) and H_apex(t*) against its saved answer (tests/apps/data/*.csv,
// columns t_star,beta,H_apex), and the rewrite of that answer with SPH_WRITE_ANSWERS=1.
// Tolerances per frame: |Δβ| ≤ 0.03 + 3 % of β and |ΔH_apex| ≤ Δx/2 — room for the
// summation-order differences of another compiler, far below the change a different physics
// term or wall treatment makes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sph/diagnostics/impact_outcome.hpp"
#include "sph/diagnostics/outcome_series.hpp"

namespace sph::testing {

/// The named column of an accumulator's time series.
inline std::vector<Real> seriesColumn(const diagnostics::ImpactOutcomeAccumulator& outcome, Dimension dim,
                                      const std::string& name) {
  for (const auto& c : diagnostics::seriesColumns(outcome.series(), dim)) {
    if (c.name == name) return c.values;
  }
  ADD_FAILURE() << "no column " << name;
  return {};
}

/// Compares the frames with t* ≤ tStarLast against the answer at `path` (rewriting it first
/// when SPH_WRITE_ANSWERS is set; `title` is its comment line).
inline void expectSavedAnswer(const diagnostics::ImpactOutcomeAccumulator& outcome, Dimension dim, Real dx,
                              const std::string& path, const std::string& title, Real tStarLast) {
  const auto tStar = seriesColumn(outcome, dim, "t_star"), beta = seriesColumn(outcome, dim, "beta"),
             apex = seriesColumn(outcome, dim, "H_apex");
  std::size_t frames = 0;
  while (frames < tStar.size() && tStar[frames] <= tStarLast + 1e-9) ++frames;
  if (std::getenv("SPH_WRITE_ANSWERS") != nullptr) {
    std::ofstream out(path);
    out << "# " << title << "\n";
    out << "t_star,beta,H_apex\n";
    out.precision(10);
    for (std::size_t k = 0; k < frames; ++k) out << tStar[k] << "," << beta[k] << "," << apex[k] << "\n";
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  std::vector<std::vector<Real>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::stringstream ss(line);
    std::vector<Real> row;
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), frames);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE("t* = " + std::to_string(rows[k][0]));
    EXPECT_NEAR(tStar[k], rows[k][0], 1e-9);
    EXPECT_NEAR(beta[k], rows[k][1], 0.03 + 0.03 * rows[k][1]);
    if (std::isfinite(rows[k][2])) {
      EXPECT_NEAR(apex[k], rows[k][2], 0.5 * dx);
    }
  }
}

}  // namespace sph::testing
