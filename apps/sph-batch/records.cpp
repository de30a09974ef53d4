#include "records.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "build_fingerprint.hpp"
#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/diagnostics/outcome_series.hpp"
#include "sph/io/case_reader.hpp"
#include "sph/io/hdf5_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace sph::app {
namespace {

// The outcome definitions a record was measured with; a record of another version runs again.
// 1.1: the 3-D contact diameter is the coverage front (docs/outcome_definitions.md).
// A new reading beside the others (D_lamella, 2026-12-25) changes no definition a record was
// measured with, so it keeps the version: an older record keeps its row, without the column
// (sph_crown_remeasure measures it on the case's snapshots or saves).
constexpr const char* kOutcomeFormatVersion = "1.2";
// The tables' layout. 1.3: every row names the build that made its record (sph_version,
// git_commit, build_fingerprint) and no header names the build that wrote the table, so a
// rerun that runs nothing rewrites the tables byte for byte.
constexpr const char* kTableFormatVersion = "1.3";

/// Numbers as JSON, NaN and infinities as null (a missing value for every reader).
json number(Real v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// Which build made a record: its top-level keys, repeated in its table row.
constexpr const char* kProvenanceKeys[] = {"sph_version", "git_commit", "build_fingerprint"};

fs::path temporaryName(const fs::path& file) {
  return file.parent_path() / (file.filename().string() + ".tmp." + std::to_string(::getpid()));
}

/// Input columns (name, unit) then the dimensionless groups.
const std::vector<Column>& inputColumns() {
  static const std::vector<Column> cols{
      {"case", ""},         {"index", "-"},     {"status", ""},       {"message", ""},
      {"hash", ""},         {"source", ""},     {"dimension", "-"},   {"liquid", ""},
      {"D", "m"},           {"D0", "m"},        {"U", "m/s"},         {"U_t", "m/s"},
      {"rho", "kg/m^3"},    {"mu", "Pa s"},     {"sigma", "N/m"},     {"theta_deg", "deg"},
      {"h_f", "m"},         {"dx", "m"},        {"resolution", "-"},  {"c0", "m/s"},
      {"N_drop", "-"},      {"N_film", "-"},    {"N_wall", "-"},      {"t_star_end", "-"},
      {"We", "-"},          {"Re", "-"},        {"Oh", "-"},          {"K", "-"},
      {"delta", "-"},       {"beta_laan", "-"}, {"K_cossali", "-"},   {"regime", ""},
      {"splash_kind", ""}};
  return cols;
}

json inputsOf(const io::BatchCase& c, const ImpactCase* b) {
  const ImpactSpec& s = c.spec;
  json row;
  row["case"] = c.name;
  row["index"] = c.index;
  row["hash"] = c.hash;
  row["source"] = c.source;
  row["dimension"] = toInt(s.dimension);
  row["liquid"] = s.liquid.name;
  row["D"] = s.diameter;
  row["rho"] = s.liquid.density;
  row["mu"] = s.liquid.viscosity;
  row["sigma"] = s.liquid.surfaceTension;
  row["theta_deg"] = s.contactAngle * 180.0 / kPi;
  row["resolution"] = s.resolution;
  row["t_star_end"] = s.endTimeStar;
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  row["D0"] = number(b ? b->effectiveDiameter : nan);
  row["U"] = number(b ? b->normalSpeed : s.speed * std::cos(s.impactAngle));
  row["U_t"] = number(b ? b->tangentialSpeed : s.speed * std::sin(s.impactAngle));
  row["h_f"] = number(b ? b->filmThickness : s.filmThickness);
  row["dx"] = s.diameter / s.resolution;
  row["c0"] = number(b ? b->soundSpeed : nan);
  row["N_drop"] = b ? json(b->dropParticles) : json(nullptr);
  row["N_film"] = b ? json(b->filmParticles) : json(nullptr);
  row["N_wall"] = b ? json(b->wallParticles) : json(nullptr);
  if (b) {
    row["We"] = number(b->groups.we);
    row["Re"] = number(b->groups.re);
    row["Oh"] = number(b->groups.oh);
    row["K"] = number(b->groups.k);
    row["delta"] = number(b->groups.delta);
    row["beta_laan"] = b->filmLayers == 0 ? number(laanMaxSpread(b->groups.we, b->groups.re)) : json(nullptr);
    row["K_cossali"] = b->filmLayers > 0 ? number(cossaliSplashThreshold(b->groups.delta)) : json(nullptr);
  } else {
    for (const char* k : {"We", "Re", "Oh", "K", "delta", "beta_laan", "K_cossali"}) row[k] = nullptr;
  }
  row["regime"] = nullptr;
  row["splash_kind"] = nullptr;
  for (const auto& [key, value] : c.groupValues.items()) row["sweep_" + key] = value;
  return row;
}

std::vector<diagnostics::SummaryField> summaryTemplate() {
  return diagnostics::summaryFields(diagnostics::ImpactSummary{}, Dimension::Three);
}

json baseRecord(const io::BatchCase& c, const ImpactCase* b) {
  json rec;
  rec["format"] = "sph-batch-case";
  rec["format_version"] = kOutcomeFormatVersion;
  rec["sph_version"] = kVersion;
  rec["git_commit"] = kGitCommit;
  rec["build_fingerprint"] = kBuildFingerprint;
  rec["hash"] = c.hash;
  rec["name"] = c.name;
  rec["impact"] = c.resolved;
  if (b) rec["case"] = io::caseToJson(b->config);
  json row = inputsOf(c, b);
  for (const auto& f : summaryTemplate()) row[f.name] = nullptr;
  row["wall_time_s"] = nullptr;
  row["steps"] = nullptr;
  row["wall_guard_corrections"] = nullptr;
  rec["row"] = std::move(row);
  rec["time_series"] = json::object();
  rec["series_units"] = json::object();
  return rec;
}

std::string csvField(const json& v) {
  if (v.is_null()) return "nan";
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
    return buf;
  }
  if (v.is_number()) return v.dump();
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += "\"\"";
    else if (ch == '\n' || ch == '\r') q += ' ';
    else q += ch;
  }
  return q + "\"";
}

}  // namespace

void writeFileAtomically(const fs::path& file, const std::string& text) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  const fs::path tmp = temporaryName(file);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw IoError("cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw IoError("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
}

json pendingRecord(const io::BatchCase& c, const ImpactCase* built) {
  json rec = baseRecord(c, built);
  rec["row"]["status"] = "pending";
  rec["row"]["message"] = "";
  return rec;
}

json finishedRecord(const io::BatchCase& c, const ImpactCase* built, const diagnostics::ImpactOutcomeAccumulator* outcome,
                    const std::string& status, const std::string& message, double wallSeconds, long steps,
                    long wallGuardCorrections) {
  json rec = baseRecord(c, built);
  json& row = rec["row"];
  row["status"] = status;
  row["message"] = message;
  row["wall_time_s"] = wallSeconds;
  row["steps"] = steps;
  row["wall_guard_corrections"] = wallGuardCorrections;
  if (outcome != nullptr && built != nullptr && !outcome->series().empty()) {
    const Dimension dim = built->spec.dimension;
    // A failed case keeps its time series (what happened up to the failure) but reports no
    // summary outcomes: they would look like results.
    if (status == "ok") {
      const diagnostics::ImpactSummary s = outcome->summary();
      for (const auto& f : diagnostics::summaryFields(s, dim)) row[f.name] = number(f.value);
      row["regime"] = std::string(diagnostics::regimeName(s.regime));
      row["splash_kind"] = std::string(diagnostics::splashKindName(s.splashKind));
    }
    for (const auto& col : diagnostics::seriesColumns(outcome->series(), dim)) {
      json values = json::array();
      for (const Real v : col.values) values.push_back(number(v));
      rec["time_series"][col.name] = std::move(values);
      rec["series_units"][col.name] = col.unit;
    }
  }
  return rec;
}

fs::path recordPath(const fs::path& dir, const io::BatchCase& c) { return dir / "cases" / (c.hash + ".json"); }

std::optional<json> loadRecord(const fs::path& dir, const io::BatchCase& c) {
  std::ifstream in(recordPath(dir, c));
  if (!in) return std::nullopt;
  try {
    json rec = json::parse(in);
    if (rec.value("hash", "") != c.hash || !rec.contains("row")) return std::nullopt;
    // A record of another outcome format measured with other definitions: the case runs
    // again, so that one table never mixes them.
    if (rec.value("format_version", "") != kOutcomeFormatVersion) return std::nullopt;
    // The hash is the resolved inputs (the name included), not the case's place in the
    // batch, so a record outlives a reordered batch file; its position and sweep are this
    // batch's. A stale index would put two cases under one HDF5 group after a reorder.
    rec["row"]["index"] = c.index;
    rec["row"]["source"] = c.source;
    // A record from before the wall guard (sph/boundary/wall_guard.hpp) existed: null, not 0,
    // since nobody counted.
    if (!rec["row"].contains("wall_guard_corrections")) rec["row"]["wall_guard_corrections"] = nullptr;
    return rec;
  } catch (const json::exception&) {
    return std::nullopt;  // unreadable: the case runs again
  }
}

namespace {

/// The row of a record as the tables show it: its provenance (written at the record's top
/// level) beside its outcomes. A record from before the fingerprint existed has none, and a
/// pending case has not been made by any build yet: null.
json tableRow(const json& record) {
  json row = record["row"];
  const bool made = row.value("status", "") != "pending";
  for (const char* k : kProvenanceKeys) row[k] = made && record.contains(k) ? record[k] : json(nullptr);
  return row;
}

/// The versions the records were made with, as one text ("0.1.0", or "0.1.0, 0.2.0").
std::string recordVersions(const std::vector<json>& records) {
  std::set<std::string> versions;
  for (const json& rec : records) {
    if (rec.contains("sph_version") && rec["sph_version"].is_string()) versions.insert(rec["sph_version"]);
  }
  std::string out;
  for (const std::string& v : versions) out += (out.empty() ? "" : ", ") + v;
  return out.empty() ? std::string(kVersion) : out;
}

}  // namespace

void storeRecord(const fs::path& dir, const io::BatchCase& c, const json& record) {
  writeFileAtomically(recordPath(dir, c), record.dump(1) + "\n");
}

const std::vector<Column>& tableColumns() {
  static const std::vector<Column> cols = [] {
    std::vector<Column> out = inputColumns();
    for (const auto& f : summaryTemplate()) out.push_back({f.name, f.unit});
    out.push_back({"wall_time_s", "s"});
    out.push_back({"steps", "-"});
    out.push_back({"wall_guard_corrections", "-"});
    for (const char* k : kProvenanceKeys) out.push_back({k, ""});
    return out;
  }();
  return cols;
}

void writeTables(const fs::path& dir, const io::BatchSpec& batch, const std::vector<json>& records) {
  const auto& cols = tableColumns();
  json units = json::object();
  for (const auto& c : cols) units[c.name] = c.unit;
  const std::string note = "2-D cases: masses per unit depth (kg/m); D0 is the diameter of the disc of the drop's area";

  // CSV: '#' comment lines (the impact-fit reader skips them), a header, one row per case.
  std::ostringstream csv;
  const std::string versions = recordVersions(records);
  csv << "# sph-batch outcomes, format_version " << kTableFormatVersion << ", outcome_format_version "
      << kOutcomeFormatVersion << ", sph_version " << versions << ", batch " << batch.name << "\n";
  csv << "# units:";
  for (const auto& c : cols) csv << " " << c.name << "[" << (c.unit.empty() ? "text" : c.unit) << "]";
  csv << "\n# " << note << "\n";
  for (std::size_t k = 0; k < cols.size(); ++k) csv << (k ? "," : "") << cols[k].name;
  csv << "\n";
  for (const json& rec : records) {
    const json row = tableRow(rec);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      csv << (k ? "," : "") << (row.contains(cols[k].name) ? csvField(row[cols[k].name]) : "nan");
    }
    csv << "\n";
  }

  // JSON: the rows flat (as the impact-fit reader wants) plus each case's time series.
  json cases = json::array();
  for (const json& rec : records) {
    json row = tableRow(rec);
    row["time_series"] = rec["time_series"];
    cases.push_back(std::move(row));
  }
  // sph_version / solver_version: the versions that made the records (the impact fit quotes
  // solver_version); which commit and build made each record is in its row.
  json doc{{"format", "sph-batch-outcomes"},   {"format_version", kTableFormatVersion},
           {"outcome_format_version", kOutcomeFormatVersion}, {"solver_version", versions},
           {"sph_version", versions},       {"batch", batch.name},                   {"description", batch.description},
           {"units", units},                {"note", note},                          {"cases", std::move(cases)}};
  if (!records.empty()) doc["series_units"] = records.front()["series_units"];

  fs::create_directories(dir);
  writeFileAtomically(dir / "outcomes.csv", csv.str());
  writeFileAtomically(dir / "outcomes.json", doc.dump(1) + "\n");

  // HDF5: /cases/case_<index> per case, one dataset per series column with its unit.
  const fs::path h5 = dir / "outcomes_series.h5";
  const fs::path tmp = temporaryName(h5);
  {
    io::hdf5::File file = io::hdf5::File::create(tmp);
    file.setStringAttribute("format", "sph-batch-series");
    file.setStringAttribute("format_version", kTableFormatVersion);
    file.setStringAttribute("outcome_format_version", kOutcomeFormatVersion);
    file.setStringAttribute("sph_version", versions);
    file.setStringAttribute("batch", batch.name);
    file.setStringAttribute("note", note);
    io::hdf5::Group all = file.createGroup("cases");
    for (const json& rec : records) {
      const json& row = rec["row"];
      char name[32];
      std::snprintf(name, sizeof name, "case_%04zu", row["index"].get<std::size_t>());
      io::hdf5::Group g = all.createGroup(name);
      g.setStringAttribute("name", rec["name"].get<std::string>());
      g.setStringAttribute("hash", rec["hash"].get<std::string>());
      g.setStringAttribute("status", row["status"].get<std::string>());
      g.setStringAttribute("impact", rec["impact"].dump());
      for (const char* k : kProvenanceKeys) {
        if (rec.contains(k) && rec[k].is_string()) g.setStringAttribute(k, rec[k].get<std::string>());
      }
      json seriesUnits = json::object();
      for (const auto& [col, values] : rec["time_series"].items()) {
        std::vector<double> v;
        v.reserve(values.size());
        for (const json& x : values) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
        io::hdf5::Dataset d = g.writeReals(col, v);
        const std::string unit = rec["series_units"].value(col, "");
        d.setStringAttribute("unit", unit);
        seriesUnits[col] = unit;
      }
      g.setStringAttribute("units", seriesUnits.dump());
    }
    file.close();
  }
  std::error_code ec;
  fs::rename(tmp, h5, ec);
  if (ec) throw IoError("cannot rename " + tmp.string() + " to " + h5.string() + ": " + ec.message());
}

}  // namespace sph::app
