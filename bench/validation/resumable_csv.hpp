#pragma once
// A result table that validation reports append to one row per finished run, so a report
// that is stopped resumes where it stopped: a run whose key (its first `keyColumns` cells)
// is already in the file is skipped. The header is written only when the file is missing or
// empty, so several processes can share one table by each taking a part of a sweep (each row
// is one short append).
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace sph::bench {

/// The comma-separated items of `text`: a CSV line's cells, or a command-line list such as
/// "16,24,32" (no quoting: the tables and lists of these reports hold none).
inline std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

class ResumableCsv {
 public:
  ResumableCsv(std::string path, const std::string& header, int keyColumns) : m_path(std::move(path)) {
    std::ifstream in(m_path);
    std::string line;
    if (!std::getline(in, line) || line.empty()) {
      std::ofstream(m_path) << header << "\n";
      return;
    }
    while (std::getline(in, line)) {
      std::size_t cut = std::string::npos, from = 0;
      for (int k = 0; k < keyColumns; ++k) {
        cut = line.find(',', from);
        if (cut == std::string::npos) break;
        from = cut + 1;
      }
      m_done.insert(line.substr(0, cut));
    }
  }

  /// The key of a run: its key cells joined by commas, formatted as the row will be.
  template <typename... Cells>
  static std::string key(const Cells&... cells) {
    std::ostringstream out;
    int n = 0;
    ((out << (n++ ? "," : "") << cells), ...);
    return out.str();
  }

  bool done(const std::string& key) const { return m_done.count(key) != 0; }

  /// Appends `key,rest` as one row.
  void append(const std::string& key, const std::string& rest) {
    std::ofstream(m_path, std::ios::app) << key << "," << rest << "\n";
    m_done.insert(key);
  }

  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
  std::set<std::string> m_done;
};

}  // namespace sph::bench
