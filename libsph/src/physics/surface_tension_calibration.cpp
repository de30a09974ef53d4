#include "sph/physics/surface_tension_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "sph/core/error.hpp"

namespace sph::physics {

// The contents of data/calibration/*.csv, compiled in by CMake (calibration_data.cpp.in).
extern const char* const kStrengthCalibrationCsv;
extern const char* const kWettingCalibrationCsv;

namespace {

constexpr Real kRatioTolerance = 1e-9;

std::string formatNumber(Real value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

bool sameKey(const CalibrationKey& a, const CalibrationKey& b) {
  return a.dimension == b.dimension && a.kernel == b.kernel &&
         std::abs(a.smoothingRatio - b.smoothingRatio) < kRatioTolerance &&
         std::abs(a.rangeRatio - b.rangeRatio) < kRatioTolerance;
}

/// Rows of a CSV table as maps from column name to text.
std::vector<std::map<std::string, std::string>> readTable(std::string_view text, const std::string& table) {
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> header;
  std::istringstream in{std::string(text)};
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    std::vector<std::string> cells;
    std::istringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size()) {
      throw Error(table + " line " + std::to_string(lineNumber) + ": " + std::to_string(cells.size()) +
                  " columns, the header has " + std::to_string(header.size()));
    }
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < cells.size(); ++c) row[header[c]] = cells[c];
    row["#line"] = std::to_string(lineNumber);
    rows.push_back(std::move(row));
  }
  return rows;
}

const std::string& cell(const std::map<std::string, std::string>& row, const std::string& column,
                        const std::string& table) {
  const auto it = row.find(column);
  if (it == row.end()) throw Error(table + ": missing column '" + column + "'");
  return it->second;
}

Real number(const std::map<std::string, std::string>& row, const std::string& column, const std::string& table) {
  const std::string& text = cell(row, column, table);
  char* end = nullptr;
  const Real value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    throw Error(table + " line " + row.at("#line") + ": column '" + column + "' is not a finite number: '" + text + "'");
  }
  return value;
}

CalibrationKey readKey(const std::map<std::string, std::string>& row, const std::string& table) {
  CalibrationKey key;
  const Real dim = number(row, "dimension", table);
  if (dim != 2.0 && dim != 3.0) throw Error(table + " line " + row.at("#line") + ": dimension must be 2 or 3");
  key.dimension = dim == 2.0 ? Dimension::Two : Dimension::Three;
  key.kernel = cell(row, "kernel", table);
  key.smoothingRatio = number(row, "smoothing_ratio", table);
  key.rangeRatio = number(row, "range_ratio", table);
  return key;
}

}  // namespace

std::string CalibrationKey::describe() const {
  return std::string(dimension == Dimension::Two ? "2-D" : "3-D") + ", " + kernel + ", h/dx = " +
         formatNumber(smoothingRatio) + ", H/dx = " + formatNumber(rangeRatio);
}

SurfaceTensionCalibration SurfaceTensionCalibration::parse(std::string_view strengthCsv, std::string_view wettingCsv) {
  SurfaceTensionCalibration c;
  const std::string st = "strength calibration";
  for (const auto& row : readTable(strengthCsv, st)) {
    StrengthCalibration s;
    s.key = readKey(row, st);
    s.strengthFactor = number(row, "strength_factor", st);
    s.radiusMin = number(row, "r_over_dx_min", st);
    s.radiusMax = number(row, "r_over_dx_max", st);
    s.spread = number(row, "spread", st);
    s.source = cell(row, "source", st);
    if (!(s.strengthFactor > 0.0)) throw Error(st + " line " + row.at("#line") + ": strength_factor must be > 0");
    c.m_strength.push_back(s);
  }
  const std::string wt = "wetting calibration";
  for (const auto& row : readTable(wettingCsv, wt)) {
    WettingPoint w;
    w.key = readKey(row, wt);
    w.wallRatio = number(row, "wall_ratio", wt);
    w.contactAngle = number(row, "contact_angle_deg", wt) * kPi / 180.0;
    w.radius = number(row, "r_over_dx", wt);
    c.m_wetting.push_back(w);
  }
  return c;
}

SurfaceTensionCalibration SurfaceTensionCalibration::builtIn() {
  return parse(kStrengthCalibrationCsv, kWettingCalibrationCsv);
}

const StrengthCalibration& SurfaceTensionCalibration::strength(const CalibrationKey& key) const {
  for (const auto& s : m_strength) {
    if (sameKey(s.key, key)) return s;
  }
  std::string known;
  for (const auto& s : m_strength) known += (known.empty() ? "" : "; ") + s.key.describe();
  throw ConfigError("/numerics/surface_tension/range_ratio",
                    "no measured surface-tension calibration for " + key.describe() + " (calibrated: " +
                        (known.empty() ? std::string("none") : known) +
                        "); see docs/validation.md §2 for how to measure one");
}

std::vector<WettingPoint> SurfaceTensionCalibration::wetting(const CalibrationKey& key) const {
  std::vector<WettingPoint> points;
  for (const auto& w : m_wetting) {
    if (sameKey(w.key, key)) points.push_back(w);
  }
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.wallRatio < b.wallRatio; });
  return points;
}

std::vector<Real> SurfaceTensionCalibration::wettingResolutions(const CalibrationKey& key) const {
  const std::vector<WettingPoint> points = wetting(key);
  std::vector<Real> radii;
  for (const auto& w : points) {
    const bool known = std::any_of(radii.begin(), radii.end(),
                                   [&](Real r) { return std::abs(r - w.radius) < kRatioTolerance; });
    if (known) continue;
    std::vector<Real> lambdas;  // distinct wall ratios measured at this resolution
    for (const auto& v : points) {
      if (std::abs(v.radius - w.radius) >= kRatioTolerance) continue;
      const bool seen = std::any_of(lambdas.begin(), lambdas.end(),
                                    [&](Real l) { return std::abs(l - v.wallRatio) < kRatioTolerance; });
      if (!seen) lambdas.push_back(v.wallRatio);
    }
    if (lambdas.size() >= 2) radii.push_back(w.radius);
  }
  std::sort(radii.begin(), radii.end());
  return radii;
}

namespace {

/// λ at which the measured curve (λ ascending, θ the mean of the starts) passes through θ.
Real invertCurve(const std::vector<std::pair<Real, Real>>& curve, Real contactAngle, const std::string& where,
                 const std::string& path) {
  const Real degrees = 180.0 / kPi;
  Real lo = curve.front().second, hi = curve.front().second;
  for (const auto& point : curve) {
    lo = std::min(lo, point.second);
    hi = std::max(hi, point.second);
  }
  // Angles within round-off of the measured ends count as inside.
  if (contactAngle < lo && contactAngle > lo - 1e-9) contactAngle = lo;
  if (contactAngle > hi && contactAngle < hi + 1e-9) contactAngle = hi;
  // θ falls as λ rises; walk the segments for the one that brackets the requested angle.
  for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
    const auto [l0, t0] = curve[k];
    const auto [l1, t1] = curve[k + 1];
    if ((contactAngle - t0) * (contactAngle - t1) <= 0.0 && t0 != t1) {
      return l0 + (l1 - l0) * (contactAngle - t0) / (t1 - t0);
    }
  }
  throw ConfigError(path, "must lie in the calibrated range [" + formatNumber(std::round(lo * degrees * 10) / 10) +
                              ", " + formatNumber(std::round(hi * degrees * 10) / 10) + "] deg for " + where +
                              ", got " + formatNumber(contactAngle * degrees));
}

}  // namespace

Real SurfaceTensionCalibration::wallRatio(const CalibrationKey& key, Real contactAngle, Real dropRadiusOverDx,
                                          const std::string& path) const {
  const std::vector<Real> radii = wettingResolutions(key);
  if (radii.empty()) {
    throw ConfigError(path, "no measured wetting calibration for " + key.describe() +
                                "; see docs/validation.md §2 for how to measure one");
  }
  if (!(dropRadiusOverDx > 0.0) || !std::isfinite(dropRadiusOverDx)) {
    throw Error("wetting calibration: the drop resolution R/dx must be > 0, got " + formatNumber(dropRadiusOverDx));
  }
  // λ of the curve measured at drop resolution r.
  const std::vector<WettingPoint> points = wetting(key);
  const auto lambdaAt = [&](Real r) {
    std::vector<std::pair<Real, Real>> curve;  // (λ, θ), the starting shapes averaged
    for (const auto& w : points) {
      if (std::abs(w.radius - r) >= kRatioTolerance) continue;
      if (!curve.empty() && std::abs(curve.back().first - w.wallRatio) < kRatioTolerance) continue;
      Real sum = 0.0;
      int count = 0;
      for (const auto& v : points) {
        if (std::abs(v.radius - r) < kRatioTolerance && std::abs(v.wallRatio - w.wallRatio) < kRatioTolerance) {
          sum += v.contactAngle;
          ++count;
        }
      }
      curve.emplace_back(w.wallRatio, sum / count);
    }
    return invertCurve(curve, contactAngle, key.describe() + " at R/dx = " + formatNumber(r), path);
  };
  if (dropRadiusOverDx <= radii.front()) return lambdaAt(radii.front());
  if (dropRadiusOverDx >= radii.back()) return lambdaAt(radii.back());
  std::size_t k = 0;
  while (radii[k + 1] < dropRadiusOverDx) ++k;
  const Real r0 = radii[k], r1 = radii[k + 1];
  const Real weight = (1.0 / dropRadiusOverDx - 1.0 / r0) / (1.0 / r1 - 1.0 / r0);
  const Real l0 = lambdaAt(r0), l1 = lambdaAt(r1);
  return l0 + weight * (l1 - l0);
}

}  // namespace sph::physics
