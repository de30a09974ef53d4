#pragma once
/// @file The time series of an impact as named columns with units (what the batch app writes),
/// and the crown radius law fitted to it.
#include <optional>
#include <string>
#include <vector>

#include "sph/diagnostics/impact_outcome.hpp"

namespace sph::diagnostics {

/// One time-series column: its name in files, its SI unit and one value per frame (NaN where
/// the definition does not apply in that frame).
struct SeriesColumn {
  std::string name;
  std::string unit;
  std::vector<Real> values;
};

/// The columns (names follow the symbols of outcomes.md, as the outcome-table readers of
/// libimpactmodel expect), in this order: t [s], t_star [-], beta [-], D_c [m], H_apex [m],
/// H_c [m], D_top [m], D_base [m], D_lamella [m] (the lamella's edge inside the crown base),
/// main_on_wall [-] (0/1), N_s [-] (droplets in the frame),
/// N_s_counted [-] (distinct droplets so far), N_fragments [-], m_s [kg], m_s_drop [kg],
/// m_s_film [kg], E_k [J], E_p [J], m_liquid [kg], mass_error [-] (liquid mass / first
/// frame's − 1). 2-D energies and masses are per unit depth (units then carry "/m").
std::vector<SeriesColumn> seriesColumns(const std::vector<FrameOutcome>& series, Dimension dimension);

/// One numeric field of the summary row: name in files, SI unit, value (NaN when empty).
struct SummaryField {
  std::string name;
  std::string unit;
  Real value = 0.0;
};

/// The numeric fields of the summary row (names as the libimpactmodel outcome-table readers
/// expect, docs/impact_model.md), in this order: frames, beta_max, t_max [s], t_star_max,
/// beta_max_reached (0/1), H_c_max [m], t_H_max [s], t_star_H_max, crown_formed (0/1),
/// t_contact [s], t_rebound [s], v_rebound [m/s], N_s_counted (distinct droplets over the
/// run), t_first_detachment [s], N_s (droplets in the last frame), N_fragments, m_s [kg],
/// m_s_drop [kg], m_s_film [kg], splashed_mass_fraction, d10 [m], d32 [m], d_max [m],
/// v_n_mean [m/s], v_t_mean [m/s], m_drop [kg], mass_error. The regime and splash kind are
/// strings: regimeName(), splashKindName(). 2-D masses carry "/m".
std::vector<SummaryField> summaryFields(const ImpactSummary& summary, Dimension dimension);

/// Crown radius law R/D0 = C (t* − t0*)^½ (Yarin & Weiss 1995), R = D_base/2.
struct CrownRadiusLaw {
  Real coefficient = 0.0;  ///< C [-]
  Real t0Star = 0.0;       ///< t0* [-]
  std::size_t frames = 0;  ///< frames used
};

/// Least-squares fit of (R/D0)² = C² (t* − t0*) over the frames with a crown base diameter
/// and t* ≥ fromTimeStar (linear in t*, so the fit is exact on data that follow the law).
/// Empty when fewer than 3 frames qualify or the fitted slope is not positive.
std::optional<CrownRadiusLaw> fitCrownRadiusLaw(const std::vector<FrameOutcome>& series,
                                                const ImpactGeometry& geometry, Real fromTimeStar = 0.0);

}  // namespace sph::diagnostics
