#include "sph/diagnostics/outcome_settings.hpp"

#include <sstream>
#include <string>

#include "sph/core/error.hpp"

namespace sph::diagnostics {

namespace {

std::string number(Real value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

void requirePositive(Real value, const char* path, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw ConfigError(path, std::string("must be > 0 and finite ") + unit + ", got " + number(value));
  }
}

}  // namespace

void OutcomeSettings::validate() const {
  requirePositive(linkLengthFactor, "/outcomes/link_length_factor", "[-] (multiple of dx)");
  requirePositive(wallContactFactor, "/outcomes/wall_contact_factor", "[-] (multiple of dx)");
  requirePositive(contactLayerFactor, "/outcomes/contact_layer_factor", "[-] (multiple of dx)");
  if (!(contactQuantile > 0.0 && contactQuantile <= 1.0)) {
    throw ConfigError("/outcomes/contact_quantile", "must be in (0, 1], got " + number(contactQuantile));
  }
  if (!(contactCoverage > 0.0 && contactCoverage <= 1.0)) {
    throw ConfigError("/outcomes/contact_coverage", "must be in (0, 1], got " + number(contactCoverage));
  }
  requirePositive(apexRadiusFactor, "/outcomes/apex_radius_factor", "[-] (multiple of dx)");
  if (!(crownClearanceFactor >= 0.0) || !std::isfinite(crownClearanceFactor)) {
    throw ConfigError("/outcomes/crown_clearance_factor", "must be >= 0 [-] (multiple of dx), got " +
                                                            number(crownClearanceFactor));
  }
  requirePositive(crownTopBandFactor, "/outcomes/crown_top_band_factor", "[-] (multiple of dx)");
  requirePositive(crownBaseBandFactor, "/outcomes/crown_base_band_factor", "[-] (multiple of dx)");
  requirePositive(lamellaBinFactor, "/outcomes/lamella_bin_factor", "[-] (multiple of dx)");
  requirePositive(lamellaLayerFactor, "/outcomes/lamella_layer_factor", "[-] (multiple of dx)");
  if (!(lamellaSearchFrom >= 0.0 && lamellaSearchFrom < 1.0)) {
    throw ConfigError("/outcomes/lamella_search_from", "must be in [0, 1) [-] (fraction of the crown base radius), got " +
                                                         number(lamellaSearchFrom));
  }
  if (minDropletParticles < 1) {
    throw ConfigError("/outcomes/min_droplet_particles", "must be >= 1, got 0");
  }
  requirePositive(crownHeightFraction, "/outcomes/crown_height_fraction", "[-] (multiple of D0)");
  requirePositive(promptSplashTimeStar, "/outcomes/prompt_splash_time_star", "[-]");
  if (!(trackerOverlapFraction > 0.0 && trackerOverlapFraction <= 1.0)) {
    throw ConfigError("/outcomes/tracker_overlap_fraction", "must be in (0, 1], got " + number(trackerOverlapFraction));
  }
  if (!(gravity >= 0.0) || !std::isfinite(gravity)) {
    throw ConfigError("/outcomes/gravity", "must be >= 0 and finite [m/s^2], got " + number(gravity));
  }
}

void validate(const ImpactGeometry& geometry) {
  requirePositive(geometry.dx, "/outcomes/geometry/dx", "[m]");
  requirePositive(geometry.d0, "/outcomes/geometry/d0", "[m]");
  requirePositive(geometry.impactSpeed, "/outcomes/geometry/impact_speed", "[m/s]");
  if (!(geometry.filmThickness >= 0.0) || !std::isfinite(geometry.filmThickness)) {
    throw ConfigError("/outcomes/geometry/film_thickness", "must be >= 0 and finite [m], got " +
                                                             number(geometry.filmThickness));
  }
  if (!std::isfinite(geometry.wallHeight) || !geometry.axis.allFinite()) {
    throw ConfigError("/outcomes/geometry/axis", "wall height and impact axis must be finite [m]");
  }
}

}  // namespace sph::diagnostics
