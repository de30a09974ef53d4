#include "sph/diagnostics/outcome_series.hpp"

#include <cmath>
#include <limits>

namespace sph::diagnostics {

std::vector<SeriesColumn> seriesColumns(const std::vector<FrameOutcome>& series, Dimension dimension) {
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  const bool two = dimension == Dimension::Two;
  const std::string perDepth = two ? "/m" : "";
  std::vector<SeriesColumn> cols{
      {"t", "s", {}},
      {"t_star", "-", {}},
      {"beta", "-", {}},
      {"D_c", "m", {}},
      {"H_apex", "m", {}},
      {"H_c", "m", {}},
      {"D_top", "m", {}},
      {"D_base", "m", {}},
      {"D_lamella", "m", {}},
      {"main_on_wall", "-", {}},
      {"N_s", "-", {}},
      {"N_s_counted", "-", {}},
      {"N_fragments", "-", {}},
      {"N_deposited", "-", {}},
      {"m_s", "kg" + perDepth, {}},
      {"m_s_drop", "kg" + perDepth, {}},
      {"m_s_film", "kg" + perDepth, {}},
      {"E_k", "J" + perDepth, {}},
      {"E_p", "J" + perDepth, {}},
      {"m_liquid", "kg" + perDepth, {}},
      {"mass_error", "-", {}},
  };
  const Real firstMass = series.empty() ? 0.0 : series.front().energies.liquidMass;
  for (const FrameOutcome& f : series) {
    const Real values[] = {
        f.time,
        f.timeStar,
        f.beta,
        f.contactDiameter,
        f.apexHeight.value_or(nan),
        f.crown ? f.crown->height : nan,
        f.crown ? f.crown->topDiameter : nan,
        f.crown && f.crown->baseDiameter ? *f.crown->baseDiameter : nan,
        f.crown && f.crown->lamellaEdgeDiameter ? *f.crown->lamellaEdgeDiameter : nan,
        f.mainTouchesWall ? 1.0 : 0.0,
        static_cast<Real>(f.droplets.droplets.size()),
        static_cast<Real>(f.dropletsCounted),
        static_cast<Real>(f.droplets.fragments),
        static_cast<Real>(f.droplets.deposited),
        f.droplets.splashedMass,
        f.droplets.splashedDropMass,
        f.droplets.splashedFilmMass,
        f.energies.kinetic,
        f.energies.potential,
        f.energies.liquidMass,
        firstMass > 0.0 ? f.energies.liquidMass / firstMass - 1.0 : nan,
    };
    for (std::size_t c = 0; c < cols.size(); ++c) cols[c].values.push_back(values[c]);
  }
  return cols;
}

std::vector<SummaryField> summaryFields(const ImpactSummary& s, Dimension dimension) {
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  const std::string kg = dimension == Dimension::Two ? "kg/m" : "kg";
  auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  auto count = [](std::size_t n) { return static_cast<Real>(n); };
  return {
      {"frames", "-", count(s.frames)},
      {"beta_max", "-", s.betaMax},
      {"t_max", "s", s.betaMaxTime},
      {"t_star_max", "-", s.betaMaxTimeStar},
      {"beta_max_reached", "-", flag(s.betaMaxReached)},
      {"H_c_max", "m", s.crownHeightMax},
      {"t_H_max", "s", s.crownHeightMaxTime},
      {"t_star_H_max", "-", s.crownHeightMaxTimeStar},
      {"crown_formed", "-", flag(s.crownFormed)},
      {"t_contact", "s", s.contactTime.value_or(nan)},
      {"t_rebound", "s", s.reboundTime.value_or(nan)},
      {"v_rebound", "m/s", s.reboundVelocity.value_or(nan)},
      {"N_s_counted", "-", count(s.dropletsCounted)},
      {"t_first_detachment", "s", s.firstDetachmentTime.value_or(nan)},
      {"N_s", "-", count(s.finalDroplets.droplets.size())},
      {"N_fragments", "-", count(s.finalDroplets.fragments)},
      {"N_deposited", "-", count(s.finalDroplets.deposited)},
      {"m_deposited", kg, s.finalDroplets.depositedMass},
      {"m_s", kg, s.finalDroplets.splashedMass},
      {"m_s_drop", kg, s.finalDroplets.splashedDropMass},
      {"m_s_film", kg, s.finalDroplets.splashedFilmMass},
      {"splashed_mass_fraction", "-", s.splashedMassFraction},
      {"d10", "m", s.finalStatistics.d10},
      {"d32", "m", s.finalStatistics.d32},
      {"d_max", "m", s.finalStatistics.dMax},
      {"v_n_mean", "m/s", s.finalStatistics.meanNormalSpeed},
      {"v_t_mean", "m/s", s.finalStatistics.meanTangentialSpeed},
      {"m_drop", kg, s.dropMass},
      {"mass_error", "-", s.massError},
  };
}

std::optional<CrownRadiusLaw> fitCrownRadiusLaw(const std::vector<FrameOutcome>& series,
                                                const ImpactGeometry& geometry, Real fromTimeStar) {
  // Linear least squares y = a + b t* with y = (R/D0)²; then C = √b, t0* = −a/b.
  Real n = 0.0, st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
  std::size_t frames = 0;
  for (const FrameOutcome& f : series) {
    if (!f.crown || !f.crown->baseDiameter || f.timeStar < fromTimeStar) continue;
    const Real r = 0.5 * *f.crown->baseDiameter / geometry.d0;
    const Real y = r * r;
    n += 1.0;
    st += f.timeStar;
    sy += y;
    stt += f.timeStar * f.timeStar;
    sty += f.timeStar * y;
    ++frames;
  }
  if (frames < 3) return std::nullopt;
  const Real det = n * stt - st * st;
  if (!(det > 0.0)) return std::nullopt;
  const Real b = (n * sty - st * sy) / det;
  const Real a = (sy - b * st) / n;
  if (!(b > 0.0)) return std::nullopt;
  return CrownRadiusLaw{std::sqrt(b), -a / b, frames};
}

}  // namespace sph::diagnostics
