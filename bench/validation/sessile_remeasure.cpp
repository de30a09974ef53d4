// Recomputes the contact angles of a sessile-drop table from the liquid states its runs saved
// (liquid_states.hpp), with today's sph::checks::sessileContactAngle(): a change of the
// measure needs no rerun of the simulations. Works on the tables of sph_wetting_report
// (key range_ratio,r_over_dx,wall_ratio,start; column contact_angle_deg) and of
// sph_capillarity_report (key check,r_over_dx,target; sessile_angle rows; column value).
// Each angle is the mean over the saved samples, as the reports take it; a row recorded as
// nan (the drop wetted out to the plate's edge) stays nan; a row without states is left as
// it is and reported.
//
//   build/release/bench/validation/sph_sessile_remeasure docs/data/sessile_3d.csv 3
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "resumable_csv.hpp"
#include "sph/simulation/validation_checks.hpp"

namespace {

// sample → positions, from a states file; empty if there is none.
std::map<int, std::vector<sph::Vec3>> readStates(const std::filesystem::path& file) {
  std::map<int, std::vector<sph::Vec3>> samples;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    int sample = 0;
    double x = 0, y = 0, z = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf", &sample, &x, &y, &z) == 4) samples[sample].emplace_back(x, y, z);
  }
  return samples;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TABLE.csv DIMENSION(2|3)\n", argv[0]);
    return 2;
  }
  const std::string table = argv[1];
  const sph::Dimension dimension = std::string(argv[2]) == "3" ? sph::Dimension::Three : sph::Dimension::Two;
  std::filesystem::path statesDir(table);
  statesDir.replace_extension("");
  statesDir += "_states";

  std::ifstream in(table);
  std::string header;
  if (!std::getline(in, header)) {
    std::fprintf(stderr, "%s: empty or missing\n", table.c_str());
    return 1;
  }
  const std::vector<std::string> columns = sph::bench::splitCommas(header);
  const bool capillarity = !columns.empty() && columns[0] == "check";
  const std::size_t keyColumns = capillarity ? 3 : 4, resolutionColumn = 1;
  std::size_t angleColumn = columns.size();
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] == (capillarity ? "value" : "contact_angle_deg")) angleColumn = k;
  }
  if (angleColumn == columns.size()) {
    std::fprintf(stderr, "%s: no angle column in the header '%s'\n", table.c_str(), header.c_str());
    return 1;
  }

  std::vector<std::string> out{header};
  int changed = 0, missing = 0;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells = sph::bench::splitCommas(line);
    if (cells.size() <= angleColumn || (capillarity && cells[0] != "sessile_angle") ||
        std::isnan(std::stod(cells[angleColumn]))) {
      out.push_back(line);
      continue;
    }
    std::string key;
    for (std::size_t k = 0; k < keyColumns; ++k) key += (k ? "_" : "") + cells[k];
    const auto samples = readStates(statesDir / (key + ".csv"));
    if (samples.empty()) {
      std::printf("%-28s no states, kept %s\n", key.c_str(), cells[angleColumn].c_str());
      ++missing;
      out.push_back(line);
      continue;
    }
    const double dx = 1.0 / std::stod(cells[resolutionColumn]);  // every sessile case has R = 1
    double sum = 0.0;
    for (const auto& [sample, liquid] : samples) {
      sum += sph::checks::sessileContactAngle(liquid, dx, dimension, 0.0, 2.0 * dx);
    }
    const double theta = sum / static_cast<double>(samples.size()) * 180.0 / sph::kPi;
    std::printf("%-28s %8s -> %.4g deg\n", key.c_str(), cells[angleColumn].c_str(), theta);
    std::ostringstream value;
    value << theta;
    cells[angleColumn] = value.str();
    std::string row;
    for (std::size_t k = 0; k < cells.size(); ++k) row += (k ? "," : "") + cells[k];
    out.push_back(row);
    ++changed;
  }
  in.close();
  const std::string temporary = table + ".tmp";
  {
    std::ofstream write(temporary);
    for (const std::string& row : out) write << row << "\n";
  }
  std::filesystem::rename(temporary, table);
  std::printf("%d rows remeasured, %d without states\n", changed, missing);
  return 0;
}
